"""The SSP packages of the closed loop (odin_fmu.ssp), SSP 1.0 of the FMI 2.0 FMUs and SSP 2.0
of the FMI 3.0 FMUs (`fmi` 2 and 3 below): build, schema, layout, wiring, and runs through each
package bitwise equal to the master's own runs, Cases 1 and 2 and the guided variant (the
reference from the guidance FMU), and the two packages' runs bitwise equal to each other;
fmpy's simulate_ssp on the SSP 1.0 package."""

import shutil
import subprocess
import zipfile

import numpy as np
import pytest

from odin_fmu import master, paths, ssp

STOP = 10.0

# docs/interface.md, "Wiring": the 20 connections, written out here independently of ssp.py
WIRING = (
    {("plant", f"eta_meas[{i}]", "ctrl", f"eta_meas[{i}]") for i in range(1, 7)}
    | {("plant", f"nu_meas[{i}]", "ctrl", f"nu_meas[{i}]") for i in range(1, 7)}
    | {("ctrl", f"u[{j}]", "plant", f"u[{j}]") for j in range(1, 9)}
)

# ... and, in the guided variant, the guidance's 18 outputs to the controller's reference inputs
GUIDED_WIRING = WIRING | {
    ("guidance", f"{o}[{i}]", "ctrl", f"{o}_in[{i}]")
    for o in ("eta_d", "eta_d_dot", "eta_d_ddot")
    for i in range(1, 7)
}

LAYOUT = [
    "SystemStructure.ssd",
    "Case2.ssd",
    "Guided.ssd",
    "resources/Case1_plant.ssv",
    "resources/Case1_ctrl.ssv",
    "resources/Case2_plant.ssv",
    "resources/Case2_ctrl.ssv",
    "resources/Guided_plant.ssv",
    "resources/Guided_ctrl.ssv",
    "resources/Guided_guidance.ssv",
    "resources/OdinAuv.fmu",
    "resources/RegionTrackingController.fmu",
    "resources/OdinGuidance.fmu",
]


# Per FMI version of the FMUs: the package's SSP version, its float and integer types, and the
# connections as the .ssd writes them (FMI 3.0's u is one array: one connection for eight).
SSP = {2: "1.0", 3: "2.0"}
TYPES = {2: ("Real", "Integer"), 3: ("Float64", "Int32")}
CONNECTIONS = {2: 20, 3: 13}
FMI = pytest.mark.parametrize("fmi", [2, 3])


def fmu_dir(dist, fmi):
    return dist / "fmi3" if fmi == 3 else dist


@pytest.fixture(scope="module")
def packages(dist, tmp_path_factory):
    """fmi -> the package of the FMUs in dist/ (2: SSP 1.0) or dist/fmi3/ (3: SSP 2.0)."""
    d = tmp_path_factory.mktemp("ssp")
    return {
        fmi: ssp.build(
            d / f"OdinClosedLoop_fmi{fmi}.ssp",
            *paths.require_fmus(fmu_dir(dist, fmi)),
            paths.guidance_path(fmu_dir(dist, fmi)),
            fmi=fmi,
        )
        for fmi in (2, 3)
    }


@pytest.fixture(scope="module")
def package(packages):
    return packages[2]


@pytest.fixture(scope="module")
def guidance(dist):
    return paths.guidance_path(dist)


@FMI
def test_build_is_reproducible(packages, dist, fmi, tmp_path):
    fmus = paths.require_fmus(fmu_dir(dist, fmi))
    again = ssp.build(tmp_path / "again.ssp", *fmus, fmi=fmi)  # the guidance FMU found beside
    assert again.read_bytes() == packages[fmi].read_bytes()
    assert ssp.default_ssp(fmi) == fmu_dir(paths.dist_dir(), fmi) / "OdinClosedLoop.ssp"
    with pytest.raises(ValueError, match=f"fmi={5 - fmi}, but the FMUs are FMI {fmi}.0"):
        ssp.build(tmp_path / "mixed.ssp", *fmus, fmi=5 - fmi)


