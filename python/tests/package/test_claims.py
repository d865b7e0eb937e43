"""The claims table (odin_fmu.claims) is computed from the run rows: synthetic runs built from
the paper's own tables give the paper's figures, and changing the runs changes the figures and
the verdicts."""

import math

import pytest

from odin_fmu import claims, paper

SEEDS = (1, 2, 3, 4, 5)


def _run(case, method, seed, scale=1.0, margin=0.5, err=0.05):
    """A run whose metrics are the paper's row times `scale` times a small per-seed jitter."""
    r = paper.row(case, method)
    j = scale * (1.0 + 0.002 * ((seed * 7 + method * 3) % 5 - 2))
    row = dict(
        case=case,
        method=method,
        seed=seed,
        error="",
        **{f"scis_T{i + 1}": v * j for i, v in enumerate(r.scis)},
    )
    row["scis_total"] = sum(row[f"scis_T{i}"] for i in range(1, 9))
    row["sscs"] = r.sscs * j
    row["funnel_margin"] = margin
    row.update({f"mean_abs_e_true_{a}": err for a in ("x", "y", "z")})
    return row


def _rows(changes=None):
    """Runs of both cases, three methods, five seeds; `changes[(case, method)]` = kwargs."""
    changes = changes or {}
    return [_run(c, m, s, **changes.get((c, m), {})) for c in (1, 2) for m in (1, 2, 3) for s in SEEDS]


def _find(cs, *key):
    (c,) = [c for c in cs if c.key == key]
    return c


def test_runs_equal_to_the_tables_give_the_papers_figures_and_every_claim_holds():
    cs = claims.evaluate(_rows())
    for case, other, metric in [
        (1, 2, "scis_T1"),
        (1, 2, "scis_total"),
        (1, 3, "sscs"),
        (2, 3, "scis_T7"),
        (2, 2, "sscs"),
    ]:
        c = _find(cs, "pct", case, other, metric)
        assert c.ours[0] == pytest.approx(paper.derived(case, other, metric), abs=0.5)
        assert c.ours[2] == len(SEEDS) and math.isfinite(c.ours[1])
    assert _find(cs, "pct", 1, 2, "scis_total").paper == pytest.approx(84.77, abs=5e-3)
    assert _find(cs, "pct", 1, 3, "sscs").paper == pytest.approx(4.57, abs=5e-3)
    assert _find(cs, "average", 2, "sscs").paper == pytest.approx(-49.78, abs=5e-3)
    assert _find(cs, "average", 2, "sscs").text == -50.81
    assert all(c.holds for c in cs), [(c.group, c.label, c.verdict) for c in cs if not c.holds]
    assert claims.ordering_holds(cs)


def test_a_rougher_proposed_method_turns_the_ordering_claims_around():
    # the proposed method 5x rougher than its row: R28 (6.56x in Case 1) stays rougher, R31 not
    cs = claims.evaluate(_rows({(1, 1): dict(scale=5.0)}))
    assert _find(cs, "pct", 1, 2, "scis_total").holds
    r31 = _find(cs, "pct", 1, 3, "scis_total")
    assert r31.verdict == "fails"
    assert r31.ours[0] == pytest.approx(100 * (1 - 5 * 14621 / 26871), abs=1.0)
    assert _find(cs, "pct", 1, 2, "sscs").verdict == "fails"  # 5 x 6.41 > 12.92
    assert _find(cs, "pct", 2, 3, "scis_total").holds  # Case 2 untouched
    assert not claims.ordering_holds(cs)
    # the averages move with Case 1: R31's SCIS average is then far from 48.40 %
    assert _find(cs, "average", 3, "scis_total").verdict == "fails"


def test_a_seed_outside_the_funnel_or_a_failed_run_fails_the_funnel_claim():
    rows = _rows()
    (i,) = [i for i, r in enumerate(rows) if (r["case"], r["method"], r["seed"]) == (2, 3, 4)]
    rows[i]["funnel_margin"] = 1.2
    cs = claims.evaluate(rows)
    c = _find(cs, "funnel", 2, 3)
    assert c.verdict == "fails" and c.ours[:1] == (4.0,) and c.ours[2] == 5
    assert _find(cs, "funnel", 1, 3).holds and not claims.ordering_holds(cs)
    rows = _rows()
    rows[0] = dict(case=1, method=1, seed=1, error="fmi2Error: x", failed_at=3.0)
    cs = claims.evaluate(rows)
    assert _find(cs, "funnel", 1, 1).verdict == "fails"
    assert _find(cs, "pct", 1, 2, "scis_total").ours[2] == 4  # the failed seed drops out of the pairs


