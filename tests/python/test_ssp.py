"""The SSP 1.0 package of the closed loop (odin_fmu.ssp): build, schema, layout, wiring,
and runs through the package bitwise equal to the master's own runs, Cases 1 and 2 and the
guided variant (the reference from the guidance FMU); fmpy's simulate_ssp on the package."""
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from odin_fmu import master, paths, ssp

STOP = 10.0

# docs/interface.md, "Wiring": the 20 connections, written out here independently of ssp.py
WIRING = ({("plant", f"eta_meas[{i}]", "ctrl", f"eta_meas[{i}]") for i in range(1, 7)}
          | {("plant", f"nu_meas[{i}]", "ctrl", f"nu_meas[{i}]") for i in range(1, 7)}
          | {("ctrl", f"u[{j}]", "plant", f"u[{j}]") for j in range(1, 9)})

# ... and, in the guided variant, the guidance's 18 outputs to the controller's reference inputs
GUIDED_WIRING = WIRING | {("guidance", f"{o}[{i}]", "ctrl", f"{o}_in[{i}]")
                          for o in ("eta_d", "eta_d_dot", "eta_d_ddot") for i in range(1, 7)}

LAYOUT = ["SystemStructure.ssd", "Case2.ssd", "Guided.ssd",
          "resources/Case1_plant.ssv", "resources/Case1_ctrl.ssv",
          "resources/Case2_plant.ssv", "resources/Case2_ctrl.ssv",
          "resources/Guided_plant.ssv", "resources/Guided_ctrl.ssv", "resources/Guided_guidance.ssv",
          "resources/OdinAuv.fmu", "resources/RegionTrackingController.fmu", "resources/OdinGuidance.fmu"]


@pytest.fixture(scope="module")
def guidance(dist):
    return paths.guidance_path(dist)


@pytest.fixture(scope="module")
def package(fmus, guidance, tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    return ssp.build(d / "OdinClosedLoop.ssp", *fmus, guidance)


def test_build_is_reproducible(package, fmus, tmp_path):
    again = ssp.build(tmp_path / "again.ssp", *fmus)  # the guidance FMU found beside the plant's
    assert again.read_bytes() == package.read_bytes()


def test_layout(package, fmus, guidance):
    with zipfile.ZipFile(package) as zf:
        assert zf.namelist() == LAYOUT
        for zi in zf.infolist():
            assert zi.date_time == (1980, 1, 1, 0, 0, 0), zi.filename
            assert zi.compress_type in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED)  # SSP packaging rules
            assert zi.extract_version <= 20 and not zi.flag_bits & 0x1, zi.filename
        for fmu in (*fmus, guidance):
            assert zf.read(f"resources/{fmu.name}") == fmu.read_bytes()


def test_schema_valid(package, tmp_path):
    d = ssp.schema_dir()
    if d is None:
        pytest.skip("this fmpy ships no SSP schemas (fmpy/ssp/schema)")
    result = ssp.validate(package)
    assert set(result) == {n for n in LAYOUT if n.endswith((".ssd", ".ssv"))}
    assert all(errs == [] for errs in result.values()), result
    # the same with xmllint, on the unpacked entries
    if shutil.which("xmllint"):
        with zipfile.ZipFile(package) as zf:
            zf.extractall(tmp_path)
        for name in result:
            xsd = d / ssp.SCHEMA_OF[name[-4:]]
            p = subprocess.run(["xmllint", "--noout", "--schema", str(xsd), str(tmp_path / name)],
                               capture_output=True, text=True)
            assert p.returncode == 0, p.stderr
    # and the validation is not vacuous: a wrong connector kind is caught
    bad = tmp_path / "bad.ssp"
    with zipfile.ZipFile(package) as src, zipfile.ZipFile(bad, "w") as dst:
        for n in src.namelist():
            data = src.read(n)
            dst.writestr(n, data.replace(b'kind="input"', b'kind="sideways"', 1)
                         if n == "SystemStructure.ssd" else data)
    errs = ssp.validate(bad)["SystemStructure.ssd"]
    assert errs and any("sideways" in e for e in errs), errs


