"""The SSP 1.0 package of the closed loop (odin_fmu.ssp): build, schema, layout, wiring,
and runs through the package bitwise equal to the master's own runs."""
import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from odin_fmu import master, ssp

STOP = 10.0

# docs/interface.md, "Wiring": the 20 connections, written out here independently of ssp.py
WIRING = ({("plant", f"eta_meas[{i}]", "ctrl", f"eta_meas[{i}]") for i in range(1, 7)}
          | {("plant", f"nu_meas[{i}]", "ctrl", f"nu_meas[{i}]") for i in range(1, 7)}
          | {("ctrl", f"u[{j}]", "plant", f"u[{j}]") for j in range(1, 9)})

LAYOUT = ["SystemStructure.ssd", "Case2.ssd", "resources/Case1_plant.ssv", "resources/Case1_ctrl.ssv",
          "resources/Case2_plant.ssv", "resources/Case2_ctrl.ssv",
          "resources/OdinAuv.fmu", "resources/RegionTrackingController.fmu"]


@pytest.fixture(scope="module")
def package(fmus, tmp_path_factory):
    d = tmp_path_factory.mktemp("ssp")
    return ssp.build(d / "OdinClosedLoop.ssp", *fmus)


def test_build_is_reproducible(package, fmus, tmp_path):
    again = ssp.build(tmp_path / "again.ssp", *fmus)
    assert again.read_bytes() == package.read_bytes()


def test_layout(package, fmus):
    with zipfile.ZipFile(package) as zf:
        assert zf.namelist() == LAYOUT
        for zi in zf.infolist():
            assert zi.date_time == (1980, 1, 1, 0, 0, 0), zi.filename
            assert zi.compress_type in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED)  # SSP packaging rules
            assert zi.extract_version <= 20 and not zi.flag_bits & 0x1, zi.filename
        for fmu in fmus:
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


def test_fmpy_ssp_runs_but_is_another_master(package, fmus):
    fm = ssp.fmpy_run(package, case=1, stop=STOP, step=0.01)
    ref = master.run(*fmus, case=1, seed=1, stop=STOP, step=0.01)
    c = ssp.fmpy_compare(fm, ref)
    # `while time < stop: ...; time += step`: 1000 x 0.01 sums to 9.99999999999983 < 10
    assert c["rows"] == 1001 and c["master_steps"] == 1000 and not c["time_equal_kh"]
    assert c["u_s_step0_fmpy"] == [0.0] * 8  # connectors start at 0.0, not at the outputs
    assert not c["bitwise"]
