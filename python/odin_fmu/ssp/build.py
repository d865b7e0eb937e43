"""Writing the SSP package from the three FMUs: the .ssd of each variant, the .ssv parameter
sets, the FMUs as resources, in a byte-reproducible zip (see `odin_fmu.ssp`). One writer for
both packages: the SSP version follows from the FMUs' FMI version (`layout.SSP_VERSION`), and
the connectors' types are the FMU variables' own type names, which are SSP 1.0's for FMI 2.0
(Real, Integer, ...) and SSP 2.0's for FMI 3.0 (Float64, Int32, ...); an FMI 3.0 array
variable is one array connector with its dimensions.
"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy import read_model_description

from .. import paths
from ..master import CASES
from ..slave import split_name
from .layout import (
    CTRL,
    CTRL_CONNECTORS,
    CTRL_PARAMETERS,
    FMU_MIME,
    GENERATION_TOOL,
    GUIDANCE,
    GUIDANCE_CONNECTORS,
    GUIDANCE_PARAMETERS,
    GUIDED,
    GUIDED_CTRL_CONNECTORS,
    MASTER_ANNOTATION,
    NS,
    PLANT,
    PLANT_CONNECTORS,
    REFERENCE_WIRING,
    SSP_VERSION,
    SSV_MIME,
    START,
    STEP,
    STOP,
    SYSTEM,
    VARIANTS,
    ZIP_DATE,
    components,
    default_ssp,
    fmi_of,
    fmu_dir,
    fmu_entry,
    label,
    ssv_entry,
    variant,
)

FLOAT_TYPES = ("Real", "Float64", "Float32")
"""The variable types with a unit: SSP 1.0's (FMI 2.0) Real, SSP 2.0's (FMI 3.0) Float64, Float32."""
INTEGER_TYPES = ("Integer", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")


# ============================================================================ building
def _q(prefix: str, tag: str) -> str:
    return f"{{{NS[prefix]}}}{tag}"


def _sub(parent, prefix: str, tag: str, **attrib) -> ET.Element:
    return ET.SubElement(parent, _q(prefix, tag), {k: str(v) for k, v in attrib.items()})


def _xml(root: ET.Element) -> bytes:
    ET.indent(root, space="  ")
    return (
        b'<?xml version="1.0" encoding="UTF-8"?>\n'
        + ET.tostring(root, encoding="utf-8", xml_declaration=False)
        + b"\n"
    )


def _md_names(md, base: str) -> list:
    """The model variables of a base name in index order (`u` -> u[1..8]; scalar -> [it])."""
    vs = [v for v in md.modelVariables if v.name == base]
    if vs:
        return vs
    vs = sorted(
        (v for v in md.modelVariables if split_name(v.name)[0] == base and split_name(v.name)[1]),
        key=lambda v: split_name(v.name)[1],
    )
    if not vs:
        raise KeyError(f"{md.modelName} has no variable {base!r}")
    return vs


def _fmt(v, x) -> tuple[str, str]:
    """(ssv element, value attribute) of a parameter value of FMU variable v: the element is
    the variable's type (Real, Integer, ... for FMI 2.0; Float64, Int32, ... for FMI 3.0)."""
    if v.type in FLOAT_TYPES:
        return v.type, repr(float(x))  # shortest round-trip repr: the same double back
    if v.type in INTEGER_TYPES:
        return v.type, str(int(x))
    if v.type == "Boolean":
        return "Boolean", "true" if x in (True, 1, "true", "1") else "false"
    if v.type == "Enumeration":
        items = {int(i.value): i.name for i in v.declaredType.items}
        return "Enumeration", items[int(x)]
    return "String", str(x)


def _connector_type(parent, v, units: set, enums: dict) -> None:
    """The connector's type (the variable's own type name) and, for an FMI 3.0 array, one
    ssc:Dimension per dimension (SSP 2.0; an FMI 2.0 variable is a scalar)."""
    if v.type in FLOAT_TYPES:
        unit = v.unit or (v.declaredType.unit if v.declaredType is not None else None)
        if unit:
            units.add(unit)
            _sub(parent, "ssc", v.type, unit=unit)
        else:
            _sub(parent, "ssc", v.type)
    elif v.type == "Enumeration":
        enums[v.declaredType.name] = v.declaredType
        _sub(parent, "ssc", "Enumeration", name=v.declaredType.name)
    else:  # Integer, Int32, ..., Boolean, String
        _sub(parent, "ssc", v.type)
    for size in getattr(v, "shape", None) or ():
        _sub(parent, "ssc", "Dimension", size=size)


