"""Co-simulation master for the ODIN AUV plant and the region-tracking controller.

Couples `dist/OdinAuv.fmu` and `dist/RegionTrackingController.fmu` (FMI 2.0 Co-Simulation)
on `fmpy.fmi2.FMU2Slave` exactly as docs/interface.md (variables and wiring) says, and
records every output of both FMUs at every communication point.

    from odin_fmu import CoSim, run
    res = run(case=2, method=1, seed=3)          # FMUs from dist/ by default (odin_fmu.paths)
    res.t                    # (N+1,)   t_k = k h, k = 0..N
    res.e, res.rho           # (N+1, 6), (N+1,)   controller outputs
    res.u_s, res.eta         # (N+1, 8), (N+1, 6) plant outputs
    res.params["theta_t"]    # the controller parameters in effect (start values + case + overrides)
    with CoSim() as cs:      # keeps both instances; fmi2Reset between runs
        cs.methods()         # {1: "proposed", ...}: the controller methods this FMU implements
        runs = [cs.run(case=1, seed=s) for s in range(1, 21)]

A run whose FMU returns fmi2Error raises `CoSimError`; `exc.result` holds the record up to the
failure (`result.failed_at` its time) and `exc.result.log` the FMUs' messages.

Command line: `odin-fmu simulate --case 1 --method 1 --seed 1 --timing` runs one case and
prints where the wall time goes.

Master algorithm (docs/interface.md). For k = 0..N, t_k = start + k h (computed, never summed):
1. read the plant's `eta_meas`, `nu_meas`, set them on the controller;
2. read every Real output of the controller (`u` first), set `u` on the plant, then read the
   plant's remaining outputs (`eta`, `nu`, `u_s`, ...) so that `u_s[k]` is the thrust applied
   over [t_k, t_k + h);
3. if k < N: `doStep(t_k, h)` on the plant, then on the controller.
Sample k of the record is therefore the state of the coupled system at t_k, N + 1 samples
from start to stop inclusive.

Initialisation (FMI 2.0 state machine, as fmpy's own `simulate_fmu` does it): instantiate,
`setupExperiment(start, stop)`, set the parameters whose `initial` is exact/approx (all
parameters), `enterInitializationMode`, set those only settable there, `exitInitializationMode`.

Speed: each step makes 7-9 foreign calls (`odin_fmu.slave.Calls`, held by each FMU's
`odin_fmu.slave.Slave` with its extraction, model description and life cycle) whose arguments
are ctypes objects made once per run: the components, the value-reference arrays and counts,
one `c_void_p` per record set to the row's address and one `c_double` set to `t_k` at each
step. The FMUs write straight into the rows of the preallocated record arrays, so a step
creates no Python objects beyond a few ints and floats. The loop is one function for timed
and untimed runs: timing swaps the entry points for wrappers that add their call time to a
group, so the untimed loop is the plain one.
"""
from __future__ import annotations

import argparse
import ctypes
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import paths
from .slave import STATUS, CoSimError, OutputBlock, Slave, split_name

__all__ = ["CASES", "METHODS", "CoSim", "CoSimError", "Result", "run"]

METHODS = {1: "proposed", 2: "R28", 3: "R31", 4: "unfiltered"}
"""Controller `method` values (docs/interface.md); 2 and 3 are reconstructions of the paper's
refs. 28 and 31 (docs/controller.md)."""

CASES = {
    1: {},  # Case 1 = the controller's defaults
    2: dict(rho_final=0.2, rho_init=1.2, theta_t=0.1, epsilon=0.4, k1=1.5, k2=5.0),
}
"""Controller parameters of the paper's two cases (doi 10.3390/jmse11112119, Section 4.1), as
overrides of the FMU's start values."""


# ---------------------------------------------------------------------------- results
@dataclass
class Result:
    """One co-simulation. `t` (N+1,); `plant`, `ctrl`: output name -> (N+1,) or (N+1, n)
    array (1-based FMU arrays become 0-based columns). Attribute access looks in `ctrl`,
    then `plant`: `res.u` is the controller's command, `res.u_s` the plant's thrust."""

    t: np.ndarray
    plant: dict[str, np.ndarray]
    ctrl: dict[str, np.ndarray]
    case: int | None
    method: int
    seed: int
    params: dict  # controller parameters in effect
    plant_params: dict  # plant parameters in effect
    wall_s: float = 0.0
    timing: dict | None = None
    log: list = field(default_factory=list)
    failed_at: float | None = None  # set on the partial record a CoSimError carries

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        for d in (self.__dict__.get("ctrl", {}), self.__dict__.get("plant", {})):
            if name in d:
                return d[name]
        raise AttributeError(name)

    def __repr__(self):
        return (f"Result(case={self.case}, method={self.method_name}, seed={self.seed}, "
                f"{len(self.t)} samples {self.t[0]:g}..{self.t[-1]:g} s, wall {self.wall_s:.2f} s)")

    @property
    def method_name(self) -> str:
        return METHODS.get(self.method, str(self.method))


