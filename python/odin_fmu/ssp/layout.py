"""Names shared by building, reading and running the SSP package: XML namespaces, the
archive's entries, the system and component names, the connectors of the public interface
(docs/interface.md), the default experiment.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from .. import paths

SSD_NS = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
ODIN_NS = "urn:odin-fmu:ssp:master"
NS = {"ssd": SSD_NS, "ssc": SSC_NS, "ssv": SSV_NS, "odin": ODIN_NS}
for _p, _u in NS.items():
    ET.register_namespace(_p, _u)

SYSTEM = "OdinClosedLoop"
PLANT, CTRL = "plant", "ctrl"
FMU_MIME = "application/x-fmu-sharedlibrary"
SSV_MIME = "application/x-ssp-parameter-set"
MASTER_ANNOTATION = "org.odin-fmu.master"
START, STOP, STEP = 0.0, 100.0, 0.01  # docs/interface.md: default experiment
GENERATION_TOOL = "odin-fmu (odin_fmu.ssp)"
ZIP_DATE = (1980, 1, 1, 0, 0, 0)

# The public interface (docs/interface.md) as SSD connectors: base name -> expected causality.
PLANT_CONNECTORS = [("u", "input"), ("eta", "output"), ("nu", "output"), ("eta_meas", "output"),
                    ("nu_meas", "output"), ("u_s", "output"), ("noise_seed", "parameter")]
CTRL_PARAMETERS = ["rho_init", "rho_final", "t_converge", "theta_t", "epsilon", "k1", "k2",
                   "method"]
CTRL_CONNECTORS = ([("eta_meas", "input"), ("nu_meas", "input"), ("u", "output")]
                   + [(p, "parameter") for p in CTRL_PARAMETERS])


def variant(case: int) -> str:
    """The .ssd entry of a case: Case 1 is the default SystemStructure.ssd."""
    return "SystemStructure.ssd" if case == 1 else f"Case{case}.ssd"


def ssv_entry(case: int, component: str) -> str:
    """The parameter set of one component in one case, bound on that component."""
    return f"resources/Case{case}_{component}.ssv"


def fmu_entry(fmu: Path) -> str:
    return f"resources/{Path(fmu).name}"




def default_ssp() -> Path:
    """`OdinClosedLoop.ssp` in the FMU directory (`odin_fmu.paths.dist_dir()`)."""
    return paths.dist_dir() / "OdinClosedLoop.ssp"
