"""Co-simulation master for the ODIN AUV plant and the region-tracking controller.

Couples `dist/OdinAuv.fmu` and `dist/RegionTrackingController.fmu` (Co-Simulation; FMI 2.0,
or with `fmi=3` dist/fmi3/'s FMI 3.0 ones) exactly as docs/interface.md (variables and wiring)
says, and records every output of both FMUs at every communication point. It speaks to the
FMUs through `odin_fmu.slave.BaseSlave` only: variables by name (`u`, `eta_meas`, `u_s`), whose
FMI 3.0 arrays stay arrays, and a `Block` of them per exchange.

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

Master algorithm (docs/interface.md). For k = 0..N, t_k = start + k h (computed; with
`times="summed"` the master adds h up instead, t_k = t_{k-1} + h, as Ecos and fmpy's
simulate_ssp do: the FMUs step from their own clocks, so both give the same result bit for bit):
0. with a guidance FMU (`CoSim(guidance_fmu=...)`): read its `eta_d`, `eta_d_dot`, `eta_d_ddot`
   and set them on the controller's `eta_d_in`, `eta_d_dot_in`, `eta_d_ddot_in` (the
   controller's `reference` is then 2 unless a run sets it);
1. read the plant's `eta_meas`, `nu_meas`, set them on the controller;
2. read every Real output of the controller (`u` first), set `u` on the plant, then read the
   plant's remaining outputs (`eta`, `nu`, `u_s`, ...) so that `u_s[k]` is the thrust applied
   over [t_k, t_k + h);
3. if k < N: `doStep(t_k, h)` on the plant, then on the controller (then on the guidance).
Sample k of the record is therefore the state of the coupled system at t_k, N + 1 samples
from start to stop inclusive.

Initialisation (`BaseSlave.initialize`, each standard's state machine, as fmpy's own
`simulate_fmu` does it): FMI 2.0 instantiate, `setupExperiment(start, stop)`, set the
parameters whose `initial` is exact/approx (all parameters), `enterInitializationMode`, set
those only settable there, `exitInitializationMode`; FMI 3.0 the same with the times given to
`enterInitializationMode`.

Speed: each step makes 7-9 foreign calls, each bound once per run as an `odin_fmu.slave.Port`
(the entry point declared without argument types, and its arguments as ctypes objects: the
instance, the Block's value-reference array and its count, one `c_void_p` for the values, and
in FMI 3.0 the number of values); a step
sets the values pointer to a row of the preallocated record arrays, and the communication
point on the step's `c_double`, so the FMUs write straight into the records and ctypes
converts nothing. The same loop runs either standard. The loop is one function for timed and untimed runs:
timing wraps each port's function in one that adds its call time to a group, so the untimed
loop is the plain one.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from . import paths
from .slave import STATUS, BaseSlave, CoSimError, slave_class

__all__ = ["CASES", "METHODS", "TIMES", "CoSim", "CoSimError", "Result", "run"]

METHODS = {1: "proposed", 2: "R28", 3: "R31", 4: "unfiltered"}
"""Controller `method` values (docs/interface.md); 2 and 3 are reconstructions of the paper's
refs. 28 and 31 (docs/controller.md)."""

CASES = {
    1: {},  # Case 1 = the controller's defaults
    2: dict(rho_final=0.2, rho_init=1.2, theta_t=0.1, epsilon=0.4, k1=1.5, k2=5.0, adapt_omega=2.5),
}
"""Controller parameters of the paper's two cases (doi 10.3390/jmse11112119, Section 4.2), as
overrides of the FMU's start values. `adapt_omega` (R28's adaptation loop, ours: k2/2, critically
damped, docs/controller.md) follows Case 2's k2 = 5 as the controller's own Case 2 does; the
FMU's start value 1.5 is Case 1's."""

TIMES = ("computed", "summed")
"""How the master forms its communication points: `t_k = start + k h`, or `t_k = t_{k-1} + h`."""

REFERENCE_WIRING = (("eta_d", "eta_d_in"), ("eta_d_dot", "eta_d_dot_in"), ("eta_d_ddot", "eta_d_ddot_in"))
"""Guidance output -> controller input, 6 each (docs/interface.md)."""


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
    guidance: dict[str, np.ndarray] = field(default_factory=dict)  # outputs of a guidance FMU
    guidance_params: dict = field(default_factory=dict)  # its parameters in effect
    wall_s: float = 0.0
    timing: dict | None = None
    log: list = field(default_factory=list)
    failed_at: float | None = None  # set on the partial record a CoSimError carries

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        for d in (
            self.__dict__.get("ctrl", {}),
            self.__dict__.get("plant", {}),
            self.__dict__.get("guidance", {}),
        ):
            if name in d:
                return d[name]
        raise AttributeError(name)

    def __repr__(self):
        return (
            f"Result(case={self.case}, method={self.method_name}, seed={self.seed}, "
            f"{len(self.t)} samples {self.t[0]:g}..{self.t[-1]:g} s, wall {self.wall_s:.2f} s)"
        )

    @property
    def method_name(self) -> str:
        return METHODS.get(self.method, str(self.method))


# ---------------------------------------------------------------------------- the master
class CoSim:
    """The plant and controller instances (and a guidance FMU's, if given), kept between runs
    (fmi2Reset), and the value-reference tables of the wiring."""

    def __init__(
        self,
        plant_fmu=None,
        ctrl_fmu=None,
        logging_on: bool = False,
        dist=None,
        guidance_fmu=None,
        fmi: int = 2,
    ):
        """`plant_fmu`, `ctrl_fmu`: paths; either left out comes from `dist` (a directory,
        default `odin_fmu.paths.dist_dir()`: ODIN_DIST or the checkout's dist/; its `fmi3/`
        with `fmi=3`). `guidance_fmu`: a path (e.g. `paths.guidance_path()`) to feed the
        controller's reference inputs from, or None (the controller's own reference); of the
        same standard as the other two (`paths.guidance_path(dist / "fmi3")` with `fmi=3`).
        `fmi`: the standard, 2 (`odin_fmu.slave2.Slave2`) or 3 (`odin_fmu.slave3.Slave3`), for
        all the FMUs; the master speaks to either through `odin_fmu.slave.BaseSlave` alone."""
        slave = slave_class(fmi)
        if plant_fmu is None or ctrl_fmu is None:
            p_def, c_def = paths.require_fmus(paths.dist_dir(dist) / "fmi3" if fmi == 3 else dist)
            plant_fmu, ctrl_fmu = plant_fmu or p_def, ctrl_fmu or c_def
        self.plant = slave(plant_fmu, "plant", logging_on)
        self.ctrl = slave(ctrl_fmu, "controller", logging_on)
        p, c = self.plant, self.ctrl
        meas = ("eta_meas", "nu_meas")
        if [p.size(n) for n in meas] != [c.size(n) for n in meas] or sum(p.size(n) for n in meas) != 12:
            raise ValueError("eta_meas/nu_meas differ between plant and controller")
        if p.size("u") != c.size("u") or p.size("u") != 8:
            raise ValueError("u[1..8] differ between plant and controller")
        self.n_meas, self.n_u = 12, 8
        # One Block per exchange: the value references of one get/set call, in this order.
        self.c_meas = c.block(meas)
        self.p_u = p.block(["u"])
        p_real = p.outputs(("Real",))
        self.p_meas = p.block([v for v in p_real if v.name in meas], first=meas)
        self.p_rest = p.block([v for v in p_real if v.name not in meas])
        self.c_real = c.block(c.outputs(("Real",)), first=("u",))
        self.p_bool = p.block(p.outputs(("Boolean",)))
        self.c_bool = c.block(c.outputs(("Boolean",)))
        self.guidance = None
        if guidance_fmu is not None:
            g = self.guidance = slave(guidance_fmu, "guidance", logging_on)
            outs, ins = [o for o, _ in REFERENCE_WIRING], [i for _, i in REFERENCE_WIRING]
            known = all(n in g.variables for n in outs) and all(n in c.variables for n in ins)
            if not known or [g.size(n) for n in outs] != [6] * 3 or [c.size(n) for n in ins] != [6] * 3:
                g.free()
                raise ValueError(
                    "the guidance's eta_d, eta_d_dot, eta_d_ddot [1..6] do not match "
                    "the controller's eta_d_in, eta_d_dot_in, eta_d_ddot_in [1..6]"
                )
            self.g_ref = g.block(outs)
            self.c_ref = c.block(ins)
        self._methods: dict[int, str] | None = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self.plant.free()
        self.ctrl.free()
        if self.guidance is not None:
            self.guidance.free()

    # -- parameters
    def ctrl_params(self, case: int | None = 1, method: int = 1, overrides: dict | None = None) -> dict:
        """The controller parameters a run sets: case values, method, user overrides."""
        out = dict(CASES[case]) if case is not None else {}
        if "method" in self.ctrl.variables or method != 1:
            out["method"] = method
        if self.guidance is not None:
            out["reference"] = 2  # the guidance's outputs are what the controller tracks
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
        v = self.ctrl.variables.get("method")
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
    def run(
        self,
        case: int | None = 1,
        method: int = 1,
        seed: int = 1,
        stop: float = 100.0,
        step: float = 0.01,
        start: float = 0.0,
        plant_params: dict | None = None,
        ctrl_params: dict | None = None,
        progress: bool = False,
        timing: bool = False,
        times: str = "computed",
        guidance_params: dict | None = None,
    ) -> Result:
        """Co-simulate one case from `start` to `stop` with communication step `step`.
        `timing=True` times the FMU calls and fills `Result.timing` (seconds per call group);
        the timed loop is a little slower than the plain one (a wrapper per call).
        `times`: "computed" (t_k = start + k h, docs/interface.md) or "summed" (t += h);
        `Result.t` holds the times the master passed. `guidance_params`: parameters of the
        guidance FMU (with one)."""
        n = int(round((stop - start) / step))
        if n < 1 or abs(n * step - (stop - start)) > 1e-9 * max(1.0, abs(stop)):
            raise ValueError(f"(stop - start) / step = {(stop - start) / step} is not a whole number")
        if times not in TIMES:
            raise ValueError(f"times = {times!r}: one of {TIMES}")
        if guidance_params and self.guidance is None:
            raise ValueError("guidance_params without a guidance FMU")
        ts = [start + k * step for k in range(n + 1)]
        if times == "summed":
            t = start
            for k in range(1, n + 1):
                t += step
                ts[k] = t
        pp, cp = self.plant_params(seed, plant_params), self.ctrl_params(case, method, ctrl_params)
        gp = dict(guidance_params or {})
        wall0 = time.perf_counter()
        self.plant.initialize(pp, start, stop)
        self.ctrl.initialize(cp, start, stop)
        if self.guidance is not None:
            self.guidance.initialize(gp, start, stop)
        t_init = time.perf_counter() - wall0

        recs = dict(
            pm=np.empty((n + 1, self.p_meas.n)),
            pr=np.empty((n + 1, self.p_rest.n)),
            cr=np.empty((n + 1, self.c_real.n)),
            pi=np.zeros((n + 1, self.p_bool.n), self.plant.bool_dtype),
            ci=np.zeros((n + 1, self.c_bool.n), self.ctrl.bool_dtype),
            gr=np.empty((n + 1, self.g_ref.n if self.guidance is not None else 0)),
        )
        chunk = max(1, (n + 1) // 100) if progress else n + 1
        bar = None
        if progress:
            from tqdm import tqdm

            bar = tqdm(
                total=n,
                desc=f"case {case} {METHODS.get(method, method)} seed {seed}",
                unit="step",
                leave=False,
            )
        tm = {"fmi_get_set": 0.0, "doStep_plant": 0.0, "doStep_ctrl": 0.0} if timing else None
        loop0 = time.perf_counter()
        try:
            for k0 in range(0, n + 1, chunk):
                k1 = min(n + 1, k0 + chunk)
                self._advance(recs, k0, k1, n, ts, step, tm)
                if bar is not None:
                    bar.update(min(k1, n) - min(k0, n))
        except CoSimError as exc:
            # the record up to the failure, for plots and diagnosis: exc.result
            recs = {k: v[: exc.rows] for k, v in recs.items()}
            exc.result = self._result(
                recs, exc.rows, ts, case, method, seed, cp, pp, gp, time.perf_counter() - wall0, None
            )
            exc.result.failed_at = exc.t
            raise
        finally:
            if bar is not None:
                bar.close()
        t_loop = time.perf_counter() - loop0
        self.plant.state = self.ctrl.state = "initialized"
        if self.guidance is not None:
            self.guidance.state = "initialized"
        if timing:
            tm.update(init=t_init, loop=t_loop, steps=n, record_rows=n + 1)
            tm["python_overhead"] = t_loop - tm["fmi_get_set"] - tm["doStep_plant"] - tm["doStep_ctrl"]
        return self._result(recs, n + 1, ts, case, method, seed, cp, pp, gp, time.perf_counter() - wall0, tm)

    def _result(self, recs, rows, ts, case, method, seed, cp, pp, gp, wall, tm) -> Result:
        t = np.array(ts[:rows])
        plant = {
            **self.p_meas.split(recs["pm"]),
            **self.p_rest.split(recs["pr"]),
            **_bools(self.plant, self.p_bool.split(recs["pi"])),
        }
        ctrl = {**self.c_real.split(recs["cr"]), **_bools(self.ctrl, self.c_bool.split(recs["ci"]))}
        g = self.guidance
        guidance = {} if g is None else self.g_ref.split(recs["gr"])
        log = list(self.plant.log) + list(self.ctrl.log) + (list(g.log) if g is not None else [])
        res = Result(
            t=t,
            plant=plant,
            ctrl=ctrl,
            case=case,
            method=method,
            seed=seed,
            params={**self.ctrl.start_values(), **cp},
            plant_params={**self.plant.start_values(), **pp},
            guidance=guidance,
            guidance_params={} if g is None else {**g.start_values(), **gp},
            wall_s=wall,
            timing=tm,
            log=log,
        )
        return res

    def _fail(self, slave: BaseSlave, what: str, status: int, rows: int, t: float):
        """Raise CoSimError for the call `what` ("DoStep", ...: its name without the standard's
        prefix); `rows` = how many record rows are complete (for `exc.result`)."""
        slave.state = "error"
        exc = CoSimError(
            f"{slave.md.modelName}: {slave.prefix}{what} returned {STATUS[min(status, 5)]} "
            f"at t = {t:.6g}: {slave.last_messages()}"
        )
        exc.rows, exc.t = rows, t
        raise exc

    def _advance(self, recs, k0, k1, n, ts, h, tm=None):
        """Steps k0..k1-1 of the master algorithm at the communication points `ts`; the hot
        loop (see the module doc). With `tm` (a dict of seconds), each FMU call is timed into
        its group: fmi_get_set, doStep_plant, doStep_ctrl (the guidance's with the plant's)."""
        p, c, g = self.plant, self.ctrl, self.guidance
        # One port per exchange (odin_fmu.slave.Port): the entry point and its ctypes arguments.
        pm = p.port("get_real", self.p_meas)
        cm = c.port("set_real", self.c_meas)
        cr = c.port("get_real", self.c_real)
        pu = p.port("set_real", self.p_u)
        pr = p.port("get_real", self.p_rest)
        pb = p.port("get_bool", self.p_bool) if self.p_bool.n else None
        cb = c.port("get_bool", self.c_bool) if self.c_bool.n else None
        ps, cs = p.step_port(h), c.step_port(h)
        gr = cref = gs = None
        if g is not None:
            gr, gs = g.port("get_real", self.g_ref), g.step_port(h)
            cref = c.port("set_real", self.c_ref)
        if tm is not None:
            for q in (pm, cm, cr, pu, pr, pb, cb, gr, cref):
                if q is not None:
                    q.fn = _timed(q.fn, tm, "fmi_get_set")
            ps.fn, cs.fn = _timed(ps.fn, tm, "doStep_plant"), _timed(cs.fn, tm, "doStep_ctrl")
            if gs is not None:
                gs.fn = _timed(gs.fn, tm, "doStep_plant")
        # The row k of each record: its address, advanced by the row stride.
        rows = [recs[k] for k in ("pm", "pr", "cr", "pi", "ci", "gr")]
        spm, spr, scr, spi, sci, sgr = (r.strides[0] for r in rows)
        apm, apr, acr, api, aci, agr = (r.ctypes.data + k0 * r.strides[0] for r in rows)
        pm_f, pm_a, pm_v, cm_f, cm_a, cm_v = pm.fn, pm.args, pm.values, cm.fn, cm.args, cm.values
        cr_f, cr_a, cr_v, pu_f, pu_a, pu_v = cr.fn, cr.args, cr.values, pu.fn, pu.args, pu.values
        pr_f, pr_a, pr_v = pr.fn, pr.args, pr.values
        ps_f, ps_a, ps_t, cs_f, cs_a = ps.fn, ps.args, ps.t, cs.fn, cs.args
        fail = self._fail
        for k in range(k0, k1):
            tk = ts[k]
            if g is not None:
                gr.values.value = cref.values.value = agr
                s = gr.fn(*gr.args)
                if s > 1:
                    fail(g, "GetReal(eta_d, eta_d_dot, eta_d_ddot)", s, k, tk)
                s = cref.fn(*cref.args)
                if s > 1:
                    fail(c, "SetReal(eta_d_in, eta_d_dot_in, eta_d_ddot_in)", s, k, tk)
                agr += sgr
            pm_v.value = cm_v.value = apm
            s = pm_f(*pm_a)
            if s > 1:
                fail(p, "GetReal(eta_meas, nu_meas)", s, k, tk)
            s = cm_f(*cm_a)
            if s > 1:
                fail(c, "SetReal(eta_meas, nu_meas)", s, k, tk)
            cr_v.value = pu_v.value = acr
            s = cr_f(*cr_a)
            if s > 1:
                fail(c, "GetReal(outputs)", s, k, tk)
            s = pu_f(*pu_a)
            if s > 1:
                fail(p, "SetReal(u)", s, k, tk)
            pr_v.value = apr
            s = pr_f(*pr_a)
            if s > 1:
                fail(p, "GetReal(outputs)", s, k, tk)
            if cb is not None:
                cb.values.value = aci
                s = cb.fn(*cb.args)
                if s > 1:
                    fail(c, "GetBoolean(outputs)", s, k, tk)
            if pb is not None:
                pb.values.value = api
                s = pb.fn(*pb.args)
                if s > 1:
                    fail(p, "GetBoolean(outputs)", s, k, tk)
            if k < n:
                ps_t.value = tk
                s = ps_f(*ps_a)
                if s > 1:
                    fail(p, "DoStep", s, k + 1, tk)
                cs.t.value = tk
                s = cs_f(*cs_a)
                if s > 1:
                    fail(c, "DoStep", s, k + 1, tk)
                if g is not None:
                    gs.t.value = tk
                    s = gs.fn(*gs.args)
                    if s > 1:
                        fail(g, "DoStep", s, k + 1, tk)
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


def _bools(slave: BaseSlave, d: dict) -> dict:
    """The Boolean outputs (read as the standard's Boolean: a C int, or a byte) as bool arrays."""
    return {name: a.astype(bool) if slave.var(name).type == "Boolean" else a for name, a in d.items()}


def run(
    plant_fmu=None,
    ctrl_fmu=None,
    case: int | None = 1,
    method: int = 1,
    seed: int = 1,
    stop: float = 100.0,
    step: float = 0.01,
    plant_params: dict | None = None,
    ctrl_params: dict | None = None,
    progress: bool = False,
    timing: bool = False,
    dist=None,
    times: str = "computed",
    guidance_fmu=None,
    fmi: int = 2,
) -> Result:
    """One co-simulation with fresh instances (use `CoSim` for many runs)."""
    with CoSim(plant_fmu, ctrl_fmu, dist=dist, guidance_fmu=guidance_fmu, fmi=fmi) as cs:
        return cs.run(
            case=case,
            method=method,
            seed=seed,
            stop=stop,
            step=step,
            plant_params=plant_params,
            ctrl_params=ctrl_params,
            progress=progress,
            timing=timing,
            times=times,
        )


def ffi_overhead(cs: CoSim, calls: int = 100_000) -> float:
    """Seconds per foreign call of an empty GetReal (no value references) through the plant's
    port, as the stepping loop makes it: the fixed cost of one call."""
    buf = np.empty(1)
    q = cs.plant.port("get_real", cs.plant.block([]))
    q.values.value = buf.ctypes.data
    f, args = q.fn, q.args
    t0 = time.perf_counter()
    for _ in range(calls):
        f(*args)
    return (time.perf_counter() - t0) / calls
