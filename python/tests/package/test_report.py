"""report.html (odin_fmu.report): one self-contained page per reproduction, built from the results
folder; a reproduction writes it beside tables.md; Debian's headless chromium loads it with no
console error and draws every figure."""

import base64
import html
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from odin_fmu import report
from odin_fmu.cli import reproduce as reproduce_cli

# The smallest valid PNG (1 x 1, one grey pixel).
PNG = base64.b64decode(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAAAAAA6fptVAAAACklEQVR4nGNoAAAAggCBd81ytgAAAABJRU5ErkJggg=="
)

TABLES = """# Case 1: SCIS per thruster

| method | T1 | total | paper |
|---|---:|---:|---:|
| proposed | 1.5e+03 +- 12 | 9876 | 9.1e+03 |
| R28 `a<b>` | 2 | 3 | 4 |
| R31 | 5 | 6 | max |e| < 1 |

Funnel margin > 0 on *every* seed, **all** runs.

- one
- two
"""
CLAIMS = "# Claims\n\n| claim | kept |\n|---|---|\n| proposed uses less energy | yes |\n"


def results(folder: Path, pngs=("fig_case1_proposed_errors.png", "fig_compare.png"), png=PNG):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "tables.md").write_text(TABLES)
    (folder / "claims.md").write_text(CLAIMS)
    for name in pngs:
        (folder / name).write_bytes(png)
    info = dict(
        args={"cases": "[1]", "stop": "100.0", "fig_seed": "1", "dist": "None"},
        seeds=[1, 2, 3],
        methods=[1, 3],
        preset="identified",
        fmus={"OdinAuv.fmu": "ab" * 32},
        python="3.11.7",
        numpy="2.4.6",
        fmpy="0.3.32",
        failed_runs=0,
        wall_s=12.5,
    )
    (folder / "run_info.json").write_text(json.dumps(info))
    return folder


def test_the_page_is_self_contained_with_tables_figures_and_versions(tmp_path):
    page = report.write_report(results(tmp_path / "r"))
    assert page == tmp_path / "r" / "report.html"
    text = page.read_text()
    # Nothing from outside: no script, stylesheet, font or image that is not inline.
    assert not re.search(r"<script|<link|@import|url\(|src=\"(?!data:image/png;base64,)", text)
    imgs = re.findall(r'src="data:image/png;base64,([A-Za-z0-9+/=]+)"', text)
    assert [base64.b64decode(i) for i in imgs] == [PNG, PNG]
    # The claims come before the tables; the tables are tables, the text escaped.
    assert text.index("Claims") < text.index("Case 1: SCIS per thruster")
    assert text.count("<table>") == 2 and "<td>1.5e+03 +- 12</td>" in text
    assert "<code>a&lt;b&gt;</code>" in text and "<b>" not in text
    assert "<td>max|e|&lt; 1</td></tr>" in text  # a stray | stays in its cell
    assert "<em>every</em>" in text and "<strong>all</strong>" in text and "<li>two</li>" in text
    for fact in ("identified", "3 seeds, 1..3", "0.3.32", "2.4.6", "abab", "odin_fmu"):
        assert fact in text, fact


def test_a_folder_without_run_info_or_figures_still_gives_a_page(tmp_path):
    (tmp_path / "tables.md").write_text(TABLES)
    text = report.build_report(tmp_path)
    assert "<table>" in text and "not recorded" in text and "<img" not in text


def test_a_reproduction_writes_the_report_beside_tables_md(dist, tmp_path):
    out = tmp_path / "out"
    code = reproduce_cli.main(
        [
            "--seeds",
            "1",
            "--cases",
            "1",
            "--methods",
            "1",
            "--stop",
            "5",
            "--scheduler",
            "inline",
            "--out",
            str(out),
            "--no-build",
        ]
    )
    assert code == 0
    text = (out / "report.html").read_text()
    pngs = sorted(out.glob("*.png"))
    assert pngs and text.count("data:image/png;base64,") == len(pngs)
    assert "<table>" in text and "OdinAuv.fmu" in text and "FMI 2.0" in text


# ------------------------------------------------------------------ in a real browser
CHECK = """<script>
window.__errors = [];
window.addEventListener("error", function (e) {
  var t = e.target;
  window.__errors.push(t && t !== window ? "failed to load " + (t.tagName || "") : "error " + e.message);
}, true);
var __error = console.error;
console.error = function () { window.__errors.push("console.error " + [].join.call(arguments, " "));
                              __error.apply(console, arguments); };
window.addEventListener("load", function () {
  var imgs = [].slice.call(document.images);
  var pre = document.createElement("pre");
  pre.id = "odin-check";
  pre.textContent = JSON.stringify({
    images: imgs.length,
    drawn: imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length,
    errors: window.__errors});
  document.body.appendChild(pre);
});
</script>"""


def chromium():
    exe = shutil.which("chromium")
    if exe is None:
        pytest.fail("no chromium: Debian package chromium (scripts/setup --all installs it)", pytrace=False)
    return exe


def open_in_chromium(page: Path, tmp: Path) -> dict:
    """Loads a copy of `page` with CHECK first in its <head> in headless chromium; returns what
    CHECK wrote into the DOM after the load event, plus the console lines chromium logged."""
    text = page.read_text()
    probe = tmp / "probe.html"
    probe.write_text(text.replace("<head>", "<head>" + CHECK, 1))
    cmd = [
        chromium(),
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--no-first-run",
        f"--user-data-dir={tmp / 'profile'}",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=10000",
        "--dump-dom",
        probe.as_uri(),
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=dict(os.environ, HOME=str(tmp)))
    assert r.returncode == 0, r.stderr[-3000:]
    m = re.search(r'<pre id="odin-check">(.*?)</pre>', r.stdout, re.S)
    assert m, f"the check did not run: {r.stdout[-1000:]}\n{r.stderr[-2000:]}"
    got = json.loads(html.unescape(m[1]))
    got["console"] = [line for line in r.stderr.splitlines() if "CONSOLE" in line]
    return got


def test_chromium_loads_the_page_with_no_error_and_draws_every_figure(tmp_path):
    page = report.write_report(results(tmp_path / "r"))
    got = open_in_chromium(page, tmp_path)
    assert got["errors"] == [] and got["console"] == [], got
    assert got["images"] == 2 and got["drawn"] == 2, got


def test_chromium_check_sees_a_figure_that_is_not_drawn(tmp_path):
    # The check can fail: a PNG that is not one is counted as not drawn, and its load error seen.
    page = report.write_report(results(tmp_path / "r", pngs=("fig_broken.png",), png=b"not a png"))
    got = open_in_chromium(page, tmp_path)
    assert got["images"] == 1 and got["drawn"] == 0, got
    assert got["errors"] == ["failed to load IMG"], got
