"""report.html: one self-contained page of a reproduction, for a reader with a browser.

    from odin_fmu import report
    report.write_report(Path("results/identified"))   # -> results/identified/report.html

Every reproduction (`odin-fmu reproduce`) writes it beside `tables.md`. It is built from the
results folder only: the Markdown pages there (`claims.md` first when present, then `tables.md`,
then any other `*.md`), every PNG figure, embedded as base64, and `run_info.json` (the preset, the
seeds, the methods, the versions of the FMUs and of the tools). The page has inline CSS and no
script, font or link to anything outside it, so it opens anywhere, offline, as one file.

The Markdown subset the results pages use is converted here (headings, pipe tables, lists,
fenced code, paragraphs, `code`, **bold**, *emphasis*, links); all text is HTML-escaped.
"""

from __future__ import annotations

import base64
import html
import json
import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

REPORT_NAME = "report.html"
# The Markdown pages, in this order; any other *.md in the folder follows, sorted.
PAGES = ("claims.md", "tables.md")
PAPER = "J. Mar. Sci. Eng. 2023, 11(11), 2119, doi 10.3390/jmse11112119"

CSS = """
body { font: 15px/1.45 system-ui, sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem;
       color: #1b1b1b; }
h1 { font-size: 1.6rem; } h2 { border-bottom: 1px solid #ccc; margin-top: 2.2rem; }
table { border-collapse: collapse; margin: .8rem 0; font-size: .9rem; }
th, td { border: 1px solid #bbb; padding: .2rem .5rem; text-align: right; }
th:first-child, td:first-child { text-align: left; }
thead th { background: #eef1f5; }
tbody tr:nth-child(even) { background: #f8f9fb; }
code, pre { font-family: ui-monospace, monospace; font-size: .88em; background: #f3f3f3; }
pre { padding: .6rem; overflow-x: auto; }
figure { margin: 1.2rem 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: .85rem; color: #555; }
dl { display: grid; grid-template-columns: max-content auto; gap: .2rem 1rem; }
dt { font-weight: 600; } dd { margin: 0; }
.source { color: #666; font-size: .85rem; }
"""


# ------------------------------------------------------------------ Markdown -> HTML
def _inline(text: str) -> str:
    """Escaped text with `code`, **bold**, *emphasis* and [links](url)."""
    parts = re.split(r"(`[^`]+`)", text)
    out = []
    for p in parts:
        if len(p) > 1 and p.startswith("`") and p.endswith("`"):
            out.append(f"<code>{html.escape(p[1:-1])}</code>")
            continue
        p = html.escape(p, quote=False)
        p = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", lambda m: f'<a href="{html.escape(m[2])}">{m[1]}</a>', p)
        p = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", p)
        p = re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<em>\1</em>", p)
        out.append(p)
    return "".join(out)


def _cells(line: str) -> list[str]:
    line = line.strip()
    if line.startswith("|"):
        line = line[1:]
    if line.endswith("|") and not line.endswith("\\|"):
        line = line[:-1]
    return [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)]


def _is_rule(line: str) -> bool:
    return bool(re.fullmatch(r"\s*\|?\s*:?-{2,}:?\s*(\|\s*:?-{2,}:?\s*)*\|?\s*", line))


