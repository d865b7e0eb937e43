"""The FMI 3.0 FMUs (dist/fmi3/*.fmu) as a tool would see them: fmpy's validation, the FMI 3.0
XSD, the archive's platforms, the binaries shared with FMI 2.0, fmpy simulating both with their
defaults exactly as through FMI 2.0, and the project's master through fmpy's FMI 3.0 path
(`odin_fmu.slave3`, `fmpy.fmi3.FMU3Slave`) giving the FMI 2.0 closed loop bit for bit."""

import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from odin_fmu.master import CoSim

ROOT = Path(__file__).resolve().parents[3]
FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]
XSD = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"


@pytest.fixture(scope="module")
def dist3(dist):
    return dist / "fmi3"


@pytest.mark.parametrize("model", FMUS)
def test_fmpy_validate_finds_no_problem(dist3, model):
    assert validate_fmu(str(dist3 / f"{model}.fmu")) == []


@pytest.mark.parametrize("model", FMUS)
def test_model_description_passes_the_fmi3_xsd(dist3, model):
    xml = ROOT / "modelDescription" / "fmi3" / f"{model}.xml"
    r = subprocess.run(["xmllint", "--noout", "--schema", str(XSD), str(xml)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with zipfile.ZipFile(dist3 / f"{model}.fmu") as z:
        assert z.read("modelDescription.xml").decode() == xml.read_text()


@pytest.mark.parametrize("model", FMUS)
def test_archive_has_the_three_platforms_and_shares_fmi2s_binaries(dist, dist3, model):
    with zipfile.ZipFile(dist3 / f"{model}.fmu") as z3, zipfile.ZipFile(dist / f"{model}.fmu") as z2:
        assert z3.namelist() == [
            "modelDescription.xml",
            f"binaries/aarch64-linux/{model}.so",
            f"binaries/x86_64-linux/{model}.so",
            f"binaries/x86_64-windows/{model}.dll",
            "documentation/index.html",
        ]
        # The page describes the FMI 3.0 variables: arrays whole, `time`, the token.
        doc = z3.read("documentation/index.html").decode()
        me = model != "RegionTrackingController"  # the plant and the guidance also Model Exchange
        interfaces = "Model Exchange and Co-Simulation" if me else "Co-Simulation"
        assert f"FMI 3.0 {interfaces}, instantiation token" in doc and "FMI 2.0" not in doc
        assert "<td><code>time</code></td><td>1000000</td><td>independent</td>" in doc
        if model != "OdinGuidance":
            assert "<td><code>u[8]</code></td>" in doc and "<code>u[2]</code>" not in doc
        # One library serves both standards: the FMI 2.0 archive's binaries, byte for byte.
        assert z3.read(f"binaries/x86_64-linux/{model}.so") == z2.read(f"binaries/linux64/{model}.so")
        assert z3.read(f"binaries/x86_64-windows/{model}.dll") == z2.read(f"binaries/win64/{model}.dll")


def test_units_arrays_and_structure(dist3):
    md = fmpy.read_model_description(str(dist3 / "OdinAuv.fmu"))
    v = {x.name: x for x in md.modelVariables}
    assert v["time"].causality == "independent"
    # fmi-schema 0.8 writes the unit through a declared type (src/fmi3/xml.rs).
    unit = lambda x: x.declaredType.unit  # noqa: E731
    assert v["u"].shape == (8,) and v["u"].causality == "input" and unit(v["u"]) == "N"
    assert unit(v["eta[1]"]) == "m" and unit(v["eta[4]"]) == "rad", "a pose mixes units: scalars"
    assert float(md.defaultExperiment.stopTime) == 100.0 and float(md.defaultExperiment.stepSize) == 0.01
    outputs = {x.variable.name for x in md.outputs}
    assert outputs == {x.name for x in md.modelVariables if x.causality == "output"}
    # Model Exchange: the state derivatives, in the order of the states eta, nu.
    derivatives = [x.variable.name for x in md.derivatives]
    assert derivatives == [f"der({b}[{i}])" for b in ("eta", "nu") for i in range(1, 7)]
    assert [x.variable.derivative.name for x in md.derivatives] == [d[4:-1] for d in derivatives]
    assert {x.variable.name for x in md.initialUnknowns} == outputs | set(derivatives)


@pytest.mark.parametrize("model", FMUS)
def test_fmpy_simulates_with_the_defaults_as_through_fmi2(dist, dist3, model):
    kw = dict(stop_time=20.0, output_interval=0.01)
    r2 = fmpy.simulate_fmu(str(dist / f"{model}.fmu"), **kw)
    r3 = fmpy.simulate_fmu(str(dist3 / f"{model}.fmu"), **kw)
    assert r3["time"][-1] == pytest.approx(20.0)
    common = [n for n in r2.dtype.names if n in r3.dtype.names and n != "time"]
    assert len(common) >= 18  # the guidance's 18 outputs; the plant and controller have more
    for n in common:
        assert np.array_equal(r2[n], r3[n]), n
    if "u" in r3.dtype.names:  # the array output, element by element
        assert np.array_equal(np.stack([r2[f"u[{i}]"] for i in range(1, 9)], axis=1), r3["u"])


def test_the_closed_loop_through_fmi3_equals_fmi2_bitwise(dist):
    with CoSim(dist=dist, fmi=2) as c2:
        r2 = c2.run(case=1, stop=100.0)
    with CoSim(dist=dist, fmi=3) as c3:
        r3 = c3.run(case=1, stop=100.0)
    assert len(r2.t) == len(r3.t) == 10001
    assert r2.t.tobytes() == r3.t.tobytes()
    for side in ("plant", "ctrl"):
        a, b = getattr(r2, side), getattr(r3, side)
        assert a.keys() == b.keys()
        for k in a:
            assert np.asarray(a[k]).tobytes() == np.asarray(b[k]).tobytes(), f"{side}.{k}"


def test_the_guided_loop_through_fmi3_equals_fmi2_bitwise(dist):
    """The three FMUs through FMI 3.0 (the guidance's reference on the controller's inputs)
    against the same through FMI 2.0, 10 s; and a guidance of the other standard is refused."""
    from odin_fmu import paths
    from odin_fmu.ssp import bitwise_equal

    with CoSim(dist=dist, fmi=2, guidance_fmu=paths.guidance_path(dist)) as c2:
        r2 = c2.run(case=1, stop=10.0)
    with CoSim(dist=dist, fmi=3, guidance_fmu=paths.guidance_path(dist / "fmi3")) as c3:
        r3 = c3.run(case=1, stop=10.0)
    assert r3.params["reference"] == 2 and set(r3.guidance) == {"eta_d", "eta_d_dot", "eta_d_ddot"}
    assert bitwise_equal(r2, r3) == []  # t and every output of the three FMUs
    assert np.array_equal(r3.ctrl["eta_d"], r3.guidance["eta_d"])  # what it tracked is the input
    with pytest.raises(ValueError, match="FMI 2.0, not 3.0"):
        CoSim(dist=dist, fmi=3, guidance_fmu=paths.guidance_path(dist))
