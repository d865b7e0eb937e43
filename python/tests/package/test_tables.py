"""The table generator odin_fmu.tables on synthetic runs: simulated values and the
paper's values land in the right cells."""

import csv
import math

import pytest

from odin_fmu import metrics
from odin_fmu import tables as reproduce_tables

SEEDS = (1, 2, 3)


def _metrics(case, method, seed):
    """Synthetic metrics whose value encodes where they came from."""
    m = {f"scis_T{i}": 1000.0 * method + 100.0 * i + seed for i in range(1, 9)}
    m["scis_total"] = sum(m.values())
    m["sscs"] = case + method + seed / 10
    m["funnel_margin"] = 0.1 * method + 0.01 * seed
    m.update({f"funnel_margin_{a}": 0.5 for a in metrics.AXES})
    m["first_exit"] = 12.0 if (method == 4 and seed == 2) else float("nan")
    m.update({f"band_share_{a}": 0.5 for a in metrics.AXES})
    m["band_share_all"] = 0.25
    m.update({f"mean_abs_e_{a}": 0.05 for a in metrics.AXES})
    return m


@pytest.fixture(scope="module")
def tables():
    rows = [
        dict(case=c, method=m, seed=s, wall_s=1.0, error="", **_metrics(c, m, s))
        for c in (1, 2)
        for m in (1, 2, 3, 4)
        for s in SEEDS
    ]
    stats, ratios = reproduce_tables.aggregate(rows)
    md = reproduce_tables.markdown(stats, ratios, [1, 2, 3, 4], [1, 2], len(SEEDS), 100.0)
    return stats, ratios, md, reproduce_tables.summary_rows(stats), reproduce_tables.ratio_rows(ratios)


def _md_row(md, case, first, second):
    """The cells of the Markdown row (method, source) in the first table of a case."""
    section = md.split(f"## Case {case}")[1].split("### Ratios")[0]
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) > 2 and cells[0] == first and cells[1].startswith(second):
            return dict(zip(["method", "source"] + [f"T{i}" for i in range(1, 9)] + ["Total", "SSCS"], cells))
    raise AssertionError(f"no row {first!r} / {second!r} in case {case}")


def test_paper_cells_in_markdown(tables):
    md = tables[2]
    r31 = _md_row(md, 2, "R31 (reconstructed)", "paper")
    assert r31["T7"] == "3,848" and r31["Total"] == "55,025" and r31["SSCS"] == "7.15"
    prop = _md_row(md, 1, "proposed", "paper")
    assert prop["Total"] == "14,621" and prop["T1"] == "2,546" and prop["SSCS"] == "6.41"
    r28 = _md_row(md, 2, "R28 (reconstructed)", "paper")
    assert r28["T1"] == "50,970" and r28["Total"] == "170,434"
    assert "38,483" in md  # the printed value is mentioned, as the documented correction
    with pytest.raises(AssertionError):
        _md_row(md, 1, "unfiltered", "paper")  # no paper row for the ablation


def test_sim_cells_in_markdown(tables):
    md = tables[2]
    sim = _md_row(md, 2, "R31 (reconstructed)", "sim")
    half = metrics.t_quantile(0.975, 2) * 1.0 / math.sqrt(3)  # seeds 1, 2, 3: sd 1
    assert sim["T7"] == f"3,702 ± {half:,.0f}"
    assert sim["source"] == "sim (n=3)"


def test_paper_values_in_summary_csv(tables):
    rows = {(r["case"], r["method"], r["metric"]): r for r in tables[3]}
    assert rows[(2, 3, "scis_T7")]["paper"] == 3848
    assert rows[(2, 3, "scis_total")]["paper"] == 55025
    assert rows[(1, 1, "scis_total")]["paper"] == 14621
    assert rows[(1, 2, "sscs")]["paper"] == 12.92
    assert rows[(1, 4, "scis_total")]["paper"] == ""
    assert rows[(2, 3, "scis_T7")]["mean"] == pytest.approx(3702.0)
    assert rows[(2, 3, "scis_T7")]["sim_over_paper"] == pytest.approx(3702 / 3848)
    assert rows[(1, 1, "funnel_margin")]["mean"] == pytest.approx(0.12)


def test_ratios_beside_paper_ratios(tables):
    ratios = {(r["case"], r["ratio"], r["metric"]): r for r in tables[4]}
    r = ratios[(1, "R28/proposed", "scis_total")]
    assert r["paper"] == pytest.approx(95976 / 14621)
    assert r["n"] == 3
    # per-seed ratios of the synthetic totals, then their mean
    tot = lambda m, s: sum(1000.0 * m + 100.0 * i + s for i in range(1, 9))  # noqa: E731
    assert r["mean"] == pytest.approx(sum(tot(2, s) / tot(1, s) for s in SEEDS) / 3)
    assert ratios[(2, "R31/proposed", "sscs")]["paper"] == pytest.approx(7.15 / 7.05)
    assert ratios[(2, "R28/R31", "scis_total")]["paper"] == pytest.approx(170434 / 55025)
    assert ratios[(1, "unfiltered/proposed", "sscs")]["paper"] == ""
    md = tables[2]
    assert "| R28 / proposed | " in md and f"{95976 / 14621:.2f}" in md


def test_funnel_table(tables):
    stats, md = tables[0], tables[2]
    assert stats[(1, 4)]["first_exit"][2] == 1  # one seed of method 4 left the funnel
    assert stats[(1, 1)]["first_exit"][2] == 0
    assert stats[(1, 3)]["funnel_margin_max"][0] == pytest.approx(0.33)
    section = md.split("## Case 1")[1].splitlines()
    line = next(line for line in section if line.startswith("| unfiltered | 0 of 3"))
    cells = [c.strip() for c in line.strip("|").split("|")]
    assert cells[2].startswith("0.4")  # funnel margin: 0.4 + 0.01 seed, mean 0.42
    assert cells[3] == "0.430"  # worst seed
    assert cells[4] == "–"  # no true-pose margin in these synthetic runs
    assert cells[5] == "1"  # seeds that left the funnel


def test_failed_runs_reported():
    ok = dict(case=1, method=1, seed=1, wall_s=1.0, error="", **_metrics(1, 1, 1))
    bad = dict(case=1, method=1, seed=2, wall_s=1.0, error="boom", failed_at=1.87)
    allbad = dict(case=1, method=4, seed=1, wall_s=1.0, error="boom", failed_at=0.5)
    stats, ratios = reproduce_tables.aggregate([ok, bad, allbad])
    assert stats[(1, 1)]["runs_failed"][:1] == (1.0,) and stats[(1, 1)]["runs_failed"][2] == 2
    assert stats[(1, 1)]["scis_total"][2] == 1 and stats[(1, 4)]["failed_at"][0] == 0.5
    md = reproduce_tables.markdown(stats, ratios, [1, 4], [1], 2, 100.0)
    assert "| unfiltered | sim (all 1 runs failed, first at t = 0.50 s) |" in md
    assert "| proposed | 1 of 2 (first at 1.87 s) |" in md
    assert "no pair of methods" in md


def test_write_csv_roundtrip(tmp_path, tables):
    p = tmp_path / "summary.csv"
    reproduce_tables.write_csv(p, tables[3])
    got = list(csv.DictReader(p.open()))
    assert any(
        r["case"] == "2" and r["method"] == "3" and r["metric"] == "scis_T7" and r["paper"] == "3848"
        for r in got
    )