# ---------------------------------------------------------------------------- the master
class CoSim:
    """The plant and controller instances, kept between runs (fmi2Reset), and the
    value-reference tables of the wiring."""

    def __init__(self, plant_fmu=None, ctrl_fmu=None, logging_on: bool = False, dist=None):
        """`plant_fmu`, `ctrl_fmu`: paths; either left out comes from `dist` (a directory,
        default `odin_fmu.paths.dist_dir()`: ODIN_DIST or the checkout's dist/)."""
        if plant_fmu is None or ctrl_fmu is None:
            p_def, c_def = paths.require_fmus(dist)
            plant_fmu, ctrl_fmu = plant_fmu or p_def, ctrl_fmu or c_def
        self.plant = Slave(plant_fmu, "plant", logging_on)
        self.ctrl = Slave(ctrl_fmu, "controller", logging_on)
        p, c = self.plant, self.ctrl
        meas = p.names("eta_meas") + p.names("nu_meas")
        if meas != c.names("eta_meas") + c.names("nu_meas") or len(meas) != 12:
            raise ValueError("eta_meas/nu_meas differ between plant and controller")
        if p.names("u") != c.names("u") or len(p.names("u")) != 8:
            raise ValueError("u[1..8] differ between plant and controller")
        self.n_meas, self.n_u = len(meas), 8
        self.c_meas_vr = c.vr_array(meas)
        self.p_u_vr = p.vr_array(p.names("u"))
        p_real = p.outputs(("Real",))
        is_meas = lambda v: split_name(v.name)[0] in ("eta_meas", "nu_meas")  # noqa: E731
        self.p_meas = OutputBlock([v for v in p_real if is_meas(v)], first=("eta_meas", "nu_meas"))
        self.p_rest = OutputBlock([v for v in p_real if not is_meas(v)])
        self.c_real = OutputBlock(c.outputs(("Real",)), first=("u",))
        self.p_bool = OutputBlock(p.outputs(("Boolean",)))
        self.c_bool = OutputBlock(c.outputs(("Boolean",)))
        self._methods: dict[int, str] | None = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self.plant.free()
        self.ctrl.free()

    # -- parameters
    def ctrl_params(self, case: int | None = 1, method: int = 1, overrides: dict | None = None) -> dict:
        """The controller parameters a run sets: case values, method, user overrides."""
        out = dict(CASES[case]) if case is not None else {}
        if "method" in self.ctrl.vars or method != 1:
            out["method"] = method
        out.update(overrides or {})
        return out

    def plant_params(self, seed: int = 1, overrides: dict | None = None) -> dict:
        out = {"noise_seed": seed}
        out.update(overrides or {})
        return out

    def methods(self) -> dict[int, str]:
        """The controller methods the FMU implements. Candidates come from the `method`
        variable's Enumeration items or min/max (else 1..4); each is then tried on a
        one-step run, and kept unless initialisation or the step returns an error."""
        if self._methods is not None:
            return self._methods
        v = self.ctrl.vars.get("method")
        if v is None:
            self._methods = {1: METHODS[1]}
            return self._methods
        cands = list(METHODS)
        if v.declaredType is not None and v.declaredType.items:
            cands = [int(i.value) for i in v.declaredType.items]
        elif v.min is not None and v.max is not None:
            cands = list(range(int(v.min), int(v.max) + 1))
        found = {}
        for m in cands:
            try:
                self.run(case=1, method=m, stop=0.01, step=0.01)
                found[m] = METHODS.get(m, f"method {m}")
            except CoSimError:
                pass
        self._methods = found
        return found

    # -- running
    def run(self, case: int | None = 1, method: int = 1, seed: int = 1, stop: float = 100.0,
            step: float = 0.01, start: float = 0.0, plant_params: dict | None = None,
            ctrl_params: dict | None = None, progress: bool = False, timing: bool = False) -> Result:
        """Co-simulate one case from `start` to `stop` with communication step `step`.
        `timing=True` times the FMU calls and fills `Result.timing` (seconds per call group);
        the timed loop is a little slower than the plain one (a wrapper per call)."""
        n = int(round((stop - start) / step))
        if n < 1 or abs(n * step - (stop - start)) > 1e-9 * max(1.0, abs(stop)):
            raise ValueError(f"(stop - start) / step = {(stop - start) / step} is not a whole number")
        pp, cp = self.plant_params(seed, plant_params), self.ctrl_params(case, method, ctrl_params)
        wall0 = time.perf_counter()
        self.plant.initialize(pp, start, stop)
        self.ctrl.initialize(cp, start, stop)
        t_init = time.perf_counter() - wall0

        recs = dict(pm=np.empty((n + 1, self.p_meas.n)), pr=np.empty((n + 1, self.p_rest.n)),
                    cr=np.empty((n + 1, self.c_real.n)),
                    pi=np.zeros((n + 1, self.p_bool.n), np.int32),
                    ci=np.zeros((n + 1, self.c_bool.n), np.int32))
        chunk = max(1, (n + 1) // 100) if progress else n + 1
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=n, desc=f"case {case} {METHODS.get(method, method)} seed {seed}",
                       unit="step", leave=False)
        tm = {"fmi_get_set": 0.0, "doStep_plant": 0.0, "doStep_ctrl": 0.0} if timing else None
        loop0 = time.perf_counter()
        try:
            for k0 in range(0, n + 1, chunk):
                k1 = min(n + 1, k0 + chunk)
                self._advance(recs, k0, k1, n, start, step, tm)
                if bar is not None:
                    bar.update(min(k1, n) - min(k0, n))
        except CoSimError as exc:
            # the record up to the failure, for plots and diagnosis: exc.result
            recs = {k: v[:exc.rows] for k, v in recs.items()}
            exc.result = self._result(recs, exc.rows, start, step, case, method, seed, cp, pp,
                                      time.perf_counter() - wall0, None)
            exc.result.failed_at = exc.t
            raise
        finally:
            if bar is not None:
                bar.close()
        t_loop = time.perf_counter() - loop0
        self.plant.state = self.ctrl.state = "initialized"
        if timing:
            tm.update(init=t_init, loop=t_loop, steps=n, record_rows=n + 1)
            tm["python_overhead"] = t_loop - tm["fmi_get_set"] - tm["doStep_plant"] - tm["doStep_ctrl"]
        return self._result(recs, n + 1, start, step, case, method, seed, cp, pp,
                            time.perf_counter() - wall0, tm)

    def _result(self, recs, rows, start, step, case, method, seed, cp, pp, wall, tm) -> Result:
        t = start + np.arange(rows) * step
        plant = {**self.p_meas.split(recs["pm"]), **self.p_rest.split(recs["pr"]),
                 **_bools(self.plant, self.p_bool.split(recs["pi"]))}
        ctrl = {**self.c_real.split(recs["cr"]), **_bools(self.ctrl, self.c_bool.split(recs["ci"]))}
        return Result(t=t, plant=plant, ctrl=ctrl, case=case, method=method, seed=seed,
                      params={**self.ctrl.start_values(), **cp},
                      plant_params={**self.plant.start_values(), **pp}, wall_s=wall, timing=tm,
                      log=list(self.plant.log) + list(self.ctrl.log))

    def _fail(self, slave: Slave, what: str, status: int, rows: int, t: float):
        """Raise CoSimError; `rows` = how many record rows are complete (for `exc.result`)."""
        slave.state = "error"
        exc = CoSimError(f"{slave.md.modelName}: {what} returned {STATUS[min(status, 5)]} "
                         f"at t = {t:.6g}: {slave.last_messages()}")
        exc.rows, exc.t = rows, t
        raise exc

    def _advance(self, recs, k0, k1, n, t0, h, tm=None):
        """Steps k0..k1-1 of the master algorithm; the hot loop (see the module doc). With
        `tm` (a dict of seconds), each FMU call is timed into its group: fmi_get_set,
        doStep_plant, doStep_ctrl."""
        p, c = self.plant, self.ctrl
        pf, cf = p.calls, c.calls  # the entry points taking ctypes objects (odin_fmu.slave.Calls)
        pc, cc = pf.c, cf.c
        p_get, p_set, p_step, p_getb = pf.get_real, pf.set_real, pf.do_step, pf.get_bool
        c_get, c_set, c_step, c_getb = cf.get_real, cf.set_real, cf.do_step, cf.get_bool
        if tm is not None:
            p_get, p_set, p_getb, c_get, c_set, c_getb = (
                _timed(f, tm, "fmi_get_set") for f in (p_get, p_set, p_getb, c_get, c_set, c_getb))
            p_step, c_step = _timed(p_step, tm, "doStep_plant"), _timed(c_step, tm, "doStep_ctrl")
        ptr, size = ctypes.c_void_p, ctypes.c_size_t
        pm_vr, pm_n = ptr(self.p_meas.addr), size(self.p_meas.n)
        pr_vr, pr_n = ptr(self.p_rest.addr), size(self.p_rest.n)
        cr_vr, cr_n = ptr(self.c_real.addr), size(self.c_real.n)
        cin_vr, pu_vr = ptr(ctypes.addressof(self.c_meas_vr)), ptr(ctypes.addressof(self.p_u_vr))
        pi_vr, pi_n = ptr(self.p_bool.addr), size(self.p_bool.n)
        ci_vr, ci_n = ptr(self.c_bool.addr), size(self.c_bool.n)
        n_meas, n_u = size(self.n_meas), size(self.n_u)
        rpm, rpr, rcr, rpi, rci = (recs[k] for k in ("pm", "pr", "cr", "pi", "ci"))
        spm, spr, scr, spi, sci = (r.strides[0] for r in (rpm, rpr, rcr, rpi, rci))
        # Row k of each record: its address (an int, advanced by the row stride) and the
        # c_void_p handed to the FMU, set to it at each step.
        apm, apr, acr, api, aci = (r.ctypes.data + k0 * s for r, s in
                                   ((rpm, spm), (rpr, spr), (rcr, scr), (rpi, spi), (rci, sci)))
        xpm, xpr, xcr, xpi, xci = ptr(), ptr(), ptr(), ptr(), ptr()
        tk, hh = ctypes.c_double(), ctypes.c_double(h)
        has_pi, has_ci = self.p_bool.n > 0, self.c_bool.n > 0
        fail = self._fail
        for k in range(k0, k1):
            xpm.value, xpr.value, xcr.value = apm, apr, acr
            s = p_get(pc, pm_vr, pm_n, xpm)
            if s > 1:
                fail(p, "fmi2GetReal(eta_meas, nu_meas)", s, k, t0 + k * h)
            s = c_set(cc, cin_vr, n_meas, xpm)
            if s > 1:
                fail(c, "fmi2SetReal(eta_meas, nu_meas)", s, k, t0 + k * h)
            s = c_get(cc, cr_vr, cr_n, xcr)
            if s > 1:
                fail(c, "fmi2GetReal(outputs)", s, k, t0 + k * h)
            s = p_set(pc, pu_vr, n_u, xcr)
            if s > 1:
                fail(p, "fmi2SetReal(u)", s, k, t0 + k * h)
            s = p_get(pc, pr_vr, pr_n, xpr)
            if s > 1:
                fail(p, "fmi2GetReal(outputs)", s, k, t0 + k * h)
            if has_ci:
                xci.value = aci
                s = c_getb(cc, ci_vr, ci_n, xci)
                if s > 1:
                    fail(c, "fmi2GetBoolean(outputs)", s, k, t0 + k * h)
            if has_pi:
                xpi.value = api
                s = p_getb(pc, pi_vr, pi_n, xpi)
                if s > 1:
                    fail(p, "fmi2GetBoolean(outputs)", s, k, t0 + k * h)
            if k < n:
                tk.value = t0 + k * h
                s = p_step(pc, tk, hh, 1)
                if s > 1:
                    fail(p, "fmi2DoStep", s, k + 1, tk.value)
                s = c_step(cc, tk, hh, 1)
                if s > 1:
                    fail(c, "fmi2DoStep", s, k + 1, tk.value)
            apm += spm
            apr += spr
            acr += scr
            api += spi
            aci += sci


