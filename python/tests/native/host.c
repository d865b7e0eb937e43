/* A minimal native FMI 2.0 Co-Simulation master in C: loads the two FMUs' shared libraries,
 * wires them as `docs/interface.md` says and runs the closed loop, with a real variadic logger.
 * Used under valgrind memcheck and as a check that the C ABI is what a C
 * host expects. Usage: host PLANT.so PLANT_GUID CTRL.so CTRL_GUID STOP_TIME [CSV_OUT]
 *
 * Built with -DFMI3 it is the same master on the FMI 3.0 functions (fmi3InstantiateCoSimulation,
 * fmi3EnterInitializationMode with the times, fmi3GetFloat64 with nValues, fmi3DoStep with its
 * outputs, the non-variadic logger); `u` is then one array variable of 8 values, and the GUID
 * arguments are the instantiationTokens (python/tests/native/test_fmi3_hosts.py: x86_64, aarch64 under
 * qemu-user, x86_64-windows under wine). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
/* The mingw build for the win64 binary (python/tests/native/test_win64.py, run under wine): the four
 * dl* calls on LoadLibrary and GetProcAddress; nothing else differs. */
#include <windows.h>
#define RTLD_NOW 0
#define RTLD_LOCAL 0
static void *dlopen(const char *path, int flags) { (void)flags; return (void *)LoadLibraryA(path); }
static void *dlsym(void *lib, const char *name) { return (void *)GetProcAddress((HMODULE)lib, name); }
static int dlclose(void *lib) { return !FreeLibrary((HMODULE)lib); }
static const char *dlerror(void) {
    static char msg[64];
    snprintf(msg, sizeof msg, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return msg;
}
#else
#include <dlfcn.h>
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
static int logged_errors = 0;

#ifdef FMI3
#include <stdbool.h>
typedef void (*fmi3Logger)(void *, fmi2Status, const char *, const char *);
typedef struct {
    void *lib;
    fmi2Component (*instantiate)(const char *, const char *, const char *, bool, bool, bool, bool, const fmi2ValueReference *, size_t, void *, fmi3Logger, void *);
    void (*freeInstance)(fmi2Component);
    fmi2Status (*enter)(fmi2Component, bool, double, double, bool, double);
    fmi2Status (*exit_)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*getReal)(fmi2Component, const fmi2ValueReference *, size_t, double *, size_t);
    fmi2Status (*setReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *, size_t);
    fmi2Status (*doStep)(fmi2Component, double, double, bool, bool *, bool *, bool *, double *);
    fmi2Component c;
} Fmu;
#define PREFIX "fmi3"
#define GET_REAL "fmi3GetFloat64"
#define SET_REAL "fmi3SetFloat64"
/* nvr value references holding n values */
#define GET(f, vr, nvr, x, n) (f).getReal((f).c, vr, nvr, x, n)
#define SET(f, vr, nvr, x, n) (f).setReal((f).c, vr, nvr, x, n)

static void logger(void *env, fmi2Status status, const char *category, const char *message) {
    (void)env;
    if (status >= 3) logged_errors++;
    fprintf(stderr, "[%d %s] %s\n", status, category, message);
}
#else
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    void *lib;
    fmi2Component (*instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
    void (*freeInstance)(fmi2Component);
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double);
    fmi2Status (*enter)(fmi2Component);
    fmi2Status (*exit_)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*getReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
    fmi2Status (*setReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
    fmi2Status (*doStep)(fmi2Component, double, double, int);
    fmi2Component c;
} Fmu;
#define PREFIX "fmi2"
#define GET_REAL "fmi2GetReal"
#define SET_REAL "fmi2SetReal"
#define GET(f, vr, nvr, x, n) (f).getReal((f).c, vr, n, x)
#define SET(f, vr, nvr, x, n) (f).setReal((f).c, vr, n, x)

static void logger(void *env, const char *name, fmi2Status status, const char *category, const char *fmt, ...) {
    char buf[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    (void)env;
    if (status >= 3) logged_errors++;
    fprintf(stderr, "[%s %d %s] %s\n", name, status, category, buf);
}
#endif

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return p;
}

static void load(Fmu *f, const char *path) {
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) { fprintf(stderr, "dlopen %s: %s\n", path, dlerror()); exit(2); }
#ifdef FMI3
    f->instantiate = sym(f->lib, "fmi3InstantiateCoSimulation");
#else
    f->instantiate = sym(f->lib, "fmi2Instantiate");
    f->setup = sym(f->lib, "fmi2SetupExperiment");