def markdown_to_html(text: str, shift: int = 1) -> str:
    """The HTML of the Markdown `text`; headings are moved down `shift` levels (so that a page's
    `#` title becomes an `<h2>` under the report's `<h1>`)."""
    lines = text.splitlines()
    out: list[str] = []
    para: list[str] = []
    i = 0

    def flush():
        if para:
            out.append(f"<p>{_inline(' '.join(s.strip() for s in para))}</p>")
            para.clear()

    while i < len(lines):
        line = lines[i]
        if line.strip().startswith("```"):
            flush()
            j = i + 1
            while j < len(lines) and not lines[j].strip().startswith("```"):
                j += 1
            out.append(f"<pre><code>{html.escape(chr(10).join(lines[i + 1 : j]))}</code></pre>")
            i = j + 1
            continue
        m = re.match(r"(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            flush()
            level = min(6, len(m[1]) + shift)
            out.append(f"<h{level}>{_inline(m[2])}</h{level}>")
            i += 1
            continue
        if "|" in line and i + 1 < len(lines) and _is_rule(lines[i + 1]):
            flush()
            head = _cells(line)
            rows = []
            i += 2
            while i < len(lines) and "|" in lines[i] and lines[i].strip():
                cells = _cells(lines[i])
                if len(cells) > len(head) > 0:
                    # An unescaped | inside the last cell (e.g. |e|): keep it there.
                    cells = cells[: len(head) - 1] + ["|".join(cells[len(head) - 1 :])]
                rows.append(cells)
                i += 1
            th = "".join(f"<th>{_inline(c)}</th>" for c in head)
            body = "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in rows)
            out.append(f"<table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table>")
            continue
        m = re.match(r"\s*([-*+]|\d+[.)])\s+(.*)", line)
        if m:
            flush()
            tag = "ol" if m[1][0].isdigit() else "ul"
            items = []
            while i < len(lines):
                m = re.match(r"\s*([-*+]|\d+[.)])\s+(.*)", lines[i])
                if m:
                    items.append(m[2])
                elif lines[i].strip() and items and lines[i].startswith((" ", "\t")):
                    items[-1] += " " + lines[i].strip()  # a continuation line
                else:
                    break
                i += 1
            out.append(f"<{tag}>" + "".join(f"<li>{_inline(t)}</li>" for t in items) + f"</{tag}>")
            continue
        if not line.strip():
            flush()
        else:
            para.append(line)
        i += 1
    flush()
    return "\n".join(out)


# ------------------------------------------------------------------ the page
def _definition_list(items) -> str:
    return (
        "<dl>"
        + "".join(f"<dt>{html.escape(str(k))}</dt><dd>{html.escape(str(v))}</dd>" for k, v in items)
        + "</dl>"
    )


def _fmu_versions(info: dict) -> list[tuple[str, str]]:
    """(FMU, what its model description says and its SHA-256) for the FMUs of the run."""
    rows = []
    dist = (info.get("args") or {}).get("dist")
    for name, sha in sorted((info.get("fmus") or {}).items()):
        desc = f"SHA-256 {sha}"
        try:
            from . import paths

            path = paths.dist_dir(None if dist in (None, "None") else dist) / name
            with zipfile.ZipFile(path) as z:
                md = ET.fromstring(z.read("modelDescription.xml"))
            got = [
                f"FMI {md.get('fmiVersion')}",
                md.get("version") and f"version {md.get('version')}",
                md.get("generationTool"),
                md.get("guid") and f"guid {md.get('guid')}",
            ]
            desc = ", ".join(filter(None, got)) + "; " + desc
        except (OSError, KeyError, ET.ParseError, zipfile.BadZipFile):
            pass  # the FMU has moved since: its hash stays the record
        rows.append((name, desc))
    return rows


def _tool_versions(info: dict) -> list[tuple[str, str]]:
    from . import __version__

    rows = [("odin_fmu", __version__)]
    rows += [(k, info[k]) for k in ("python", "numpy", "fmpy") if info.get(k)]
    for mod in ("matplotlib", "dask"):
        try:
            rows.append((mod, __import__(mod).__version__))
        except ImportError:
            pass
    if info.get("machine"):
        rows.append(("machine", info["machine"]))
    return rows


def build_report(folder: Path) -> str:
    """The HTML of the report of the results folder `folder` (see the module doc)."""
    folder = Path(folder)
    try:
        info = json.loads((folder / "run_info.json").read_text())
    except (OSError, ValueError):
        info = {}
    args = info.get("args") or {}
    preset = info.get("preset") or "none (the FMUs' defaults)"
    seeds = info.get("seeds") or []
    seeds_text = (
        f"{len(seeds)} seeds, {seeds[0]}..{seeds[-1]}"
        if len(seeds) > 1
        else ", ".join(map(str, seeds)) or "not recorded"
    )
    body = [
        f"<h1>Reproduction of Section 4 of {html.escape(PAPER)}</h1>",
        f'<p class="source">From the results folder <code>{html.escape(folder.name)}</code>: '
        "the tables beside the paper's, the figures, and the setting of the run.</p>",
    ]

    pages = [folder / p for p in PAGES if (folder / p).is_file()]
    pages += sorted(p for p in folder.glob("*.md") if p.name not in PAGES)
    for page in pages:
        body.append(f'<section id="{html.escape(page.stem)}">')
        body.append(markdown_to_html(page.read_text()))
        body.append(f'<p class="source">{html.escape(page.name)}</p></section>')

    figures = sorted(folder.glob("*.png"))
    if figures:
        body.append('<section id="figures"><h2>Figures</h2>')
        seed = args.get("fig_seed")
        if seed:
            body.append(f"<p>From the runs with seed {html.escape(str(seed))}.</p>")
        for f in figures:
            data = base64.b64encode(f.read_bytes()).decode("ascii")
            body.append(
                f'<figure><img alt="{html.escape(f.stem)}" src="data:image/png;base64,{data}">'
                f"<figcaption>{html.escape(f.name)}</figcaption></figure>"
            )
        body.append("</section>")

    run = [("preset", preset)]
    if info.get("preset_params"):
        run.append(("preset parameters", json.dumps(info["preset_params"], sort_keys=True)))
    run += [
        ("seeds", seeds_text),
        ("methods", ", ".join(map(str, info.get("methods") or [])) or "-"),
        ("cases", args.get("cases", "-")),
        ("stop time [s]", args.get("stop", "-")),
    ]
    for k in ("set", "plant_set"):
        if args.get(k) not in (None, "[]"):
            run.append((f"--{k.replace('_', '-')}", args[k]))
    if info.get("failed_runs") is not None:
        run.append(("failed runs", info["failed_runs"]))
    if info.get("wall_s") is not None:
        run.append(("wall time [s]", f"{info['wall_s']:.1f}"))
    body.append('<section id="run"><h2>The run</h2>' + _definition_list(run) + "</section>")
    body.append(
        '<section id="versions"><h2>Versions</h2><h3>FMUs</h3>'
        + _definition_list(_fmu_versions(info))
        + "<h3>Tools</h3>"
        + _definition_list(_tool_versions(info))
        + "</section>"
    )
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>odin-fmu reproduction: {html.escape(folder.name)}</title>"
        f"<style>{CSS}</style></head>\n<body>\n" + "\n".join(body) + "\n</body></html>\n"
    )


def write_report(folder: Path) -> Path:
    """Writes `folder/report.html` (see the module doc) and returns its path."""
    path = Path(folder) / REPORT_NAME
    path.write_text(build_report(folder), encoding="utf-8")
    return path