def _component(parent, case, name: str, fmu: Path, md, connectors, units: set, enums: dict) -> None:
    comp = _sub(
        parent,
        "ssd",
        "Component",
        name=name,
        type=FMU_MIME,
        source=fmu_entry(fmu),
        implementation="CoSimulation",
    )
    cons = _sub(comp, "ssd", "Connectors")
    # The case's values are bound on each component (bare names), not on the system with
    # hierarchical names: libcosim, for one, applies only component bindings.
    binds = _sub(comp, "ssd", "ParameterBindings")
    _sub(binds, "ssd", "ParameterBinding", type=SSV_MIME, source=ssv_entry(case, name))
    for base, kind in connectors:
        for v in _md_names(md, base):
            if v.causality != kind:
                raise ValueError(
                    f"{md.modelName}.{v.name}: causality {v.causality}, docs/interface.md says {kind}"
                )
            c = _sub(cons, "ssd", "Connector", name=v.name, kind=kind)
            _connector_type(c, v, units, enums)


def wiring_names(plant_md, ctrl_md, guidance_md=None) -> list[tuple[str, str, str, str]]:
    """docs/interface.md's 20 connections (startElement, startConnector, endElement,
    endConnector); with a guidance, its 18 to the controller's reference inputs after them.
    An FMI 3.0 array is one connection of the whole array (`ctrl.u -> plant.u`, 8 elements)."""
    out = []
    for base in ("eta_meas", "nu_meas"):
        for v in _md_names(plant_md, base):
            out.append((PLANT, v.name, CTRL, v.name))
    for v in _md_names(ctrl_md, "u"):
        out.append((CTRL, v.name, PLANT, v.name))
    if guidance_md is not None:
        for o, i in REFERENCE_WIRING:
            outs, ins = _md_names(guidance_md, o), _md_names(ctrl_md, i)
            if len(outs) != len(ins):
                raise ValueError(f"guidance {o}: {len(outs)} variables, controller {i}: {len(ins)}")
            out += [(GUIDANCE, a.name, CTRL, b.name) for a, b in zip(outs, ins)]
    return out


def _units(parent, mds, used: set) -> None:
    defs = {}
    for md in mds:
        for u in md.unitDefinitions:
            b = u.baseUnit
            attrs = (
                {}
                if b is None
                else {
                    k: getattr(b, k)
                    for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset")
                }
            )
            if u.name in defs and defs[u.name] != attrs:
                raise ValueError(f"unit {u.name!r} defined differently by the two FMUs")
            defs[u.name] = attrs
    if not used:
        return
    units = _sub(parent, "ssd", "Units")
    for name in sorted(used):
        if name not in defs:
            raise ValueError(f"unit {name!r} used but defined by neither FMU")
        u = _sub(units, "ssc", "Unit", name=name)
        attrs = defs[name]
        base = {
            k: (repr(float(x)) if k in ("factor", "offset") else str(int(x)))
            for k, x in attrs.items()
            if x != ({"factor": 1.0, "offset": 0.0}.get(k, 0))
        }
        _sub(u, "ssc", "BaseUnit", **base)