@FMI
def test_layout(packages, dist, fmi):
    d = fmu_dir(dist, fmi)
    with zipfile.ZipFile(packages[fmi]) as zf:
        assert zf.namelist() == LAYOUT
        for zi in zf.infolist():
            assert zi.date_time == (1980, 1, 1, 0, 0, 0), zi.filename
            assert zi.compress_type in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED)  # SSP packaging rules
            assert zi.extract_version <= 20 and not zi.flag_bits & 0x1, zi.filename
        for fmu in (*paths.require_fmus(d), paths.guidance_path(d)):
            assert zf.read(f"resources/{fmu.name}") == fmu.read_bytes()
        for name in LAYOUT[:10]:  # every .ssd and .ssv declares the package's SSP version
            assert f' version="{SSP[fmi]}" '.encode() in zf.read(name).split(b"\n")[1], name


@FMI
def test_schema_valid(packages, fmi, tmp_path):
    package = packages[fmi]
    if ssp.schema_dir(SSP[fmi]) is None:
        assert fmi == 2, "pyssp-standard (requirements.txt) ships the SSP 2.0 XSDs"
        pytest.skip("this fmpy ships no SSP schemas (fmpy/ssp/schema)")
    xsds = ssp.schemas(package)
    assert {x.parent for x in xsds.values()} == {ssp.schema_dir(SSP[fmi])}
    result = ssp.validate(package)
    assert set(result) == {n for n in LAYOUT if n.endswith((".ssd", ".ssv"))}
    assert all(errs == [] for errs in result.values()), result
    # the same with xmllint, on the unpacked entries
    if shutil.which("xmllint"):
        with zipfile.ZipFile(package) as zf:
            zf.extractall(tmp_path)
        for name in result:
            p = subprocess.run(
                ["xmllint", "--noout", "--schema", str(xsds[name]), str(tmp_path / name)],
                capture_output=True,
                text=True,
            )
            assert p.returncode == 0, p.stderr
    # and the validation is not vacuous: a wrong connector kind is caught, and in SSP 2.0 a
    # dimension that is no size
    bad = tmp_path / "bad.ssp"
    with zipfile.ZipFile(package) as src, zipfile.ZipFile(bad, "w") as dst:
        for n in src.namelist():
            data = src.read(n)
            dst.writestr(
                n,
                data.replace(b'kind="input"', b'kind="sideways"', 1).replace(
                    b'<ssc:Dimension size="8"', b'<ssc:Dimension size="-8"', 1
                )
                if n == "SystemStructure.ssd"
                else data,
            )
    errs = ssp.validate(bad)["SystemStructure.ssd"]
    assert errs and any("sideways" in e for e in errs), errs
    assert any("'-8'" in e for e in errs) == (fmi == 3), errs
    if fmi == 3 and ssp.schema_dir("1.0") is not None:  # SSP 1.0's XSDs know no Float64, no 2.0
        old = ssp.validate(package, version="1.0")
        assert all(old.values()) and any("Float64" in e for e in old["SystemStructure.ssd"]), old


def _start_values(dist, fmi, guided=False):
    d = fmu_dir(dist, fmi)
    with master.CoSim(dist=dist, fmi=fmi, guidance_fmu=paths.guidance_path(d) if guided else None) as cs:
        return cs.ctrl.start_values(), (cs.guidance.start_values() if guided else None)


def _check_connectors(spec, fmi):
    """Every connection joins an output to an input of the float type, of one size; FMI 3.0's
    u is an array of 8 on both sides, everything else a scalar."""
    real = TYPES[fmi][0]
    for se, sc, ee, ec in spec.connections:
        out, inp = spec.components[se].connectors[sc], spec.components[ee].connectors[ec]
        assert (out.kind, out.type, inp.kind, inp.type) == ("output", real, "input", real)
        assert out.dims == inp.dims == ((8,) if fmi == 3 and sc == "u" else ())
    assert (("ctrl", "u", "plant", "u") in spec.connections) == (fmi == 3)


