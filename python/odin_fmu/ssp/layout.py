"""Names shared by building, reading and running the SSP packages: XML namespaces, the
archive's entries, the system and component names, the connectors of the public interface
(docs/interface.md), the default experiment, and which SSP version goes with which FMI version.

A variant of the package is a case number (1, 2: the paper's cases, plant and controller) or
`GUIDED` (Case 1 with a third component, the guidance FMU, supplying the controller's
reference, `reference = 2`).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from .. import paths

# SSP 2.0 keeps the namespaces of SSP 1.0 (its XSDs' targetNamespace); the root's `version`
# attribute, "1.0" or "2.0", tells the two apart.
SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
ODIN_NS = "urn:odin-fmu:ssp:master"
NS = {"ssd": SSD_NS, "ssc": SSC_NS, "ssv": SSV_NS, "odin": ODIN_NS}
for _p, _u in NS.items():
    ET.register_namespace(_p, _u)

SYSTEM = "OdinClosedLoop"
PLANT, CTRL, GUIDANCE = "plant", "ctrl", "guidance"
GUIDED = "Guided"
"""The variant whose reference comes from the guidance component (`Guided.ssd`)."""
FMU_MIME = "application/x-fmu-sharedlibrary"
SSV_MIME = "application/x-ssp-parameter-set"
MASTER_ANNOTATION = "org.odin-fmu.master"
START, STOP, STEP = 0.0, 100.0, 0.01  # docs/interface.md: default experiment
GENERATION_TOOL = "odin-fmu (odin_fmu.ssp)"
ZIP_DATE = (1980, 1, 1, 0, 0, 0)

# The public interface (docs/interface.md) as SSD connectors: base name -> expected causality.
PLANT_CONNECTORS = [
    ("u", "input"),
    ("eta", "output"),
    ("nu", "output"),
    ("eta_meas", "output"),
    ("nu_meas", "output"),
    ("u_s", "output"),
    ("noise_seed", "parameter"),
]
CTRL_PARAMETERS = [
    "rho_init",
    "rho_final",
    "t_converge",
    "theta_t",
    "epsilon",
    "k1",
    "k2",
    "adapt_omega",
    "method",
]
CTRL_CONNECTORS = [("eta_meas", "input"), ("nu_meas", "input"), ("u", "output")] + [
    (p, "parameter") for p in CTRL_PARAMETERS
]
# Guided: the controller also takes the reference inputs and `reference`; the guidance
# component publishes the reference (docs/interface.md, the guidance FMU).
REFERENCE_WIRING = [("eta_d", "eta_d_in"), ("eta_d_dot", "eta_d_dot_in"), ("eta_d_ddot", "eta_d_ddot_in")]
GUIDED_CTRL_CONNECTORS = (
    CTRL_CONNECTORS[:3]
    + [(i, "input") for _, i in REFERENCE_WIRING]
    + [(p, "parameter") for p in CTRL_PARAMETERS + ["reference"]]
)
GUIDANCE_PARAMETERS = ["radius", "omega", "heave_rate"]
GUIDANCE_CONNECTORS = [(o, "output") for o, _ in REFERENCE_WIRING] + [
    (p, "parameter") for p in GUIDANCE_PARAMETERS
]
VARIANTS = (1, 2, GUIDED)
"""Every variant the package holds, in archive order."""

SSP_VERSION = {2: "1.0", 3: "2.0"}
"""The SSP version of the package of FMUs of an FMI version: SSP 1.0 knows FMI 1.0 and 2.0
only, SSP 2.0 adds FMI 3.0 (its types, Float64, Int32, ..., and array connectors)."""


def variant(case) -> str:
    """The .ssd entry of a variant: Case 1 is the default SystemStructure.ssd, Case N is
    CaseN.ssd, GUIDED is Guided.ssd."""
    if case == GUIDED:
        return f"{GUIDED}.ssd"
    return "SystemStructure.ssd" if case == 1 else f"Case{case}.ssd"


def label(case) -> str:
    """`Case1`, `Case2`, `Guided`: the prefix of a variant's parameter sets."""
    return GUIDED if case == GUIDED else f"Case{case}"


def components(case) -> tuple[str, ...]:
    """The components of a variant."""
    return (PLANT, CTRL, GUIDANCE) if case == GUIDED else (PLANT, CTRL)


def ssv_entry(case, component: str) -> str:
    """The parameter set of one component in one variant, bound on that component."""
    return f"resources/{label(case)}_{component}.ssv"


def fmu_entry(fmu: Path) -> str:
    return f"resources/{Path(fmu).name}"


def fmi_of(md) -> int:
    """The FMI version (2 or 3) of an FMU's model description."""
    major = int(str(md.fmiVersion).split(".")[0])
    if major not in SSP_VERSION:
        raise ValueError(f"{md.modelName}: FMI {md.fmiVersion}; the packages hold FMI 2.0 or 3.0")
    return major


def fmu_dir(fmi: int = 2) -> Path:
    """Where the FMUs of an FMI version are: `odin_fmu.paths.dist_dir()`, its `fmi3/` for 3."""
    if fmi not in SSP_VERSION:
        raise ValueError(f"fmi={fmi!r}: 2 or 3")
    return paths.dist_dir() / "fmi3" if fmi == 3 else paths.dist_dir()


def default_ssp(fmi: int = 2) -> Path:
    """`OdinClosedLoop.ssp` beside the FMUs (`fmu_dir(fmi)`): dist/OdinClosedLoop.ssp (SSP 1.0,
    FMI 2.0) or dist/fmi3/OdinClosedLoop.ssp (SSP 2.0, FMI 3.0)."""
    return fmu_dir(fmi) / "OdinClosedLoop.ssp"
