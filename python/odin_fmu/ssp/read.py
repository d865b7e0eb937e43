"""Reading one .ssd of an SSP package (components, connectors, connections, parameter
bindings, default experiment) and validating the package against the SSP 1.0 XSDs.
"""
from __future__ import annotations

import posixpath
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from .layout import FMU_MIME, MASTER_ANNOTATION, NS, SSC_NS, SSV_MIME, SSV_NS, START, STOP, default_ssp


# ============================================================================ schemas
def schema_dir() -> Path | None:
    """fmpy's copy of the SSP 1.0 XSDs (fmpy/ssp/schema), or None if this fmpy has none."""
    import fmpy
    d = Path(fmpy.__file__).resolve().parent / "ssp" / "schema"
    return d if (d / "SystemStructureDescription.xsd").exists() else None


SCHEMA_OF = {".ssd": "SystemStructureDescription.xsd", ".ssv": "SystemStructureParameterValues.xsd"}


def validate(ssp=None) -> dict[str, list[str]]:
    """Validate every .ssd and .ssv entry against the SSP 1.0 (XML Schema 1.0) XSDs with lxml.
    Returns entry -> list of errors (empty: valid). Raises FileNotFoundError without schemas."""
    from lxml import etree
    d = schema_dir()
    if d is None:
        raise FileNotFoundError("this fmpy ships no SSP schemas (fmpy/ssp/schema)")
    schemas, out = {}, {}
    with zipfile.ZipFile(ssp or default_ssp()) as zf:
        for name in zf.namelist():
            xsd = SCHEMA_OF.get(posixpath.splitext(name)[1])
            if xsd is None:
                continue
            if xsd not in schemas:
                schemas[xsd] = etree.XMLSchema(etree.parse(str(d / xsd)))
            s = schemas[xsd]
            ok = s.validate(etree.fromstring(zf.read(name)))
            out[name] = [] if ok else [f"line {e.line}: {e.message}" for e in s.error_log]
    return out


# ============================================================================ reading
@dataclass
class Connector:
    name: str
    kind: str
    type: str | None  # Real, Integer, Boolean, String, Enumeration, Binary; None if not given


@dataclass
class Component:
    name: str
    type: str
    source: str  # archive entry
    implementation: str
    connectors: dict[str, Connector]


@dataclass
class SystemSpec:
    """What `run` needs from one .ssd of a package."""
    ssd: str
    name: str
    system: str
    components: dict[str, Component]
    connections: list[tuple[str, str, str, str]]
    parameters: dict[str, dict[str, tuple[str, str]]]  # component -> variable -> (type, text)
    ignored: list[str] = field(default_factory=list)  # bound names that match no component
    start: float = START
    stop: float = STOP
    step: float | None = None


def _entry(base: str, uri: str) -> str:
    """A relative URI of an entry of `base` (an archive entry) -> archive entry name."""
    if ":" in uri.split("/")[0] or uri.startswith("/"):
        raise ValueError(f"only relative URIs into the package are supported, not {uri!r}")
    e = posixpath.normpath(posixpath.join(posixpath.dirname(base), uri))
    if e.startswith(".."):
        raise ValueError(f"{uri!r} leaves the package")
    return e


def _parameter_set(root) -> list[tuple[str, str, str]]:
    """ssv:ParameterSet -> [(name, type, value text)]."""
    out = []
    for p in root.findall("ssv:Parameters/ssv:Parameter", NS):
        (val,) = [c for c in p if c.tag.startswith(f"{{{SSV_NS}}}") and not c.tag.endswith("Annotations")]
        out.append((p.get("name"), val.tag.split("}")[1], val.get("value")))
    return out


def _bindings(zf, ssd: str, element) -> list[tuple[str, str, str]]:
    """Every (prefixed name, type, value) an element's ParameterBindings supply, in order."""
    out = []
    for b in element.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
        if b.get("type", SSV_MIME) != SSV_MIME:
            raise ValueError(f"ParameterBinding of type {b.get('type')!r} is not supported")
        if b.find("ssd:ParameterMapping", NS) is not None:
            raise ValueError("ParameterMapping is not supported")
        if b.get("sourceBase", "SSD") != "SSD":
            raise ValueError("ParameterBinding sourceBase='component' is not supported")
        if b.get("source") is not None:
            root = ET.fromstring(zf.read(_entry(ssd, b.get("source"))))
        else:
            root = b.find("ssd:ParameterValues/ssv:ParameterSet", NS)
        prefix = b.get("prefix", "")
        out += [(prefix + n, t, v) for n, t, v in _parameter_set(root)]
    return out