@FMI
@pytest.mark.parametrize("case", sorted(master.CASES))
def test_ssd_wiring_and_parameters(packages, dist, fmi, case):
    spec = ssp.read(packages[fmi], ssp.variant(case))
    assert spec.system == "OdinClosedLoop" and (spec.start, spec.stop, spec.step) == (0.0, 100.0, 0.01)
    assert spec.version == SSP[fmi] and len(spec.connections) == CONNECTIONS[fmi]
    elements = ssp.element_connections(spec)
    assert len(elements) == 20 and set(elements) == WIRING
    assert {n: (c.type, c.source, c.implementation) for n, c in spec.components.items()} == {
        "plant": ("application/x-fmu-sharedlibrary", "resources/OdinAuv.fmu", "CoSimulation"),
        "ctrl": ("application/x-fmu-sharedlibrary", "resources/RegionTrackingController.fmu", "CoSimulation"),
    }
    _check_connectors(spec, fmi)
    # the bound values: Case 1 = the controller's start values, Case N = Case 1 + CASES[N]
    real, integer = TYPES[fmi]
    start, _ = _start_values(dist, fmi)
    want = {p: float(start[p]) for p in ssp.CTRL_PARAMETERS if p != "method"}
    want.update(master.CASES[case])
    got = {n: float(v) for n, (t, v) in spec.parameters["ctrl"].items() if t == real}
    assert got == want
    assert spec.parameters["ctrl"]["method"] == (integer, "1")
    assert spec.parameters["plant"] == {"noise_seed": (integer, "1")} and spec.ignored == []


@FMI
def test_guided_ssd_wiring_and_parameters(packages, dist, fmi):
    spec = ssp.read(packages[fmi], ssp.variant(ssp.GUIDED))
    assert spec.ssd == "Guided.ssd" and spec.system == "OdinClosedLoop" and spec.version == SSP[fmi]
    assert (spec.start, spec.stop, spec.step) == (0.0, 100.0, 0.01)
    assert len(spec.connections) == CONNECTIONS[fmi] + 18
    elements = ssp.element_connections(spec)
    assert len(elements) == 38 and set(elements) == GUIDED_WIRING
    assert spec.components["guidance"].source == "resources/OdinGuidance.fmu"
    assert set(spec.components) == {"plant", "ctrl", "guidance"}
    _check_connectors(spec, fmi)
    # Case 1 (the controller's start values) with reference = 2; the guidance's start values
    real, integer = TYPES[fmi]
    start, g_start = _start_values(dist, fmi, guided=True)
    want = {p: float(start[p]) for p in ssp.CTRL_PARAMETERS if p != "method"}
    got = {n: float(v) for n, (t, v) in spec.parameters["ctrl"].items() if t == real}
    assert got == want
    assert spec.parameters["ctrl"]["method"] == (integer, "1")
    assert spec.parameters["ctrl"]["reference"] == (integer, "2")
    assert {n: float(v) for n, (_, v) in spec.parameters["guidance"].items()} == g_start
    assert g_start == {"radius": 3.0, "omega": 0.15, "heave_rate": -0.2}
    assert spec.parameters["plant"] == {"noise_seed": (integer, "1")} and spec.ignored == []