@pytest.mark.parametrize("case", sorted(master.CASES))
def test_ssd_wiring_and_parameters(package, fmus, case):
    spec = ssp.read(package, ssp.variant(case))
    assert spec.system == "OdinClosedLoop" and (spec.start, spec.stop, spec.step) == (0.0, 100.0, 0.01)
    assert len(spec.connections) == 20 and set(spec.connections) == WIRING
    assert {n: (c.type, c.source, c.implementation) for n, c in spec.components.items()} == {
        "plant": ("application/x-fmu-sharedlibrary", "resources/OdinAuv.fmu", "CoSimulation"),
        "ctrl": ("application/x-fmu-sharedlibrary", "resources/RegionTrackingController.fmu",
                 "CoSimulation")}
    for se, sc, ee, ec in spec.connections:
        out, inp = spec.components[se].connectors[sc], spec.components[ee].connectors[ec]
        assert (out.kind, out.type, inp.kind, inp.type) == ("output", "Real", "input", "Real")
    # the bound values: Case 1 = the controller's start values, Case N = Case 1 + CASES[N]
    with master.CoSim(*fmus) as cs:
        start = cs.ctrl.start_values()
    want = {p: float(start[p]) for p in ssp.CTRL_PARAMETERS if p != "method"}
    want.update(master.CASES[case])
    got = {n: float(v) for n, (t, v) in spec.parameters["ctrl"].items() if t == "Real"}
    assert got == want
    assert spec.parameters["ctrl"]["method"] == ("Integer", "1")
    assert spec.parameters["plant"] == {"noise_seed": ("Integer", "1")} and spec.ignored == []


def test_guided_ssd_wiring_and_parameters(package, fmus, guidance):
    spec = ssp.read(package, ssp.variant(ssp.GUIDED))
    assert spec.ssd == "Guided.ssd" and spec.system == "OdinClosedLoop"
    assert (spec.start, spec.stop, spec.step) == (0.0, 100.0, 0.01)
    assert len(spec.connections) == 38 and set(spec.connections) == GUIDED_WIRING
    assert spec.components["guidance"].source == "resources/OdinGuidance.fmu"
    assert set(spec.components) == {"plant", "ctrl", "guidance"}
    for se, sc, ee, ec in spec.connections:
        out, inp = spec.components[se].connectors[sc], spec.components[ee].connectors[ec]
        assert (out.kind, out.type, inp.kind, inp.type) == ("output", "Real", "input", "Real")
    # Case 1 (the controller's start values) with reference = 2; the guidance's start values
    with master.CoSim(*fmus, guidance_fmu=guidance) as cs:
        start = cs.ctrl.start_values()
        g_start = cs.guidance.start_values()
    want = {p: float(start[p]) for p in ssp.CTRL_PARAMETERS if p != "method"}
    got = {n: float(v) for n, (t, v) in spec.parameters["ctrl"].items() if t == "Real"}
    assert got == want
    assert spec.parameters["ctrl"]["method"] == ("Integer", "1")
    assert spec.parameters["ctrl"]["reference"] == ("Integer", "2")
    assert {n: float(v) for n, (_, v) in spec.parameters["guidance"].items()} == g_start
    assert g_start == {"radius": 3.0, "omega": 0.15, "heave_rate": -0.2}
    assert spec.parameters["plant"] == {"noise_seed": ("Integer", "1")} and spec.ignored == []


