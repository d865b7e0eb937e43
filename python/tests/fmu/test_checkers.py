"""Two outside conformance checkers on the three packaged FMUs, each with zero findings:
`fmutool -check` (fmu-manipulation-toolbox; FMI 2.0 and FMI 3.0) and FMI Library's parser, through libcosim
(libcosimpy), with its whole log captured. Each checker is also shown a copy of an FMU with a
known defect (an input with initial="exact", which FMI 2.0 section 2.2.7 forbids), to prove
that the harness sees what the checker reports."""

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]
FMUTOOL = Path(sys.executable).with_name("fmutool")

# Runs in a child process: libcosim writes its log (and FMI Library's) to the C stderr.
LOAD_IN_LIBCOSIM = """
import sys
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave
log_output_level(CosimLogLevel.TRACE)
execution = CosimExecution.from_step_size(10_000_000)  # ns
for i, path in enumerate(sys.argv[1:]):
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name=f"fmu{i}"))
    assert index == i, index
    names = [v.name.decode() for v in execution.slave_variables(index)]
    print(f"loaded {path} with {len(names)} variables", flush=True)
"""
LEVEL = re.compile(r"\[(trace|debug|info|warning|error|fatal)\]")


def fmutool_check(fmu):
    r = subprocess.run(
        [str(FMUTOOL), "-input", str(fmu), "-check"], capture_output=True, text=True, timeout=120
    )
    out = r.stdout + r.stderr
    findings = [line for line in out.splitlines() if re.search(r"\b(ERROR|WARNING)\b", line)]
    return r.returncode, findings, out


def libcosim_load(*fmus):
    r = subprocess.run(
        [sys.executable, "-c", LOAD_IN_LIBCOSIM, *map(str, fmus)], capture_output=True, text=True, timeout=120
    )
    lines = (r.stdout + r.stderr).splitlines()
    findings = [
        line for line in lines if (m := LEVEL.search(line)) and m.group(1) in ("warning", "error", "fatal")
    ]
    return r.returncode, findings, lines


def with_exact_inputs(fmu, out):
    """A copy of `fmu` whose inputs carry initial="exact" (the defect the generator had)."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                bad = text.replace(
                    'causality="input" variability="continuous"',
                    'causality="input" variability="continuous" initial="exact"',
                )
                assert bad != text, "the FMU has no continuous input to spoil"
                data = bad.encode()
            dst.writestr(item, data)
    return out


@pytest.mark.parametrize("model", FMUS)
def test_fmutool_check_finds_nothing(dist, model):
    rc, findings, out = fmutool_check(dist / f"{model}.fmu")
    assert rc == 0, out
    assert findings == [], out
    assert "No semantic error" in out, out


@pytest.mark.parametrize("model", FMUS)
def test_fmutool_check_finds_nothing_in_the_fmi3_fmus(dist, model):
    rc, findings, out = fmutool_check(dist / "fmi3" / f"{model}.fmu")
    assert rc == 0, out
    assert findings == [], out
    assert "compliant with FMI-3.0" in out and "No semantic error against the FMI-3 standard" in out, out


# FMI Library's parser is only checked on FMI 2.0: the one libcosimpy 0.0.6 bundles has no FMI 3.0
# support (no fmi3_* symbol), and libcosim crashes on an FMI 3.0 FMU. FMI Library 3.0.4's FMI 3.0
# parser was run on the FMI 3.0 FMUs by hand (docs/importers.md, "By hand: fmusim and FMI Library's FMI 3.0
# parser"): it needs the library's sources, which CI cannot fetch.
@pytest.mark.parametrize("model", FMUS)
def test_fmi_library_parses_without_a_warning(dist, model):
    rc, findings, lines = libcosim_load(dist / f"{model}.fmu")
    assert rc == 0, "\n".join(lines)
    assert findings == [], "\n".join(findings)
    assert any("Parsing finished successfully" in line for line in lines), "the log was not captured"
    assert any(line.startswith("loaded ") for line in lines)


def test_both_checkers_see_a_forbidden_initial(dist, tmp_path):
    bad = with_exact_inputs(dist / "OdinAuv.fmu", tmp_path / "OdinAuv.fmu")
    rc, findings, out = fmutool_check(bad)
    assert rc != 0 and findings, out
    rc, findings, lines = libcosim_load(bad)
    assert any("Initial 'exact' is not allowed" in line for line in findings), "\n".join(lines)