def ssd_xml(
    case, plant_fmu: Path, ctrl_fmu: Path, plant_md, ctrl_md, guidance_fmu=None, guidance_md=None
) -> bytes:
    """SystemStructure.ssd (case 1) or the variant of another case, or of GUIDED (which needs
    the guidance FMU and its model description)."""
    guided = case == GUIDED
    if guided and guidance_md is None:
        raise ValueError("the guided variant needs the guidance FMU")
    name = SYSTEM if case == 1 else f"{SYSTEM}_{label(case)}"
    mds = (plant_md, ctrl_md) + ((guidance_md,) if guided else ())
    root = ET.Element(
        _q("ssd", "SystemStructureDescription"),
        {
            "version": ssp_version(*mds),
            "name": name,
            "description": (
                "ODIN AUV plant, region-tracking controller and guidance in closed loop, Case 1 "
                "with the reference from the guidance component (reference = 2)"
                if guided
                else f"ODIN AUV plant and region-tracking controller in closed loop, "
                f"Case {case} (docs/interface.md wiring)"
            ),
            "generationTool": GENERATION_TOOL,
        },
    )
    system = _sub(
        root,
        "ssd",
        "System",
        name=SYSTEM,
        description=(
            "plant.eta_meas -> ctrl.eta_meas, plant.nu_meas -> ctrl.nu_meas, ctrl.u -> plant.u"
            + (
                "; guidance.eta_d, eta_d_dot, eta_d_ddot -> ctrl.eta_d_in, eta_d_dot_in, eta_d_ddot_in"
                if guided
                else ""
            )
        ),
    )
    elements = _sub(system, "ssd", "Elements")
    units, enums = set(), {}
    _component(elements, case, PLANT, plant_fmu, plant_md, PLANT_CONNECTORS, units, enums)
    _component(
        elements,
        case,
        CTRL,
        ctrl_fmu,
        ctrl_md,
        GUIDED_CTRL_CONNECTORS if guided else CTRL_CONNECTORS,
        units,
        enums,
    )
    if guided:
        _component(elements, case, GUIDANCE, guidance_fmu, guidance_md, GUIDANCE_CONNECTORS, units, enums)
    conns = _sub(system, "ssd", "Connections")
    for se, sc, ee, ec in wiring_names(plant_md, ctrl_md, guidance_md if guided else None):
        _sub(conns, "ssd", "Connection", startElement=se, startConnector=sc, endElement=ee, endConnector=ec)
    if enums:
        en = _sub(root, "ssd", "Enumerations")
        for name in sorted(enums):
            e = _sub(en, "ssc", "Enumeration", name=name)
            for it in enums[name].items:
                _sub(e, "ssc", "Item", name=it.name, value=int(it.value))
    _units(root, mds, units)
    exp = _sub(root, "ssd", "DefaultExperiment", startTime=repr(START), stopTime=repr(STOP))
    ann = _sub(_sub(exp, "ssd", "Annotations"), "ssc", "Annotation", type=MASTER_ANNOTATION)
    _sub(
        ann,
        "odin",
        "Master",
        stepSize=repr(STEP),
        algorithm=(
            "docs/interface.md: for k = 0..N, t_k = start + k h (computed): "
            + ("guidance eta_d, eta_d_dot, eta_d_ddot -> ctrl; " if guided else "")
            + "plant eta_meas, nu_meas -> ctrl; ctrl u -> plant; doStep(t_k, h) on plant, then on ctrl"
            + (", then on guidance" if guided else "")
        ),
    )
    return _xml(root)


def case_parameters(
    case, plant_md, ctrl_md, seed: int = 1, guidance_md=None
) -> list[tuple[str, object, str]]:
    """(hierarchical name, value, FMU variable) of a variant's parameter set, in file order.
    GUIDED: Case 1, `reference = 2`, and the guidance's start values (the paper's helix)."""
    ctrl = {v.name: v for v in ctrl_md.modelVariables}
    plant = {v.name: v for v in plant_md.modelVariables}
    cvalues = CASES[1 if case == GUIDED else case]
    values = {p: cvalues.get(p, ctrl[p].start) for p in CTRL_PARAMETERS}
    values["method"] = cvalues.get("method", 1)
    unknown = set(cvalues) - set(CTRL_PARAMETERS)
    if unknown:
        raise ValueError(f"CASES[{case}] sets {sorted(unknown)}, not in CTRL_PARAMETERS")
    out = [(f"{PLANT}.noise_seed", seed, plant["noise_seed"])]
    out += [(f"{CTRL}.{p}", values[p], ctrl[p]) for p in CTRL_PARAMETERS]
    if case == GUIDED:
        if guidance_md is None:
            raise ValueError("the guided variant needs the guidance FMU's model description")
        guidance = {v.name: v for v in guidance_md.modelVariables}
        out.append((f"{CTRL}.reference", 2, ctrl["reference"]))
        out += [(f"{GUIDANCE}.{p}", guidance[p].start, guidance[p]) for p in GUIDANCE_PARAMETERS]
    return out


