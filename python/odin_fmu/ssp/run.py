"""Running an SSP package on odin_fmu's master (`SspSim`, `run`), and on fmpy's own SSP
master for comparison (`fmpy_run`, `fmpy_compare`).

`fmpy.ssp.simulation.simulate_ssp` (fmpy 0.3.32) runs the package too (after validating
SystemStructure.ssd and the .ssv against the same XSDs), but it is a different master and
does not reproduce ours (see `fmpy_run`, `fmpy_compare` and `python examples/ssp.py fmpy`):
it ignores the .ssd's ParameterBindings (values only through its `parameter_set` argument)
and the variants; it starts every connector at 0.0 instead of reading the FMUs' outputs, so
step 0 runs the plant with u = 0 and the controller with eta_meas = nu_meas = 0; it is a
Jacobi scheme (per component: set its inputs from the last exchange, doStep, read its
outputs; the connections are applied after both stepped), so the plant gets the u the
controller computed in the previous step from eta_meas(t_{k-1}) instead of u(t_k) from
eta_meas(t_k) (our controller has direct feedthrough); it sums its time
(`time += step_size`, `while time < stop_time`) where ours computes t_k = k h, which for 10 s
gives 1001 steps ending at 10.01 s (and 10000 for 100 s); it calls setupExperiment without a
stop time; it labels the outputs read after doStep(t, h) with t. (Its set_value also turns
every Boolean parameter into true, `value != 0.0` on the string; no .ssv here has one.)
"""
from __future__ import annotations

import hashlib
import posixpath
import tempfile
import zipfile
from pathlib import Path

import numpy as np

from ..master import CoSim, Result
from ..slave import split_name
from .layout import CTRL, FMU_MIME, PLANT, STEP, default_ssp, ssv_entry, variant
from .read import Component, SystemSpec, _value, read


# ============================================================================ running
def cosim_wiring(cs: CoSim, plant: str = PLANT, ctrl: str = CTRL) -> set:
    """The connections CoSim's master makes, read off its value-reference tables: the first
    n_meas plant outputs it reads go to `c_meas_vr`, the first n_u controller outputs to `p_u_vr`."""
    p_name = {v.valueReference: v.name for v in cs.plant.md.modelVariables}
    c_name = {v.valueReference: v.name for v in cs.ctrl.md.modelVariables}
    out = set()
    for v, vr in zip(cs.p_meas.vars[:cs.n_meas], cs.c_meas_vr):
        out.add((plant, v.name, ctrl, c_name[vr]))
    for v, vr in zip(cs.c_real.vars[:cs.n_u], cs.p_u_vr):
        out.add((ctrl, v.name, plant, p_name[vr]))
    return out


def _roles(spec: SystemSpec) -> tuple[str, str]:
    """(plant, controller) component names: the plant is the element the commands `u[j]`
    (docs/interface.md's names) flow into."""
    if len(spec.components) != 2:
        raise ValueError(f"{spec.ssd}: {len(spec.components)} components, the master couples 2")
    ends = {ee for _, _, ee, ec in spec.connections if split_name(ec)[0] == "u"}
    if len(ends) != 1:
        raise ValueError(f"{spec.ssd}: cannot tell the plant (u[j] connections end at {ends})")
    (plant,) = ends
    (ctrl,) = set(spec.components) - {plant}
    return plant, ctrl


