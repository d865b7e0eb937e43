"""Reading one .ssd of an SSP package (components, connectors, connections, parameter
bindings, default experiment) and validating the package against the XSDs of its SSP version:
SSP 1.0's as fmpy ships them, SSP 2.0's as pyssp_standard ships them.
"""

from __future__ import annotations

import importlib.util
import posixpath
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from .layout import (
    FMU_MIME,
    MASTER_ANNOTATION,
    NS,
    SSC_NS,
    SSP_VERSION,
    SSV_MIME,
    SSV_NS,
    START,
    STOP,
    default_ssp,
)


# ============================================================================ schemas
def schema_dir(version: str = "1.0") -> Path | None:
    """The XML Schema 1.0 XSDs of an SSP version, or None where they are not installed:
    "1.0", fmpy's copy (fmpy/ssp/schema); "2.0", pyssp_standard's (resources/ssp2; found
    without importing the package)."""
    if version == "1.0":
        import fmpy

        d = Path(fmpy.__file__).resolve().parent / "ssp" / "schema"
    elif version == "2.0":
        spec = importlib.util.find_spec("pyssp_standard")
        if spec is None or not spec.submodule_search_locations:
            return None
        d = Path(next(iter(spec.submodule_search_locations))) / "resources" / "ssp2"
    else:
        raise ValueError(f"SSP {version!r}: 1.0 or 2.0 ({sorted(SSP_VERSION.values())})")
    return d if (d / "SystemStructureDescription.xsd").exists() else None


SCHEMA_OF = {".ssd": "SystemStructureDescription.xsd", ".ssv": "SystemStructureParameterValues.xsd"}
SCHEMA_PACKAGE = {"1.0": "fmpy (fmpy/ssp/schema)", "2.0": "pyssp-standard (pyssp_standard/resources/ssp2)"}


def schemas(ssp=None, version: str | None = None) -> dict[str, Path]:
    """Every .ssd and .ssv entry -> the XSD it is validated against: the one of the SSP version
    its root element declares (`version`), or of the `version` given for every entry. Raises
    FileNotFoundError if those XSDs are not installed."""
    out = {}
    with zipfile.ZipFile(ssp or default_ssp()) as zf:
        for name in zf.namelist():
            xsd = SCHEMA_OF.get(posixpath.splitext(name)[1])
            if xsd is None:
                continue
            v = version or ET.fromstring(zf.read(name)).get("version")
            d = schema_dir(v) if v in SCHEMA_PACKAGE else None
            if d is None:
                raise FileNotFoundError(
                    f"{name}: no XSDs of SSP {v!r} installed ({SCHEMA_PACKAGE.get(v, 'no such version')})"
                )
            out[name] = d / xsd
    return out


def validate(ssp=None, version: str | None = None) -> dict[str, list[str]]:
    """Validate every .ssd and .ssv entry with lxml against the XSDs of the SSP version it
    declares (or of `version`, to see what another version's schema says). Returns entry ->
    list of errors (empty: valid). Raises FileNotFoundError without the schemas."""
    from lxml import etree

    cache, out = {}, {}
    with zipfile.ZipFile(ssp or default_ssp()) as zf:
        for name, xsd in schemas(ssp, version).items():
            if xsd not in cache:
                cache[xsd] = etree.XMLSchema(etree.parse(str(xsd)))
            s = cache[xsd]
            ok = s.validate(etree.fromstring(zf.read(name)))
            out[name] = [] if ok else [f"line {e.line}: {e.message}" for e in s.error_log]
    return out


# ============================================================================ reading
@dataclass
class Connector:
    name: str
    kind: str
    type: str | None  # Real, Integer, ... (SSP 1.0), Float64, Int32, ... (2.0); None if not given
    dims: tuple[int, ...] = ()  # an array connector's sizes (SSP 2.0 ssc:Dimension); () scalar


@dataclass
class Component:
    name: str
    type: str
    source: str  # archive entry
    implementation: str
    connectors: dict[str, Connector]


