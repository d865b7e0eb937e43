/* A minimal native FMI 2.0 Co-Simulation master in C: loads the two FMUs' shared libraries,
 * wires them as `docs/interface.md` says and runs the closed loop, with a real variadic logger.
 * Used under valgrind memcheck and as a check that the C ABI is what a C
 * host expects. Usage: host PLANT.so PLANT_GUID CTRL.so CTRL_GUID STOP_TIME [CSV_OUT] */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
/* The mingw build for the win64 binary (tests/native/test_win64.py, run under wine): the four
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

static int logged_errors = 0;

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

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return p;
}

static void load(Fmu *f, const char *path) {
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) { fprintf(stderr, "dlopen %s: %s\n", path, dlerror()); exit(2); }
    f->instantiate = sym(f->lib, "fmi2Instantiate");
    f->freeInstance = sym(f->lib, "fmi2FreeInstance");
    f->setup = sym(f->lib, "fmi2SetupExperiment");
    f->enter = sym(f->lib, "fmi2EnterInitializationMode");
    f->exit_ = sym(f->lib, "fmi2ExitInitializationMode");
    f->terminate = sym(f->lib, "fmi2Terminate");
    f->getReal = sym(f->lib, "fmi2GetReal");
    f->setReal = sym(f->lib, "fmi2SetReal");
    f->doStep = sym(f->lib, "fmi2DoStep");
}

#define CHECK(x) do { fmi2Status s_ = (x); if (s_ > 1) { fprintf(stderr, "%s -> %d\n", #x, s_); exit(3); } } while (0)

int main(int argc, char **argv) {
    if (argc < 6) { fprintf(stderr, "usage: host PLANT.so GUID CTRL.so GUID STOP [CSV]\n"); return 2; }
    const double h = 0.01, stop = atof(argv[5]);
    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
    Fmu plant, ctrl;
    load(&plant, argv[1]);
    load(&ctrl, argv[3]);
    plant.c = plant.instantiate("plant", 1, argv[2], NULL, &cb, 0, 0);
    ctrl.c = ctrl.instantiate("controller", 1, argv[4], NULL, &cb, 0, 0);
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
        CHECK(both[j]->setup(both[j]->c, 0, 0.0, 0.0, 1, stop));
        CHECK(both[j]->enter(both[j]->c));
        CHECK(both[j]->exit_(both[j]->c));
    }
    FILE *csv = argc > 6 ? fopen(argv[6], "w") : NULL;
    double meas[12], u[8], eta[6];
    long n = (long)(stop / h + 1e-9);
    for (long k = 0; k < n; k++) {
        double t = k * h;
        CHECK(plant.getReal(plant.c, p_meas, 12, meas));
        CHECK(ctrl.setReal(ctrl.c, c_meas, 12, meas));
        CHECK(ctrl.getReal(ctrl.c, c_u, 8, u));
        CHECK(plant.setReal(plant.c, p_u, 8, u));
        if (csv) {
            CHECK(plant.getReal(plant.c, p_eta, 6, eta));
            fprintf(csv, "%.17g", t);
            for (int i = 0; i < 6; i++) fprintf(csv, ",%.17g", eta[i]);
            fprintf(csv, "\n");
        }
        CHECK(plant.doStep(plant.c, t, h, 1));
        CHECK(ctrl.doStep(ctrl.c, t, h, 1));
    }
    CHECK(plant.getReal(plant.c, p_eta, 6, eta));
    printf("t = %.2f eta = [%.6f, %.6f, %.6f, %.6f, %.6f, %.6f] errors logged: %d\n", n * h, eta[0], eta[1], eta[2], eta[3], eta[4], eta[5], logged_errors);
    if (csv) fclose(csv);
    for (int j = 0; j < 2; j++) {
        both[j]->terminate(both[j]->c);
        both[j]->freeInstance(both[j]->c);
        dlclose(both[j]->lib);
    }
    return logged_errors ? 4 : 0;
}
