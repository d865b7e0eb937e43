"""Running an SSP package on odin_fmu's master (`SspSim`, `run`), and on fmpy's own SSP
master for comparison (`fmpy_run`, `fmpy_scheme`, `fmpy_compare`; SSP 1.0 only).

`SspSim` runs either package: the FMUs' FMI version (read from the FMUs in the archive) picks
the master, `CoSim(fmi=2)` for the SSP 1.0 package's FMI 2.0 FMUs, `CoSim(fmi=3)` (through
`odin_fmu.slave3.Slave3`) for the SSP 2.0 package's FMI 3.0 FMUs; an array connection of the
SSP 2.0 package (`ctrl.u -> plant.u`) stands for its elements (`read.element_connections`).

`fmpy.ssp.simulation.simulate_ssp` (fmpy 0.3.32) runs the package too (after validating
SystemStructure.ssd and the .ssv against the same XSDs), but with another coupling scheme than
docs/interface.md's, so it cannot give our master's closed loop (python/tests/package/test_three_masters.py
measures how far apart the two are). Read from fmpy/ssp/simulation.py:

- every connector starts at 0.0 (`connector.value = 0.0`, then `set_value` on every input
  before the first doStep): step 0 runs the plant with u = 0 and the controller with
  eta_meas = nu_meas = 0; no start value of the SSD or the FMUs can change that;
- it is a Jacobi scheme: per component, in element order, set its inputs from the last
  exchange, doStep, read its outputs; the connections are applied after all stepped. So the
  plant gets the u the controller computed before its previous step, from eta_meas(t_{k-1}),
  instead of u(t_k) from eta_meas(t_k); our controller has direct feedthrough, as it must
  (docs/interface.md), so this is a one-step delay in the loop, not a rounding;
- it ignores the .ssd's ParameterBindings (values only through its `parameter_set` argument,
  with hierarchical names) and reads only SystemStructure.ssd. Case 1 needs no bindings (its
  values are every FMU's start values), so for Case 1 this costs nothing;
- it sums its time (`time += step_size`, `while time < stop_time`): for 10 s that is 1001
  steps ending at 10.01 s (and 10000 for 100 s). The FMUs step from their own clocks, so the
  summed times change nothing: `fmpy_scheme`, the same scheme written out on odin_fmu's
  Slaves with computed times t_k = k h, gives fmpy's result bit for bit;
- it calls setupExperiment without a stop time, and labels the outputs read after
  doStep(t, h) with t. (Its set_value also turns every Boolean parameter into true,
  `value != 0.0` on the string; no .ssv here has one.)
"""

from __future__ import annotations

import hashlib
import posixpath
import tempfile
import zipfile
from pathlib import Path

import numpy as np
from fmpy import read_model_description

from ..master import CoSim, Result
from ..slave import split_name
from .layout import (
    CTRL,
    FMU_MIME,
    GUIDANCE,
    PLANT,
    REFERENCE_WIRING,
    STEP,
    default_ssp,
    fmi_of,
    ssv_entry,
    variant,
)
from .read import Component, SystemSpec, _value, element_connections, read


# ============================================================================ running
def cosim_wiring(cs: CoSim, plant: str = PLANT, ctrl: str = CTRL, guidance: str = GUIDANCE) -> set:
    """The connections CoSim's master makes, read off its value-reference tables: the first
    n_meas plant outputs it reads go to `c_meas_vr`, the first n_u controller outputs to
    `p_u`, and a guidance's outputs to `c_ref`: the Blocks' values element by element, named
    `u[j]` for an FMI 3.0 array's element as for FMI 2.0's structured scalar)."""
    out = set()
    pairs = [
        (plant, cs.p_meas.element_names()[: cs.n_meas], ctrl, cs.c_meas.element_names()),
        (ctrl, cs.c_real.element_names()[: cs.n_u], plant, cs.p_u.element_names()),
    ]
    if cs.guidance is not None:
        pairs.append((guidance, cs.g_ref.element_names(), ctrl, cs.c_ref.element_names()))
    for src, outs, dst, ins in pairs:
        out.update((src, o, dst, i) for o, i in zip(outs, ins))
    return out