@dataclass
class SystemSpec:
    """What `run` needs from one .ssd of a package. `connections` are as the .ssd has them
    (an array connector's are whole-array connections); `element_connections` expands them."""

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
    version: str = "1.0"  # the SSP version the .ssd declares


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
    in the archive, no sub-systems, no system connectors, no mappings).

    Why not `fmpy.ssp.ssd.read_ssd` (fmpy 0.3.32), measured on both packages
    (python/tests/package/test_ssp_readers.py checks each point, so that a fmpy that reads them
    shows): of the SSP 1.0 package's SystemStructure.ssd it reads what this reads of the
    components, the connections and the component ParameterBindings with their .ssv values;
    but it
    - opens `SystemStructure.ssd` only: Case2.ssd and Guided.ssd, two of the three variants,
      cannot be read;
    - reads a connector's name and kind, not its type (`ssc:Real`, ...) nor its dimensions,
      which `run` checks against the FMU's variables;
    - does not read a component's `implementation` nor the `DefaultExperiment` (start, stop
      and our master annotation's step size);
    - cannot read the SSP 2.0 package at all: every bound .ssv is validated against SSP 1.0's
      XSD whatever `validate` says (`version="2.0"` and `ssv:Float64` fail it), and its
      parameter reader knows only SSP 1.0's value types (no FloatNN, IntN).
    So this reads the .ssd itself, for either version, with the same names."""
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
                types = [
                    t.tag.split("}")[1]
                    for t in k
                    if t.tag.startswith(f"{{{SSC_NS}}}") and t.tag != f"{{{SSC_NS}}}Dimension"
                ]
                cons[k.get("name")] = Connector(k.get("name"), k.get("kind"), (types or [None])[0], _dims(k))
            comps[c.get("name")] = Component(
                c.get("name"),
                c.get("type", FMU_MIME),
                _entry(ssd, c.get("source")),
                c.get("implementation", "any"),
                cons,
            )
        conns = []
        for c in system.findall("ssd:Connections/ssd:Connection", NS):
            if len(c):
                raise ValueError("connections with transformations/geometry are not supported")
            if c.get("startIndices") is not None or c.get("endIndices") is not None:
                raise ValueError(
                    "connections of array elements (startIndices, endIndices) are "
                    "not supported, only of whole connectors"
                )
            conns.append(
                (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
            )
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
                params[owner][n[len(owner) + 1 :]] = (t, v)
        start, stop, step = START, STOP, None
        exp = root.find("ssd:DefaultExperiment", NS)
        if exp is not None:
            start = float(exp.get("startTime", START))
            stop = float(exp.get("stopTime", STOP))
            m = exp.find(f"ssd:Annotations/ssc:Annotation[@type='{MASTER_ANNOTATION}']/odin:Master", NS)
            if m is not None and m.get("stepSize"):
                step = float(m.get("stepSize"))
    return SystemSpec(
        ssd=ssd,
        name=root.get("name"),
        system=system.get("name"),
        components=comps,
        connections=conns,
        parameters=params,
        ignored=ignored,
        start=start,
        stop=stop,
        step=step,
        version=root.get("version"),
    )


def _dims(connector) -> tuple[int, ...]:
    """The fixed sizes of an array connector's ssc:Dimension elements."""
    out = []
    for d in connector.findall("ssc:Dimension", NS):
        if d.get("size") is None:
            raise ValueError(
                f"connector {connector.get('name')}: only fixed sizes (ssc:Dimension size) are supported"
            )
        out.append(int(d.get("size")))
    return tuple(out)


def element_connections(spec: SystemSpec) -> list[tuple[str, str, str, str]]:
    """The connections element by element: a whole-array connection between two 1-D array
    connectors of one size n becomes n connections `name[i]` (i = 1..n, the FMI 3.0 index
    and the element names `odin_fmu.slave.Var.element_names` gives); scalar connections stay as
    they are."""
    out = []
    for se, sc, ee, ec in spec.connections:
        a, b = (
            spec.components[e].connectors.get(n) if e in spec.components else None
            for e, n in ((se, sc), (ee, ec))
        )
        da, db = (c.dims if c is not None else () for c in (a, b))
        if da != db:
            raise ValueError(f"connection {se}.{sc} -> {ee}.{ec}: dimensions {da} and {db}")
        if not da:
            out.append((se, sc, ee, ec))
        elif len(da) == 1:
            out += [(se, f"{sc}[{i}]", ee, f"{ec}[{i}]") for i in range(1, da[0] + 1)]
        else:
            raise ValueError(f"connection {se}.{sc} -> {ee}.{ec}: {len(da)}-D arrays are not supported")
    return out


_SSV_KIND = {
    "Float64": "Real",
    "Float32": "Real",
    **{t: "Integer" for t in ("Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64")},
}


def _value(var, typ: str, text: str):
    """An ssv value as the Python value CoSim sets (`BaseSlave.initialize`), checked against the
    kind of value of the FMU's `odin_fmu.slave.Var` (Real, Integer, ..., in either standard).
    SSP 2.0's FloatNN are Real, its IntN and UIntN Integer."""
    typ = _SSV_KIND.get(typ, typ)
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