#endif
    f->freeInstance = sym(f->lib, PREFIX "FreeInstance");
    f->enter = sym(f->lib, PREFIX "EnterInitializationMode");
    f->exit_ = sym(f->lib, PREFIX "ExitInitializationMode");
    f->terminate = sym(f->lib, PREFIX "Terminate");
    f->getReal = sym(f->lib, GET_REAL);
    f->setReal = sym(f->lib, SET_REAL);
    f->doStep = sym(f->lib, PREFIX "DoStep");
}

#define CHECK(x) do { fmi2Status s_ = (x); if (s_ > 1) { fprintf(stderr, "%s -> %d\n", #x, s_); exit(3); } } while (0)

int main(int argc, char **argv) {
    if (argc < 6) { fprintf(stderr, "usage: host PLANT.so GUID CTRL.so GUID STOP [CSV]\n"); return 2; }
    const double h = 0.01, stop = atof(argv[5]);
    Fmu plant, ctrl;
    load(&plant, argv[1]);
    load(&ctrl, argv[3]);
#ifdef FMI3
    plant.c = plant.instantiate("plant", argv[2], NULL, 0, 0, 0, 0, NULL, 0, NULL, logger, NULL);
    ctrl.c = ctrl.instantiate("controller", argv[4], NULL, 0, 0, 0, 0, NULL, 0, NULL, logger, NULL);
    /* FMI 3.0: u is one array variable (the value reference of u[1]) of 8 values. */
    const size_t n_u_vr = 1;
#else
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    plant.c = plant.instantiate("plant", 1, argv[2], NULL, &cb, 0, 0);
    ctrl.c = ctrl.instantiate("controller", 1, argv[4], NULL, &cb, 0, 0);
    const size_t n_u_vr = 8;
    (void)n_u_vr; /* FMI 2.0 passes one value reference per value */
#endif
    if (!plant.c || !ctrl.c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    /* Value references of `docs/interface.md`, as the generated modelDescription.xml numbers them:
     * plant u[1..8] = 0..7, eta_meas 20..25, nu_meas 26..31, eta 8..13;
     * controller eta_meas 0..5, nu_meas 6..11, u 12..19. */
    fmi2ValueReference p_u[8], p_meas[12], p_eta[6], c_meas[12], c_u[8];
    for (int i = 0; i < 8; i++) { p_u[i] = i; c_u[i] = 12 + i; }
    for (int i = 0; i < 12; i++) { p_meas[i] = 20 + i; c_meas[i] = i; }
    for (int i = 0; i < 6; i++) p_eta[i] = 8 + i;
    Fmu *both[2] = {&plant, &ctrl};
    for (int j = 0; j < 2; j++) {
#ifdef FMI3
        CHECK(both[j]->enter(both[j]->c, 0, 0.0, 0.0, 1, stop));
#else
        CHECK(both[j]->setup(both[j]->c, 0, 0.0, 0.0, 1, stop));
        CHECK(both[j]->enter(both[j]->c));
#endif
        CHECK(both[j]->exit_(both[j]->c));
    }
    FILE *csv = argc > 6 ? fopen(argv[6], "w") : NULL;
    double meas[12], u[8], eta[6];
    long n = (long)(stop / h + 1e-9);
    for (long k = 0; k < n; k++) {
        double t = k * h;
        CHECK(GET(plant, p_meas, 12, meas, 12));
        CHECK(SET(ctrl, c_meas, 12, meas, 12));
        CHECK(GET(ctrl, c_u, n_u_vr, u, 8));
        CHECK(SET(plant, p_u, n_u_vr, u, 8));
        if (csv) {
            CHECK(GET(plant, p_eta, 6, eta, 6));
            fprintf(csv, "%.17g", t);
            for (int i = 0; i < 6; i++) fprintf(csv, ",%.17g", eta[i]);
            fprintf(csv, "\n");
        }
#ifdef FMI3
        bool event, terminate, early;
        double last;
        CHECK(plant.doStep(plant.c, t, h, 1, &event, &terminate, &early, &last));
        CHECK(ctrl.doStep(ctrl.c, t, h, 1, &event, &terminate, &early, &last));
#else
        CHECK(plant.doStep(plant.c, t, h, 1));
        CHECK(ctrl.doStep(ctrl.c, t, h, 1));
#endif
    }
    CHECK(GET(plant, p_eta, 6, eta, 6));
    printf("t = %.2f eta = [%.6f, %.6f, %.6f, %.6f, %.6f, %.6f] errors logged: %d\n", n * h, eta[0], eta[1], eta[2], eta[3], eta[4], eta[5], logged_errors);
    if (csv) fclose(csv);
    for (int j = 0; j < 2; j++) {
        both[j]->terminate(both[j]->c);
        both[j]->freeInstance(both[j]->c);
        dlclose(both[j]->lib);
    }
    return logged_errors ? 4 : 0;
}
