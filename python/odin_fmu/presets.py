"""Named parameter sets of both FMUs (`presets/NAME.json` of the checkout) and their SSP 1.0 files.

A preset is `{"OdinAuv": {name: value, ...}, "RegionTrackingController": {name: value, ...}}`
with the FMUs' own variable names: the values that differ from the FMUs' defaults, for
Case 1 (the controller's defaults). `s1` is empty: the defaults themselves. `identified` (the
quickstart's default) is the preset chosen by the study of docs/identification.md: the best fit
to Table 1 among the points that keep every stated setting and every ordering claim. Every
shipped preset keeps every setting the paper states (`odin_fmu.identify.settings`, tested).
Any FMI tool can apply the same values from `presets/NAME_OdinAuv.ssv` and
`presets/NAME_RegionTrackingController.ssv` (SSP 1.0 parameter values, written by `write`).

    from odin_fmu import presets
    p = presets.load("identified")
    p.plant, p.ctrl                    # dicts of overrides
    presets.names()                    # ["identified", "s1"]
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from . import paths

PLANT, CTRL = "OdinAuv", "RegionTrackingController"
SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"


def preset_dir() -> Path:
    """`presets/` of the checkout (else of the current directory)."""
    return (paths.repo_root() or Path.cwd()) / "presets"


@dataclass
class Preset:
    name: str
    plant: dict
    ctrl: dict


def names() -> list[str]:
    d = preset_dir()
    return sorted(p.stem for p in d.glob("*.json")) if d.is_dir() else []


def load(name: str) -> Preset:
    f = preset_dir() / f"{name}.json"
    if not f.is_file():
        raise FileNotFoundError(f"no preset {name!r} ({f}); presets: {', '.join(names()) or 'none'}")
    d = json.loads(f.read_text())
    unknown = set(d) - {PLANT, CTRL}
    if unknown:
        raise ValueError(f"{f}: keys {sorted(unknown)}; a preset has {PLANT!r} and {CTRL!r} only")
    return Preset(name, dict(d.get(PLANT, {})), dict(d.get(CTRL, {})))


def _ssv(name: str, component: str, values: dict, md, description: str) -> bytes:
    ET.register_namespace("ssv", SSV_NS)
    q = lambda tag: f"{{{SSV_NS}}}{tag}"  # noqa: E731
    root = ET.Element(
        q("ParameterSet"),
        {
            "version": "1.0",
            "name": f"{name}_{component}",
            "description": description,
            "generationTool": "odin-fmu identify",
        },
    )
    params = ET.SubElement(root, q("Parameters"))
    types = {v.name: v.type for v in md.modelVariables}
    for k, v in values.items():
        kind = types.get(k)
        if kind is None:
            raise KeyError(f"{component} has no variable {k!r}")
        text = {
            "Real": lambda x: repr(float(x)),
            "Integer": lambda x: str(int(x)),
            "Boolean": lambda x: "true" if x else "false",
        }.get(kind, str)(v)
        ET.SubElement(ET.SubElement(params, q("Parameter"), name=k), q(kind), value=text)
    ET.indent(root)
    return b'<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="utf-8") + b"\n"


def write(
    name: str, plant: dict, ctrl: dict, description: str, out: Path | None = None, dist=None
) -> list[Path]:
    """Write `NAME.json` and the two `.ssv` files into `out` (default `preset_dir()`), every
    name checked against the FMUs' model descriptions. Returns the files written."""
    from fmpy import read_model_description

    out = Path(out) if out is not None else preset_dir()
    out.mkdir(parents=True, exist_ok=True)
    plant_fmu, ctrl_fmu = paths.require_fmus(dist)
    files = []
    for comp, values, fmu in ((PLANT, plant, plant_fmu), (CTRL, ctrl, ctrl_fmu)):
        f = out / f"{name}_{comp}.ssv"
        f.write_bytes(_ssv(name, comp, values, read_model_description(str(fmu)), description))
        files.append(f)
    f = out / f"{name}.json"
    f.write_text(json.dumps({PLANT: plant, CTRL: ctrl}, indent=2) + "\n")
    return [f, *files]


def read_ssv(path) -> dict:
    """name -> value of an .ssv written by `write` (Real as float, Integer as int, Boolean)."""
    root = ET.parse(path).getroot()
    out = {}
    for p in root.iter(f"{{{SSV_NS}}}Parameter"):
        (el,) = list(p)
        kind, text = el.tag.split("}")[1], el.get("value")
        out[p.get("name")] = {"Real": float, "Integer": int, "Boolean": lambda s: s == "true"}.get(kind, str)(
            text
        )
    return out