def test_guided_run_through_ssp_bitwise_equals_the_guided_master(package, fmus, guidance):
    via = ssp.run(package, case=ssp.GUIDED, stop=STOP)
    with master.CoSim(*fmus, guidance_fmu=guidance) as cs:
        ref = cs.run(case=1, seed=1, stop=STOP)
    assert via.params["reference"] == ref.params["reference"] == 2
    assert ssp.bitwise_equal(via, ref) == []  # t and every output of the three FMUs
    assert set(via.guidance) == {"eta_d", "eta_d_dot", "eta_d_ddot"}
    # what the controller tracked is what the guidance published
    assert np.array_equal(via.ctrl["eta_d"], via.guidance["eta_d"])
    internal = master.run(*fmus, case=1, seed=1, stop=STOP)
    assert np.array_equal(via.guidance["eta_d"], internal.ctrl["eta_d"]), "the paper's helix at t_k"
    assert not np.array_equal(via.eta, internal.eta), "at 10 ms the held reference is not the formula"


@pytest.mark.parametrize("case", sorted(master.CASES))
def test_run_through_ssp_bitwise_equals_master(package, fmus, case):
    via = ssp.run(package, case=case, stop=STOP)
    ref = master.run(*fmus, case=case, seed=1, stop=STOP, step=0.01)
    assert via.t.shape == (1001,) and via.seed == 1 and via.method == 1
    assert np.array_equal(via.eta, ref.eta) and np.array_equal(via.u_s, ref.u_s)
    assert ssp.bitwise_equal(via, ref) == []  # t and every output of both FMUs
    assert via.params == ref.params and via.plant_params == ref.plant_params
    other = master.run(*fmus, case=3 - case, seed=1, stop=STOP, step=0.01)
    assert not np.array_equal(via.eta, other.eta)  # the case really came from the package


def test_wrong_wiring_is_refused(package, tmp_path):
    bad = tmp_path / "rewired.ssp"
    with zipfile.ZipFile(package) as src, zipfile.ZipFile(bad, "w") as dst:
        for n in src.namelist():
            data = src.read(n)
            if n == "SystemStructure.ssd":
                data = data.replace(b'endElement="ctrl" endConnector="eta_meas[1]"',
                                    b'endElement="ctrl" endConnector="nu_meas[1]"', 1)
            dst.writestr(n, data)
    with pytest.raises(ValueError, match="not the master's wiring"):
        ssp.run(bad, case=1, stop=0.1)


def test_fmpy_ssp_is_its_coupling_scheme_bitwise(package, fmus):
    """fmpy's simulate_ssp over 10 s: bitwise its scheme written out on our Slaves
    (ssp.fmpy_scheme), at its own summed times and at computed times alike (the FMU clock),
    and, started from an exchange of the FMUs' outputs instead of zeros, bitwise our master.
    What remains of fmpy's difference is its zero start (tests/python/test_three_masters.py
    measures it over 100 s)."""
    fm = ssp.fmpy_run(package, case=1, stop=STOP, step=0.01)
    ref = master.run(*fmus, case=1, seed=1, stop=STOP, step=0.01)
    c = ssp.fmpy_compare(fm, ref)
    # `while time < stop: ...; time += step`: 1000 x 0.01 sums to 9.99999999999983 < 10
    assert c["rows"] == 1001 and c["master_steps"] == 1000 and not c["time_equal_kh"]
    assert c["u_s_step0_fmpy"] == [0.0] * 8  # connectors start at 0.0, not at the outputs
    assert not c["bitwise"]
    # Case 1 needs no bindings: the parameter set fmpy_run passes changes nothing
    assert np.array_equal(ssp.fmpy_run(package, case=1, stop=STOP, step=0.01, bindings=False), fm)
    for times in ("summed", "computed"):
        mine = ssp.fmpy_scheme(package, 1, STOP, 0.01, times=times)
        assert len(mine) == len(fm)
        assert [n for n in mine.dtype.names if n != "time" and not np.array_equal(mine[n], fm[n])] == []
        assert np.array_equal(mine["time"], fm["time"]) == (times == "summed")
    started = ssp.fmpy_scheme(package, 1, STOP, 0.01, start="outputs")
    eta = np.stack([started[f"plant.eta[{i}]"] for i in range(1, 7)], axis=1)
    n = len(ref.t) - 1
    assert np.array_equal(eta[:n], ref.eta[1:])