def ssv_xml(case, component: str, plant_md, ctrl_md, guidance_md=None) -> bytes:
    """One component's parameter set of a variant, with the FMU's own variable names."""
    if case == GUIDED:
        description = (
            "Guided: paper Case 1 (the controller's defaults) with reference = 2, the "
            "reference from the guidance component (the paper's helix, its defaults)"
        )
    elif case == 1:
        description = "paper Case 1 (the controller's defaults)"
    else:
        description = f"paper Case {case}: Case 1 with " + ", ".join(
            f"{k} = {v:g}" for k, v in CASES[case].items()
        )
    mds = (plant_md, ctrl_md) + ((guidance_md,) if guidance_md is not None else ())
    root = ET.Element(
        _q("ssv", "ParameterSet"),
        {
            "version": ssp_version(*mds),
            "name": f"{label(case)}_{component}",
            "description": description,
            "generationTool": GENERATION_TOOL,
        },
    )
    params = _sub(root, "ssv", "Parameters")
    for name, value, v in case_parameters(case, plant_md, ctrl_md, guidance_md=guidance_md):
        owner, _, bare = name.partition(".")
        if owner != component:
            continue
        kind, text = _fmt(v, value)
        p = _sub(params, "ssv", "Parameter", name=bare)
        _sub(p, "ssv", kind, value=text)
    return _xml(root)


def _zip_info(name: str) -> zipfile.ZipInfo:
    zi = zipfile.ZipInfo(name, date_time=ZIP_DATE)
    zi.compress_type = zipfile.ZIP_STORED
    zi.create_system = 3  # Unix, so that external_attr means a mode
    zi.external_attr = 0o100644 << 16
    return zi


def ssp_version(*mds) -> str:
    """The SSP version of a package of these FMUs ("1.0": FMI 2.0, "2.0": FMI 3.0), which must
    all be of one FMI version."""
    fmis = {fmi_of(md) for md in mds}
    if len(fmis) != 1:
        raise ValueError(
            f"FMUs of FMI {sorted(fmis)} in one package: "
            + ", ".join(f"{md.modelName} {md.fmiVersion}" for md in mds)
        )
    return SSP_VERSION[fmis.pop()]


def build(out=None, plant_fmu=None, ctrl_fmu=None, guidance_fmu=None, fmi: int = 2) -> Path:
    """Write the .ssp (default `default_ssp(fmi)`: dist/OdinClosedLoop.ssp, or with `fmi=3`
    dist/fmi3/OdinClosedLoop.ssp) from the three FMUs of FMI version `fmi` (default: in
    `fmu_dir(fmi)`; the guidance FMU by default beside the plant FMU). FMI 2.0 FMUs make an
    SSP 1.0 package, FMI 3.0 FMUs an SSP 2.0 one."""
    out = Path(out or default_ssp(fmi))
    default = paths.fmu_paths(fmu_dir(fmi))
    plant_fmu, ctrl_fmu = Path(plant_fmu or default[0]), Path(ctrl_fmu or default[1])
    guidance_fmu = Path(guidance_fmu or paths.guidance_path(plant_fmu.parent))
    fmus = (plant_fmu, ctrl_fmu, guidance_fmu)
    data = [f.read_bytes() for f in fmus]  # one read: a consistent copy
    with tempfile.TemporaryDirectory() as d:
        mds = []
        for f, b in zip(fmus, data):
            (Path(d) / f.name).write_bytes(b)
            mds.append(read_model_description(str(Path(d) / f.name)))
    pmd, cmd, gmd = mds
    if ssp_version(*mds) != SSP_VERSION[fmi]:
        raise ValueError(f"fmi={fmi}, but the FMUs are FMI {pmd.fmiVersion}")
    entries = [(variant(c), ssd_xml(c, plant_fmu, ctrl_fmu, pmd, cmd, guidance_fmu, gmd)) for c in VARIANTS]
    entries += [
        (ssv_entry(c, comp), ssv_xml(c, comp, pmd, cmd, gmd)) for c in VARIANTS for comp in components(c)
    ]
    entries += [(fmu_entry(f), b) for f, b in zip(fmus, data)]
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    with zipfile.ZipFile(tmp, "w") as zf:
        for name, data in entries:
            zf.writestr(_zip_info(name), data)
    tmp.replace(out)  # atomic: a reader never sees a half-written package
    return out