def _timed(f, tm: dict, key: str):
    """`f` with its call time added to `tm[key]` (the timed loop's FMU calls)."""
    clock = time.perf_counter

    def timed(*args):
        c0 = clock()
        s = f(*args)
        tm[key] += clock() - c0
        return s
    return timed


def _bools(slave: Slave, d: dict) -> dict:
    """The Boolean outputs (read as fmi2Boolean = C int) as bool arrays."""
    out = {}
    for name, a in d.items():
        v = slave.vars.get(name) or slave.vars.get(slave.names(name)[0])
        out[name] = a.astype(bool) if v.type == "Boolean" else a
    return out


def run(plant_fmu=None, ctrl_fmu=None, case: int | None = 1, method: int = 1, seed: int = 1,
        stop: float = 100.0, step: float = 0.01, plant_params: dict | None = None,
        ctrl_params: dict | None = None, progress: bool = False, timing: bool = False,
        dist=None) -> Result:
    """One co-simulation with fresh instances (use `CoSim` for many runs)."""
    with CoSim(plant_fmu, ctrl_fmu, dist=dist) as cs:
        return cs.run(case=case, method=method, seed=seed, stop=stop, step=step,
                      plant_params=plant_params, ctrl_params=ctrl_params, progress=progress,
                      timing=timing)