def _roles(spec: SystemSpec) -> tuple[str, str, str | None]:
    """(plant, controller, guidance or None) component names: the plant is the element the
    commands `u[j]` (docs/interface.md's names) flow into, the controller the one they come
    from, a guidance the element whose outputs flow into the controller's reference inputs."""
    if len(spec.components) not in (2, 3):
        raise ValueError(f"{spec.ssd}: {len(spec.components)} components, the master couples 2 or 3")
    u = {(se, ee) for se, _, ee, ec in spec.connections if split_name(ec)[0] == "u"}
    if len(u) != 1:
        raise ValueError(f"{spec.ssd}: cannot tell the plant (u[j] connections {sorted(u)})")
    ((ctrl, plant),) = u
    inputs = {i for _, i in REFERENCE_WIRING}
    g = {se for se, _, ee, ec in spec.connections if ee == ctrl and split_name(ec)[0] in inputs}
    if len(g) > 1 or (len(spec.components) == 3) != bool(g):
        raise ValueError(f"{spec.ssd}: cannot tell the guidance (reference inputs fed by {sorted(g)})")
    guidance = next(iter(g), None)
    if set(spec.components) != {plant, ctrl} | ({guidance} if guidance else set()):
        raise ValueError(
            f"{spec.ssd}: components {sorted(spec.components)} are not plant "
            f"{plant!r}, controller {ctrl!r} and guidance {guidance!r}"
        )
    return plant, ctrl, guidance


def _check(spec: SystemSpec, cs: CoSim, plant: str, ctrl: str, guidance: str | None = None) -> None:
    """Components are co-simulation FMUs; connectors match the FMU's own variables (name,
    causality, type, an FMI 3.0 array's dimensions); the connections, element by element, are
    exactly CoSim's wiring."""
    roles = [(plant, cs.plant), (ctrl, cs.ctrl)] + ([(guidance, cs.guidance)] if guidance else [])
    for role, slave in roles:
        comp = spec.components[role]
        if comp.type != FMU_MIME or comp.implementation not in ("any", "CoSimulation"):
            raise ValueError(f"{role}: type {comp.type}, implementation {comp.implementation}")
        md_vars = {v.name: v for v in slave.md.modelVariables}
        for c in comp.connectors.values():
            v = md_vars.get(c.name)
            if v is None:
                raise ValueError(f"{role}.{c.name}: no such variable in {comp.source}")
            if c.kind != v.causality:
                raise ValueError(f"{role}.{c.name}: kind {c.kind}, FMU causality {v.causality}")
            if c.type is not None and c.type != v.type:
                raise ValueError(f"{role}.{c.name}: ssc:{c.type}, FMU {v.type}")
            if c.dims != tuple(getattr(v, "shape", None) or ()):
                raise ValueError(f"{role}.{c.name}: dimensions {c.dims}, FMU {v.shape}")
    for se, sc, ee, ec in spec.connections:
        for e, n, kind in ((se, sc, "output"), (ee, ec, "input")):
            c = spec.components.get(e, Component("", "", "", "", {})).connectors.get(n)
            if c is None or c.kind != kind:
                raise ValueError(f"connection {se}.{sc} -> {ee}.{ec}: {e}.{n} is no {kind} connector")
    elements = element_connections(spec)
    want, have = cosim_wiring(cs, plant, ctrl, guidance or GUIDANCE), set(elements)
    if len(elements) != len(have) or want != have:
        raise ValueError(
            f"{spec.ssd}: the connections are not the master's wiring: "
            f"missing {sorted(want - have)}, extra {sorted(have - want)}"
        )