def test_an_error_that_goes_to_zero_fails_the_region_claim():
    assert _find(claims.evaluate(_rows()), "not_zero", 1).holds
    cs = claims.evaluate(_rows({(1, 1): dict(err=1e-4)}))
    assert _find(cs, "not_zero", 1).verdict == "fails" and _find(cs, "not_zero", 2).holds


def test_an_undecided_interval_is_open_and_missing_runs_are_not_run():
    # proposed equal to R31 on average in Case 2, with seed noise both ways: the interval holds 0
    rows = [r for r in _rows() if not (r["case"] == 2 and r["method"] == 1)]
    for s in SEEDS:
        r = _run(2, 3, s)
        f = 1.0 + 0.05 * (-1) ** s
        names = [f"scis_T{i}" for i in range(1, 9)] + ["scis_total", "sscs"]
        r.update(method=1, **{k: r[k] * f for k in names})
        rows.append(r)
    cs = claims.evaluate(rows)
    assert _find(cs, "pct", 2, 3, "scis_total").verdict == "open"
    only1 = claims.evaluate([r for r in _rows() if r["case"] == 1], cases=(1,))
    assert not any(c.key[:1] == ("average",) for c in only1)
    no_r31 = claims.evaluate([r for r in _rows() if r["method"] != 3])
    assert _find(no_r31, "pct", 1, 3, "scis_total").verdict == "not run"
    assert _find(no_r31, "funnel", 1, 3).verdict == "not run"


def test_the_horizontal_claim_follows_the_thruster_groups():
    rows = _rows()
    for r in rows:  # make the proposed method's vertical thrusters much smoother than its row
        if r["method"] == 1 and r["case"] == 1:
            for i in range(5, 9):
                r[f"scis_T{i}"] *= 0.1
    cs = claims.evaluate(rows)
    assert _find(cs, "horizontal", 1, 3).verdict == "fails"
    assert _find(cs, "horizontal", 2, 3).holds


def test_the_papers_inconsistencies_are_computed_not_typed():
    text = "\n".join(claims.inconsistencies())
    assert "-50.81 %" in text and "-49.78 %" in text  # conclusion vs its tables
    assert "38,483" in text and "3,848" in text and "92.74 %" in text
    assert "71.17 %" in text and "73.17 %" in text  # Case 1, T5 against [28]
    assert "84.50" not in text.split("names [28]")[0]  # a rounding difference is not flagged
    md = claims.markdown(claims.evaluate(_rows()))
    assert "| Case 1: SCIS reduction vs R28 | total |" in md and "**holds**" in md


def test_write_puts_claims_md_and_csv_in_the_results_folder(tmp_path, capsys):
    md = claims.write(tmp_path, _rows())
    assert (tmp_path / "claims.md").read_text().startswith("# The paper's claims, 5 seeds")
    assert "| claim |" in (tmp_path / "claims.md").read_text() and "| claim |" in md
    assert len((tmp_path / "claims.csv").read_text().splitlines()) == 1 + len(claims.evaluate(_rows()))
    assert "ordering claims all hold" in capsys.readouterr().out


def test_reproduce_writes_and_prints_the_claims_table_from_its_runs(tmp_path, dist, capsys):
    from odin_fmu.cli import reproduce

    out = tmp_path / "out"
    assert (
        reproduce.main(
            [
                "--seeds",
                "2",
                "--stop",
                "2",
                "--methods",
                "1",
                "2",
                "3",
                "--no-build",
                "--no-figures",
                "--scheduler",
                "inline",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    printed = capsys.readouterr().out
    tables, table = (out / "tables.md").read_text(), (out / "claims.md").read_text()
    assert "## The paper's claims against ours" in tables and "| claim |" in table
    assert "| claim |" in printed and "claims:" in printed
    # the table's numbers are those of the runs: recompute one from runs.csv
    from odin_fmu.identify import choose

    rows = choose.read_runs(out)
    c = _find(claims.evaluate(rows), "pct", 2, 3, "scis_total")
    assert f"{c.ours[0]:,.2f} ± {c.ours[1]:,.2f} (n=2)" in table
    assert "-49.78 %" in table


def test_every_row_of_the_claims_table_has_eight_cells():
    md = claims.markdown(claims.evaluate(_rows()))
    table = [line for line in md.splitlines() if line.startswith("| ")]
    for line in table:
        cells = line.replace("\\|", "").strip("|").split("|")
        assert len(cells) == 8, line
    assert "max \\|e\\|/rho < 1" in md
