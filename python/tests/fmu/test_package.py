"""The packaged FMUs as a tool would see them: fmpy's validation, the FMI 2 XSD, the exported
symbols, fmpy simulate alone, and the archive layout (docs/fmi.md)."""

import subprocess
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[3]
FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]

XSD = Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
FMI2_FUNCTIONS = sorted(
    """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
    fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger
    fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
    fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
    fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
    fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
    fmi2GetBooleanStatus fmi2GetStringStatus""".split()
    # Model Exchange (the plant and the guidance; one library, so every FMU exports them).
    + """fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode
    fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives
    fmi2GetEventIndicators fmi2GetContinuousStates fmi2GetNominalsOfContinuousStates""".split()
)
# One library serves both standards (src/lib.rs): the FMI 3.0 functions are every function that
# fmpy's copy of the standard's fmi3Functions.h declares.
FMI3_FUNCTIONS = sorted(
    set(
        __import__("re").findall(
            r"^#define (fmi3\w+) +fmi3FullName",
            (Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h").read_text(),
            __import__("re").M,
        )
    )
)
FUNCTIONS = sorted(FMI2_FUNCTIONS + FMI3_FUNCTIONS)


@pytest.mark.parametrize("model", FMUS)
def test_fmpy_validate_finds_no_problem(dist, model):
    assert validate_fmu(str(dist / f"{model}.fmu")) == []


@pytest.mark.parametrize("model", FMUS)
def test_model_description_passes_the_fmi2_xsd(dist, model):
    xml = ROOT / "modelDescription" / f"{model}.xml"
    r = subprocess.run(["xmllint", "--noout", "--schema", str(XSD), str(xml)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        assert z.read("modelDescription.xml").decode() == xml.read_text(), (
            "the archive carries the committed XML"
        )


@pytest.mark.parametrize("model", FMUS)
def test_exactly_the_44_fmi2_and_the_75_fmi3_functions_are_exported(dist, model, tmp_path):
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        so = tmp_path / f"{model}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model}.so"))
    out = subprocess.run(
        ["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True
    ).stdout
    symbols = sorted(line.split()[-1] for line in out.splitlines() if line.strip())
    assert len(FMI3_FUNCTIONS) == 75
    assert symbols == FUNCTIONS


@pytest.mark.parametrize("model", FMUS)
def test_archive_layout(dist, model):
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        names = z.namelist()
        assert names == [
            "modelDescription.xml",
            f"binaries/linux64/{model}.so",
            f"binaries/win64/{model}.dll",
            "documentation/index.html",
        ]
        doc = z.read("documentation/index.html").decode()
        assert "<h2>Equations</h2>" in doc and "<h2>Variables</h2>" in doc


def test_fmpy_simulate_runs_the_plant_for_100_s_with_its_defaults(dist):
    res = fmpy.simulate_fmu(str(dist / "OdinAuv.fmu"), output=["eta[1]", "eta[3]", "nu[1]"])
    assert res["time"][-1] == pytest.approx(100.0)
    for name in ["eta[1]", "eta[3]", "nu[1]"]:
        assert np.all(np.isfinite(res[name]))
    # Without thrust the current carries the neutrally buoyant vehicle away, at about its mean speed.
    assert 10.0 < abs(res["eta[1]"][-1] - 1.0) < 100.0


def test_fmpy_simulate_runs_the_guidance_alone_to_the_paper_trajectory(dist):
    res = fmpy.simulate_fmu(str(dist / "OdinGuidance.fmu"), output=["eta_d[1]", "eta_d[3]"])
    assert res["time"][-1] == pytest.approx(100.0)
    assert res["eta_d[1]"][-1] == pytest.approx(3.0 * (1.0 - np.cos(15.0)), abs=1e-14)
    assert res["eta_d[3]"][-1] == pytest.approx(-20.0, abs=1e-12)


def test_fmpy_simulate_runs_the_controller_alone_with_constant_inputs(dist):
    start = {f"eta_meas[{i}]": v for i, v in enumerate([1.0, 1.0, -1.0, 0.17, 0.17, 0.35], 1)}
    res = fmpy.simulate_fmu(
        str(dist / "RegionTrackingController.fmu"),
        start_values=start,
        stop_time=10.0,
        output_interval=0.01,
        output=["u[1]", "u[5]", "rho"],
    )
    assert np.all(np.isfinite(res["u[1]"])) and np.all(np.isfinite(res["u[5]"]))
    assert res["rho"][0] == pytest.approx(1.5)


@pytest.mark.parametrize("model", FMUS)
def test_binary_needs_no_glibc_newer_than_2_17(dist, model, tmp_path):
    """fmu-build links with `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17`, so that the
    FMU loads on any Linux since glibc 2.17 (docs/fmi.md)."""
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        so = tmp_path / f"{model}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model}.so"))
    out = subprocess.run(["objdump", "-T", str(so)], capture_output=True, text=True, check=True).stdout
    versions = {
        tuple(int(x) for x in v.split(".")) for v in __import__("re").findall(r"GLIBC_([0-9.]+)", out)
    }
    assert versions, "no glibc symbol versions found"
    assert max(versions) <= (2, 17), f"needs glibc {'.'.join(map(str, max(versions)))}"
    dyn = subprocess.run(["readelf", "-d", str(so)], capture_output=True, text=True, check=True).stdout
    assert "NODELETE" in dyn, "linked with -z nodelete (fmpy dlcloses the library)"