def _arguments(spec: SystemSpec, cs: CoSim, plant: str, ctrl: str, guidance: str | None = None) -> dict:
    """The bound parameter values as CoSim.run arguments."""

    def bound(slave, role):
        return {
            n: _value(slave.lookup(n)[0], t, v)
            for n, (t, v) in spec.parameters[role].items()
            if _known(slave, n, role)
        }

    pp, cp = bound(cs.plant, plant), bound(cs.ctrl, ctrl)
    out = dict(plant_params=pp, ctrl_params=cp)
    if guidance is not None:
        out["guidance_params"] = bound(cs.guidance, guidance)
    if "noise_seed" in pp:
        out["seed"] = pp.pop("noise_seed")
    if "method" in cp:
        out["method"] = cp.pop("method")
    return out


def _known(slave, name: str, role: str) -> bool:
    try:
        slave.lookup(name)
    except KeyError:
        raise KeyError(f"parameter {role}.{name}: {slave.md.modelName} has no such variable") from None
    return True


class SspSim:
    """One .ssd of a package on odin_fmu's master: the FMUs taken from the archive (one
    CoSim, reused between runs, `CoSim(fmi=3)` for FMI 3.0 FMUs; with a guidance component,
    CoSim with that guidance FMU), the wiring checked against CoSim's, parameters from the
    bindings.

        with SspSim("dist/OdinClosedLoop.ssp", ssd="Case2.ssd") as s:
            res = s.run(stop=10.0)
    """

    def __init__(self, ssp=None, ssd: str = "SystemStructure.ssd", case: int | None = None):
        self.ssp = Path(ssp or default_ssp())
        self.spec = read(self.ssp, variant(case) if case is not None else ssd)
        self.case = case
        self.plant_name, self.ctrl_name, self.guidance_name = _roles(self.spec)
        comps = [
            self.spec.components[n]
            for n in (self.plant_name, self.ctrl_name, self.guidance_name)
            if n is not None
        ]
        with tempfile.TemporaryDirectory(prefix="odin_ssp_") as d, zipfile.ZipFile(self.ssp) as zf:
            files = []
            for comp in comps:
                f = Path(d) / f"{comp.name}_{posixpath.basename(comp.source)}"
                f.write_bytes(zf.read(comp.source))
                files.append(f)
            self.fmu_sha256 = {
                c.source: hashlib.sha256(f.read_bytes()).hexdigest() for c, f in zip(comps, files)
            }
            fmis = {fmi_of(read_model_description(str(f), validate=False)) for f in files}
            if len(fmis) != 1:
                raise ValueError(f"{self.spec.ssd}: FMUs of FMI {sorted(fmis)}; the master runs one")
            self.fmi = fmis.pop()
            # Slave extracts each FMU right away
            self.cosim = CoSim(
                files[0], files[1], guidance_fmu=files[2] if len(files) > 2 else None, fmi=self.fmi
            )
        try:
            names = (self.plant_name, self.ctrl_name, self.guidance_name)
            _check(self.spec, self.cosim, *names)
            self.arguments = _arguments(self.spec, self.cosim, *names)
        except Exception:
            self.cosim.close()
            raise

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self.cosim.close()

    def run(
        self,
        seed: int | None = None,
        stop: float | None = None,
        step: float | None = None,
        start: float | None = None,
        **kw,
    ) -> Result:
        """CoSim.run with the package's parameters and experiment; arguments override them."""
        a = dict(self.arguments)
        a["plant_params"] = {**a["plant_params"], **kw.pop("plant_params", {})}
        a["ctrl_params"] = {**a["ctrl_params"], **kw.pop("ctrl_params", {})}
        if "guidance_params" in a or "guidance_params" in kw:
            a["guidance_params"] = {**a.get("guidance_params", {}), **kw.pop("guidance_params", {})}
        if seed is not None:
            a["seed"] = seed
        res = self.cosim.run(
            case=None,
            start=self.spec.start if start is None else start,
            stop=self.spec.stop if stop is None else stop,
            step=step or self.spec.step or STEP,
            **a,
            **kw,
        )
        res.case = self.case
        return res