def ffi_overhead(cs: CoSim, calls: int = 100_000) -> float:
    """Seconds per ctypes call of an empty fmi2GetReal (nvr = 0): the fixed cost of one call."""
    buf = np.empty(1)
    f, comp, vr, a = cs.plant.get_real, cs.plant.c, cs.p_meas.addr, buf.ctypes.data
    t0 = time.perf_counter()
    for _ in range(calls):
        f(comp, vr, 0, a)
    return (time.perf_counter() - t0) / calls


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `odin-fmu simulate`."""
    ap.add_argument("--case", type=int, default=1, choices=sorted(CASES))
    ap.add_argument("--method", type=int, default=1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--repeat", type=int, default=3, help="timed runs after one warm-up")
    ap.add_argument("--timing", action="store_true", help="also run the instrumented loop")
    ap.add_argument("--dist", type=Path, default=None,
                    help="directory of the two FMUs (default: ODIN_DIST, else the checkout's dist/)")
    ap.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs")
    ap.add_argument("--plant", action="append", default=[], metavar="NAME=VALUE",
                    help="a plant parameter, e.g. --plant noise_enabled=false (repeatable)")
    ap.add_argument("--ctrl", action="append", default=[], metavar="NAME=VALUE",
                    help="a controller parameter, e.g. --ctrl r5=1 (repeatable)")
    return ap


def _assignments(items: list[str], option: str) -> dict[str, str]:
    """`NAME=VALUE` strings as a dict; the FMU's variable type converts the value."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"{option} {item!r}: expected NAME=VALUE")
        out[name.strip()] = value.strip()
    return out