@pytest.mark.parametrize("case", [*sorted(master.CASES), ssp.GUIDED])
def test_ssp2_runs_bitwise_the_fmi3_master_and_the_ssp1_package(packages, dist, case):
    """The SSP 2.0 package on CoSim(fmi=3): bitwise CoSim(fmi=3).run itself, and bitwise the
    SSP 1.0 package's run (FMI 2.0), the parameters in effect the same."""
    d3 = fmu_dir(dist, 3)
    guided = case == ssp.GUIDED
    with ssp.SspSim(packages[3], case=case) as s:
        assert s.fmi == 3 and type(s.cosim.plant).__name__ == "Slave3"
        via3 = s.run(stop=STOP)
    with master.CoSim(dist=dist, fmi=3, guidance_fmu=paths.guidance_path(d3) if guided else None) as cs:
        ref3 = cs.run(case=1 if guided else case, seed=1, stop=STOP)
    via2 = ssp.run(packages[2], case=case, stop=STOP)
    assert via3.t.shape == (1001,) and via3.seed == 1 and via3.method == 1
    assert ssp.bitwise_equal(via3, ref3) == []  # t and every output of every FMU
    assert ssp.bitwise_equal(via3, via2) == []
    assert via3.params == ref3.params == via2.params
    assert via3.params["reference"] == (2 if guided else 1)
    assert set(via3.guidance) == ({"eta_d", "eta_d_dot", "eta_d_ddot"} if guided else set())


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


def _edited(package, path, old: bytes, new: bytes):
    """A copy of the package whose SystemStructure.ssd has `old` replaced by `new` once."""
    with zipfile.ZipFile(package) as src, zipfile.ZipFile(path, "w") as dst:
        for n in src.namelist():
            data = src.read(n)
            if n == "SystemStructure.ssd":
                assert old in data
                data = data.replace(old, new, 1)
            dst.writestr(n, data)
    return path


@FMI
def test_wrong_wiring_is_refused(packages, fmi, tmp_path):
    bad = _edited(
        packages[fmi],
        tmp_path / "rewired.ssp",
        b'endElement="ctrl" endConnector="eta_meas[1]"',
        b'endElement="ctrl" endConnector="nu_meas[1]"',
    )
    with pytest.raises(ValueError, match="not the master's wiring"):
        ssp.run(bad, case=1, stop=0.1)


def test_ssp2_array_connectors_must_match_the_fmus(packages, tmp_path):
    """An array connector's size is checked against the FMU's array, and a connection of a part
    of an array (SSP 2.0 startIndices/endIndices) is refused rather than guessed at."""
    short = _edited(
        packages[3], tmp_path / "short.ssp", b'<ssc:Dimension size="8" />', b'<ssc:Dimension size="7" />'
    )
    with pytest.raises(ValueError, match="dimensions"):
        ssp.run(short, case=1, stop=0.1)
    part = _edited(
        packages[3],
        tmp_path / "part.ssp",
        b'startConnector="u" endElement',
        b'startConnector="u" startIndices="1" endElement',
    )
    with pytest.raises(ValueError, match="startIndices"):
        ssp.read(part)
    with pytest.raises(ValueError, match="SSP 1.0"):
        ssp.fmpy_run(packages[3], case=1, stop=0.1)


def test_cli_builds_and_validates_the_ssp2_package(packages, tmp_path, capsys):
    from odin_fmu.cli import ssp as cli

    out = tmp_path / "cli.ssp"
    assert cli.main(["build", "--fmi", "3", "--no-build", "--out", str(out)]) == 0
    assert out.read_bytes() == ssp.build(tmp_path / "api.ssp", fmi=3).read_bytes()
    assert cli.main(["validate", str(packages[3])]) == 0
    text = capsys.readouterr().out
    assert text.count(": valid (") == 10 and "resources/ssp2/SystemStructureDescription.xsd" in text


def test_fmpy_ssp_is_its_coupling_scheme_bitwise(package, fmus):
    """fmpy's simulate_ssp over 10 s: bitwise its scheme written out on our Slaves
    (ssp.fmpy_scheme), at its own summed times and at computed times alike (the FMU clock),
    and, started from an exchange of the FMUs' outputs instead of zeros, bitwise our master.
    What remains of fmpy's difference is its zero start (python/tests/package/test_three_masters.py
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