def run(ssp=None, case=1, ssd: str | None = None, **kw) -> Result:
    """One run of a package variant (`case` picks SystemStructure.ssd / CaseN.ssd / Guided.ssd
    with `case=GUIDED`, `ssd` names one) on odin_fmu's master."""
    with SspSim(ssp, case=None if ssd else case, ssd=ssd or "SystemStructure.ssd") as s:
        return s.run(**kw)


def bitwise_equal(a: Result, b: Result) -> list[str]:
    """Names of the arrays that differ (empty: every output of every FMU and t are ==)."""
    bad = [] if (a.t.shape == b.t.shape and np.array_equal(a.t, b.t)) else ["t"]
    for side in ("plant", "ctrl", "guidance"):
        x, y = getattr(a, side), getattr(b, side)
        if set(x) != set(y):
            bad.append(f"{side} outputs {sorted(set(x) ^ set(y))}")
        for k in sorted(set(x) & set(y)):
            if x[k].shape != y[k].shape or not np.array_equal(x[k], y[k]):
                bad.append(f"{side}.{k}")
    return bad


# ============================================================================ fmpy.ssp
def fmpy_run(ssp=None, case: int = 1, stop: float = 10.0, step: float = STEP, bindings: bool = True):
    """fmpy's own SSP simulation (fmpy.ssp.simulation.simulate_ssp). It reads only
    SystemStructure.ssd and ignores its ParameterBindings, so with `bindings` the case's two
    .ssv files are read with fmpy's read_ssv and passed as one `parameter_set` with
    hierarchical names (`ctrl.k1` is what its set_parameters expects); without, fmpy runs the
    FMUs' start values (which are Case 1). Returns fmpy's structured array (columns
    `plant.eta[1]`, ...)."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv

    ssp = str(ssp or default_ssp())
    _ssp1(ssp)
    if not bindings:
        return simulate_ssp(ssp, start_time=0.0, stop_time=stop, step_size=step)
    sets = {comp: read_ssv(ssp, resource=ssv_entry(case, comp)) for comp in (PLANT, CTRL)}
    for comp, s in sets.items():
        for p in s.parameters:
            p.name = f"{comp}.{p.name}"
    ps = sets[CTRL]
    ps.parameters = sets[PLANT].parameters + sets[CTRL].parameters
    return simulate_ssp(ssp, start_time=0.0, stop_time=stop, step_size=step, parameter_set=ps)


def _ssp1(ssp, ssd: str = "SystemStructure.ssd") -> SystemSpec:
    """The .ssd, which must be SSP 1.0's: fmpy.ssp reads SSP 1.0 with FMI 2.0 FMUs only."""
    spec = read(ssp, ssd)
    if spec.version != "1.0":
        raise ValueError(f"{ssp}:{ssd} is SSP {spec.version}; fmpy's SSP master reads SSP 1.0 (FMI 2.0) only")
    return spec


def fmpy_steps(start: float, stop: float, step: float) -> list[float]:
    """fmpy's communication points: `time = start; while time < stop: ...; time += step`."""
    out, t = [], start
    while t < stop:
        out.append(t)
        t += step
    return out