def simulate(a: argparse.Namespace) -> int:
    """`odin-fmu simulate`: one case, its wall time and metrics."""
    from . import metrics
    if not a.no_build:
        paths.build_fmus(dist=a.dist)
    overrides = dict(plant_params=_assignments(a.plant, "--plant"),
                     ctrl_params=_assignments(a.ctrl, "--ctrl"))
    with CoSim(dist=a.dist) as cs:
        print("methods:", cs.methods())
        # warm-up; a run the FMUs refuse (a bad parameter) ends here with their own message
        r = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, **overrides)
        walls = []
        for _ in range(a.repeat):
            r = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, **overrides)
            walls.append(r.wall_s)
        print(f"{len(r.t) - 1} steps: wall {min(walls):.3f} s best, {np.mean(walls):.3f} s mean "
              f"of {a.repeat}")
        if a.timing:
            r = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, timing=True)
            tm = r.timing
            print("instrumented run (s): " + ", ".join(
                f"{k} {v:.4f}" for k, v in tm.items() if isinstance(v, float)))
            ov = ffi_overhead(cs)
            print(f"one empty ctypes call: {ov * 1e6:.2f} us "
                  f"(x ~9 calls/step = {9 * ov * tm['steps']:.3f} s per run)")
        m = metrics.summarize(r)
        print(f"SCIS total {m['scis_total']:.0f} N, SSCS {m['sscs']:.3f} 1e7 N^2, "
              f"funnel margin {m['funnel_margin']:.3f}")
        ratio = np.abs(r.e) / r.rho[:, None]
        worst = ratio.max(axis=1)
        left = np.flatnonzero(worst > 1.0)
        print(f"max |e|/rho {worst.max():.4g} (at t = {r.t[int(worst.argmax())]:.2f} s), "
              + (f"first out of the funnel at t = {r.t[left[0]]:.2f} s, " if left.size else
                 "the funnel holds, ")
              + f"max |tau_c| {np.abs(r.ctrl['tau_c']).max():.3g} N")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Run one co-simulation and report timings.")
    return simulate(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