def _check(spec: SystemSpec, cs: CoSim, plant: str, ctrl: str) -> None:
    """Components are co-simulation FMUs; connectors match the FMU variables (name, causality,
    type); the connections are exactly CoSim's wiring."""
    for role, slave in ((plant, cs.plant), (ctrl, cs.ctrl)):
        comp = spec.components[role]
        if comp.type != FMU_MIME or comp.implementation not in ("any", "CoSimulation"):
            raise ValueError(f"{role}: type {comp.type}, implementation {comp.implementation}")
        for c in comp.connectors.values():
            v = slave.vars.get(c.name)
            if v is None:
                raise ValueError(f"{role}.{c.name}: no such variable in {comp.source}")
            if c.kind != v.causality:
                raise ValueError(f"{role}.{c.name}: kind {c.kind}, FMU causality {v.causality}")
            if c.type is not None and c.type != v.type:
                raise ValueError(f"{role}.{c.name}: ssc:{c.type}, FMU {v.type}")
    for se, sc, ee, ec in spec.connections:
        for e, n, kind in ((se, sc, "output"), (ee, ec, "input")):
            c = spec.components.get(e, Component("", "", "", "", {})).connectors.get(n)
            if c is None or c.kind != kind:
                raise ValueError(f"connection {se}.{sc} -> {ee}.{ec}: {e}.{n} is no {kind} connector")
    want, have = cosim_wiring(cs, plant, ctrl), set(spec.connections)
    if len(spec.connections) != len(have) or want != have:
        raise ValueError(f"{spec.ssd}: the connections are not the master's wiring: "
                         f"missing {sorted(want - have)}, extra {sorted(have - want)}")


def _arguments(spec: SystemSpec, cs: CoSim, plant: str, ctrl: str) -> dict:
    """The bound parameter values as CoSim.run arguments."""
    pp = {n: _value(cs.plant.vars[n], t, v) for n, (t, v) in spec.parameters[plant].items()
          if _known(cs.plant, n, plant)}
    cp = {n: _value(cs.ctrl.vars[n], t, v) for n, (t, v) in spec.parameters[ctrl].items()
          if _known(cs.ctrl, n, ctrl)}
    out = dict(plant_params=pp, ctrl_params=cp)
    if "noise_seed" in pp:
        out["seed"] = pp.pop("noise_seed")
    if "method" in cp:
        out["method"] = cp.pop("method")
    return out


def _known(slave, name: str, role: str) -> bool:
    if name not in slave.vars:
        raise KeyError(f"parameter {role}.{name}: {slave.md.modelName} has no such variable")
    return True


class SspSim:
    """One .ssd of a package on odin_fmu's master: the FMUs taken from the archive (one
    CoSim, reused between runs), the wiring checked against CoSim's, parameters from the
    bindings.

        with SspSim("dist/OdinClosedLoop.ssp", ssd="Case2.ssd") as s:
            res = s.run(stop=10.0)
    """

    def __init__(self, ssp=None, ssd: str = "SystemStructure.ssd", case: int | None = None):
        self.ssp = Path(ssp or default_ssp())
        self.spec = read(self.ssp, variant(case) if case is not None else ssd)
        self.case = case
        self.plant_name, self.ctrl_name = _roles(self.spec)
        pc, cc = self.spec.components[self.plant_name], self.spec.components[self.ctrl_name]
        with tempfile.TemporaryDirectory(prefix="odin_ssp_") as d, zipfile.ZipFile(self.ssp) as zf:
            files = []
            for comp in (pc, cc):
                f = Path(d) / f"{comp.name}_{posixpath.basename(comp.source)}"
                f.write_bytes(zf.read(comp.source))
                files.append(f)
            self.fmu_sha256 = {c.source: hashlib.sha256(f.read_bytes()).hexdigest()
                               for c, f in zip((pc, cc), files)}
            self.cosim = CoSim(*files)  # Slave extracts each FMU right away
        try:
            _check(self.spec, self.cosim, self.plant_name, self.ctrl_name)
            self.arguments = _arguments(self.spec, self.cosim, self.plant_name, self.ctrl_name)
        except Exception:
            self.cosim.close()
            raise

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self.cosim.close()

    def run(self, seed: int | None = None, stop: float | None = None, step: float | None = None,
            start: float | None = None, **kw) -> Result:
        """CoSim.run with the package's parameters and experiment; arguments override them."""
        a = dict(self.arguments)
        a["plant_params"] = {**a["plant_params"], **kw.pop("plant_params", {})}
        a["ctrl_params"] = {**a["ctrl_params"], **kw.pop("ctrl_params", {})}
        if seed is not None:
            a["seed"] = seed
        res = self.cosim.run(case=None, start=self.spec.start if start is None else start,
                             stop=self.spec.stop if stop is None else stop,
                             step=step or self.spec.step or STEP, **a, **kw)
        res.case = self.case
        return res