def read(ssp=None, ssd: str = "SystemStructure.ssd") -> SystemSpec:
    """Parse one .ssd of a package (only the flat systems `build` writes: components of FMUs
    in the archive, no sub-systems, no system connectors, no mappings)."""
    with zipfile.ZipFile(ssp or default_ssp()) as zf:
        root = ET.fromstring(zf.read(ssd))
        system = root.find("ssd:System", NS)
        if system.find("ssd:Elements/ssd:System", NS) is not None:
            raise ValueError("sub-systems are not supported")
        if system.find("ssd:Connectors", NS) is not None:
            raise ValueError("system connectors are not supported")
        comps = {}
        for c in system.findall("ssd:Elements/ssd:Component", NS):
            cons = {}
            for k in c.findall("ssd:Connectors/ssd:Connector", NS):
                types = [t.tag.split("}")[1] for t in k if t.tag.startswith(f"{{{SSC_NS}}}")]
                cons[k.get("name")] = Connector(k.get("name"), k.get("kind"), (types or [None])[0])
            comps[c.get("name")] = Component(c.get("name"), c.get("type", FMU_MIME),
                                             _entry(ssd, c.get("source")),
                                             c.get("implementation", "any"), cons)
        conns = []
        for c in system.findall("ssd:Connections/ssd:Connection", NS):
            if len(c):
                raise ValueError("connections with transformations/geometry are not supported")
            conns.append((c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                          c.get("endConnector")))
        # SSP 1.0 ParameterBindings: component bindings (bare names), then the system's (hierarchical
        # names) which take precedence; later bindings over earlier ones.
        params: dict[str, dict] = {n: {} for n in comps}
        for name, c in zip(comps, system.findall("ssd:Elements/ssd:Component", NS)):
            for n, t, v in _bindings(zf, ssd, c):
                params[name][n] = (t, v)
        ignored = []
        for n, t, v in _bindings(zf, ssd, system):
            owner = max((c for c in comps if n.startswith(c + ".")), key=len, default=None)
            if owner is None:
                ignored.append(n)  # "Otherwise that parameter value is ignored."
            else:
                params[owner][n[len(owner) + 1:]] = (t, v)
        start, stop, step = START, STOP, None
        exp = root.find("ssd:DefaultExperiment", NS)
        if exp is not None:
            start = float(exp.get("startTime", START))
            stop = float(exp.get("stopTime", STOP))
            m = exp.find(f"ssd:Annotations/ssc:Annotation[@type='{MASTER_ANNOTATION}']/odin:Master", NS)
            if m is not None and m.get("stepSize"):
                step = float(m.get("stepSize"))
    return SystemSpec(ssd=ssd, name=root.get("name"), system=system.get("name"), components=comps,
                      connections=conns, parameters=params, ignored=ignored, start=start,
                      stop=stop, step=step)


def _value(var, typ: str, text: str):
    """An ssv value as the Python value CoSim sets (Slave._set), checked against the FMU type."""
    if typ == "Real":
        if var.type != "Real":
            raise TypeError(f"{var.name}: ssv Real for an FMU {var.type}")
        return float(text)
    if typ == "Integer":
        if var.type not in ("Integer", "Enumeration"):
            raise TypeError(f"{var.name}: ssv Integer for an FMU {var.type}")
        return int(text)
    if typ == "Boolean":
        if var.type != "Boolean":
            raise TypeError(f"{var.name}: ssv Boolean for an FMU {var.type}")
        return text.strip() in ("true", "1")
    if typ == "Enumeration":
        if var.type != "Enumeration":
            raise TypeError(f"{var.name}: ssv Enumeration for an FMU {var.type}")
        return {i.name: int(i.value) for i in var.declaredType.items}[text]
    if typ == "String":
        return text
    raise TypeError(f"{var.name}: ssv {typ} is not supported")