def fmpy_scheme(
    ssp=None, case=1, stop: float = 10.0, step: float = STEP, times: str = "computed", start: str = "zero"
) -> np.ndarray:
    """fmpy.ssp's coupling scheme (see the module doc) written out on odin_fmu's Slaves, for
    one variant of a package, with no parameter bindings (as fmpy): as many steps as fmpy takes
    (`fmpy_steps`), at fmpy's summed times (`times="summed"`) or at t_k = k h ("computed").
    `start="zero"` starts every connector at 0.0 as fmpy does; "outputs" (not fmpy) first
    exchanges the FMUs' outputs at the start time, in element order, twice (so the controller's
    first u is computed from the plant's first measurement). Returns a structured array like
    fmpy's: `time` and a column `<component>.<connector>` per Real input and output."""
    if times not in ("computed", "summed") or start not in ("zero", "outputs"):
        raise ValueError(f"times = {times!r}, start = {start!r}")
    from ..slave2 import Slave2

    spec = _ssp1(ssp or default_ssp(), variant(case))
    summed = fmpy_steps(spec.start, stop, step)
    ts = summed if times == "summed" else [spec.start + k * step for k in range(len(summed))]
    names, slaves, package = list(spec.components), {}, ssp or default_ssp()
    try:
        with tempfile.TemporaryDirectory(prefix="odin_fmpy_") as d, zipfile.ZipFile(package) as zf:
            for n in names:
                f = Path(d) / f"{n}_{posixpath.basename(spec.components[n].source)}"
                f.write_bytes(zf.read(spec.components[n].source))
                slaves[n] = Slave2(f, n)  # extracts the FMU right away
        ports = {
            n: {
                k: [
                    c.name for c in spec.components[n].connectors.values() if c.kind == k and c.type == "Real"
                ]
                for k in ("input", "output")
            }
            for n in names
        }
        vrs = {
            n: {k: [slaves[n].fmi_variables[c].valueReference for c in ports[n][k]] for k in ports[n]}
            for n in names
        }
        value = {(n, c): 0.0 for n in names for k in ports[n] for c in ports[n][k]}
        for n in names:
            slaves[n].initialize({}, spec.start, None)  # setupExperiment without a stop time

        def exchange():
            for se, sc, ee, ec in spec.connections:
                value[(ee, ec)] = value[(se, sc)]

        def read_outputs(n):
            for c, x in zip(ports[n]["output"], slaves[n].fmu.getReal(vrs[n]["output"])):
                value[(n, c)] = x

        def set_inputs(n):
            if vrs[n]["input"]:
                slaves[n].fmu.setReal(vrs[n]["input"], [value[(n, c)] for c in ports[n]["input"]])

        if start == "outputs":
            for _ in range(2):
                for n in names:
                    set_inputs(n)
                    read_outputs(n)
                exchange()
        columns = [(n, c) for n in names for k in ("input", "output") for c in ports[n][k]]
        rows = np.empty((len(ts), 1 + len(columns)))
        for k, t in enumerate(ts):
            for n in names:
                set_inputs(n)
                slaves[n].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                read_outputs(n)
            exchange()
            rows[k, 0] = t
            rows[k, 1:] = [value[col] for col in columns]
    finally:
        for sl in slaves.values():
            sl.free()
    dtype = [("time", np.float64)] + [(f"{n}.{c}", np.float64) for n, c in columns]
    return np.rec.fromarrays(rows.T, dtype=dtype).view(np.ndarray)


def fmpy_compare(fm, ref: Result) -> dict:
    """How fmpy's result relates to the master's over the common steps k. fmpy's row k holds
    the outputs read after doStep(t_k, h): `eta` at t_{k+1} (compared with the master's
    eta[k+1]) and `u_s`, the thrust of the input applied over [t_k, t_k + h) (compared with
    the master's u_s[k]); its `time` column is its summed time."""

    def cols(base, n):
        return np.stack([fm[f"{PLANT}.{base}[{i}]"] for i in range(1, n + 1)], axis=1)

    eta, us = cols("eta", 6), cols("u_s", 8)
    n = min(len(fm), len(ref.t) - 1)
    d_eta, d_us = np.abs(eta[:n] - ref.eta[1 : n + 1]), np.abs(us[:n] - ref.u_s[:n])
    return dict(
        rows=len(fm),
        master_steps=len(ref.t) - 1,
        time_last=float(fm["time"][-1]),
        time_equal_kh=bool(np.array_equal(fm["time"][:n], ref.t[:n])),
        u_s_step0_fmpy=us[0].tolist(),
        u_s_step0_master=ref.u_s[0].tolist(),
        eta_step0_max_abs_diff=float(d_eta[0].max()),
        eta_max_abs_diff=float(d_eta.max()),
        u_s_max_abs_diff=float(d_us.max()),
        bitwise=bool(np.array_equal(eta[:n], ref.eta[1 : n + 1]) and np.array_equal(us[:n], ref.u_s[:n])),
    )