def run(ssp=None, case: int = 1, ssd: str | None = None, **kw) -> Result:
    """One run of a package variant (`case` picks SystemStructure.ssd / CaseN.ssd, `ssd` names
    one) on odin_fmu's master."""
    with SspSim(ssp, case=None if ssd else case, ssd=ssd or "SystemStructure.ssd") as s:
        return s.run(**kw)


def bitwise_equal(a: Result, b: Result) -> list[str]:
    """Names of the arrays that differ (empty: every output of both FMUs and t are ==)."""
    bad = [] if (a.t.shape == b.t.shape and np.array_equal(a.t, b.t)) else ["t"]
    for side in ("plant", "ctrl"):
        x, y = getattr(a, side), getattr(b, side)
        if set(x) != set(y):
            bad.append(f"{side} outputs {sorted(set(x) ^ set(y))}")
        for k in sorted(set(x) & set(y)):
            if x[k].shape != y[k].shape or not np.array_equal(x[k], y[k]):
                bad.append(f"{side}.{k}")
    return bad


# ============================================================================ fmpy.ssp
def fmpy_run(ssp=None, case: int = 1, stop: float = 10.0, step: float = STEP):
    """fmpy's own SSP simulation (fmpy.ssp.simulation.simulate_ssp). It reads only
    SystemStructure.ssd and ignores its ParameterBindings, so the case's two .ssv files are read
    with fmpy's read_ssv and passed as one `parameter_set` with hierarchical names (`ctrl.k1`
    is what its set_parameters expects). Returns fmpy's structured array (columns
    `plant.eta[1]`, ...)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    ssp = str(ssp or default_ssp())
    sets = {comp: read_ssv(ssp, resource=ssv_entry(case, comp)) for comp in (PLANT, CTRL)}
    for comp, s in sets.items():
        for p in s.parameters:
            p.name = f"{comp}.{p.name}"
    ps = sets[CTRL]
    ps.parameters = sets[PLANT].parameters + sets[CTRL].parameters
    return simulate_ssp(ssp, start_time=0.0, stop_time=stop, step_size=step, parameter_set=ps)


def fmpy_compare(fm, ref: Result) -> dict:
    """How fmpy's result relates to the master's over the common steps k. fmpy's row k holds
    the outputs read after doStep(t_k, h): `eta` at t_{k+1} (compared with the master's
    eta[k+1]) and `u_s`, the thrust of the input applied over [t_k, t_k + h) (compared with
    the master's u_s[k]); its `time` column is its summed time."""
    def cols(base, n):
        return np.stack([fm[f"{PLANT}.{base}[{i}]"] for i in range(1, n + 1)], axis=1)
    eta, us = cols("eta", 6), cols("u_s", 8)
    n = min(len(fm), len(ref.t) - 1)
    d_eta, d_us = np.abs(eta[:n] - ref.eta[1:n + 1]), np.abs(us[:n] - ref.u_s[:n])
    return dict(rows=len(fm), master_steps=len(ref.t) - 1, time_last=float(fm["time"][-1]),
                time_equal_kh=bool(np.array_equal(fm["time"][:n], ref.t[:n])),
                u_s_step0_fmpy=us[0].tolist(), u_s_step0_master=ref.u_s[0].tolist(),
                eta_step0_max_abs_diff=float(d_eta[0].max()),
                eta_max_abs_diff=float(d_eta.max()), u_s_max_abs_diff=float(d_us.max()),
                bitwise=bool(np.array_equal(eta[:n], ref.eta[1:n + 1])
                             and np.array_equal(us[:n], ref.u_s[:n])))
