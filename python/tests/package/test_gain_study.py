"""odin_fmu.gain_study (the r5 x r6 study on the sweep) and reproduce.py's `--preset printed`:
the paper's printed second-filter gains leave the funnel (within 2 s), the defaults do not."""

import csv
import math

import pytest

from odin_fmu import gain_study, reproduce
from odin_fmu.cli import gain_study as gain_study_cli
from odin_fmu.cli import reproduce as reproduce_cli

PNG = b"\x89PNG\r\n\x1a\n"


def test_cells_snap_to_printed_and_default_and_dedupe():
    default = (1.5 * math.sqrt(1500.0), 1500.0)
    pts = gain_study.cells(gain_study.R5, gain_study.R6, gain_study.RATIOS, default)
    assert len(pts) == 8 * 8 + 5 * 8
    pairs = {(p["panel"], p["r5"], p["r6"]) for p in pts}
    # 58.09 and the ratios 0.32 and 1.5 land exactly on the default and printed pairs
    for panel in ("r5", "ratio"):
        assert (panel, 1.0, 10.0) in pairs and (panel, default[0], 1500.0) in pairs
    runs = gain_study.make_runs(pts, cases=[1, 2], seeds=[1, 2], stop=1.0)
    distinct = {(p["r5"], p["r6"]) for p in pts}
    assert len(runs) == len(distinct) * 2 * 2 < len(pts) * 2 * 2
    assert all(r["method"] == 1 and set(r["ctrl_params"]) == {"r5", "r6"} for r in runs)


def test_tiny_grid_printed_cell_leaves_the_funnel(fmus, tmp_path):
    out = tmp_path / "gs"
    assert (
        gain_study_cli.main(
            [
                "--r5",
                "1",
                "58.09",
                "--r6",
                "10",
                "1500",
                "--ratios",
                "--seeds",
                "1",
                "--stop",
                "10",
                "--workers",
                "2",
                "--no-build",
                "--no-progress",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    for name in ("gain_study.csv", "summary.md", "runs.csv", "gain_case1.png", "gain_case2.png"):
        assert (out / name).stat().st_size > 0, name
    for case in (1, 2):
        assert (out / f"gain_case{case}.png").read_bytes()[:8] == PNG
    rows = list(csv.DictReader((out / "gain_study.csv").open()))
    assert len(rows) == 2 * 2 * 2  # cases x r5 x r6, one panel
    cell = {(int(r["case"]), float(r["r5"]), float(r["r6"])): r for r in rows}
    d5 = gain_study.default_gains()[0]
    assert d5 == pytest.approx(58.09, abs=1e-9)
    for case in (1, 2):
        printed, default = cell[(case, 1.0, 10.0)], cell[(case, d5, 10.0)]
        assert float(printed["margin_worst"]) > 1.0 > float(default["margin_worst"])
        assert float(printed["margin_worst"]) > float(default["margin_worst"])
        assert printed["seeds_out"] == "1" and float(printed["first_exit_min"]) < 2.0
        assert default["seeds_out"] == "0" and default["holds"] == "True"
    md = (out / "summary.md").read_text()
    assert "printed (r5 = 1, r6 = 10)" in md and "Run time" in md


def test_reproduce_preset_changes_only_the_proposed_method():
    runs = reproduce.make_runs(
        [1],
        [1, 4],
        [1, 2],
        5.0,
        fig_seed=1,
        ctrl_set={"theta_t": 0.25},
        method_params={1: dict(reproduce.PRESETS["printed"]["ctrl"])},
    )
    by = {(r["method"], r["seed"]): r for r in runs}
    assert by[(1, 1)]["ctrl_params"] == {"r5": 1.0, "r6": 10.0, "theta_t": 0.25}
    assert by[(4, 2)]["ctrl_params"] == {"theta_t": 0.25}
    assert by[(1, 1)].get("keep") and not by[(1, 2)].get("keep")


def test_reproduce_preset_printed_shows_the_funnel_failure(fmus, tmp_path):
    assert (
        reproduce_cli.main(
            [
                "--preset",
                "printed",
                "--seeds",
                "1",
                "--stop",
                "5",
                "--methods",
                "1",
                "--jobs",
                "1",
                "--no-build",
                "--no-figures",
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    md = (tmp_path / "tables.md").read_text()
    assert "Preset `printed`" in md and "r5 = 1, r6 = 10" in md
    for case in (1, 2):
        section = md.split(f"## Case {case}")[1].split("## Case")[0]
        line = next(line for line in section.splitlines() if line.startswith("| proposed | 0 of 1"))
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert float(cells[3].replace(",", "")) > 1.0  # worst seed: outside the funnel
        assert cells[5] == "1"  # seeds out
        assert f"Case {case} proposed: 1 of 1 completed runs left the funnel" in md
