"""The paper's Tables 1 and 2 as data (odin_fmu.paper)."""

import pytest

from odin_fmu import paper


def test_rows_sum_to_printed_totals():
    paper.check()


@pytest.mark.parametrize(
    "case, method, metric, expected",
    [
        (1, 1, "scis_total", 14621),
        (1, 1, "sscs", 6.41),
        (1, 1, "scis_T1", 2546),
        (1, 2, "scis_total", 95976),
        (1, 2, "scis_T1", 30522),
        (1, 2, "sscs", 12.92),
        (1, 3, "scis_total", 26871),
        (1, 3, "scis_T5", 1877),
        (1, 3, "sscs", 6.13),
        (2, 1, "scis_total", 26839),
        (2, 1, "scis_T7", 2794),
        (2, 1, "sscs", 7.05),
        (2, 2, "scis_total", 170434),
        (2, 2, "scis_T3", 38130),
        (2, 2, "sscs", 13.87),
        (2, 3, "scis_T7", 3848),
        (2, 3, "scis_total", 55025),
        (2, 3, "sscs", 7.15),
        (2, 3, "scis_T8", 3794),
    ],
)
def test_cells(case, method, metric, expected):
    assert paper.value(case, method, metric) == expected


def test_t7_correction_documented_and_consistent():
    (c,) = paper.CORRECTIONS
    assert (c["case"], c["method"], c["column"], c["printed"], c["used"]) == (2, 3, "T7", 38483, 3848)
    # the text's per-thruster reduction of the proposed method against [31] for T7: 27.39 %
    assert 1 - paper.value(2, 1, "scis_T7") / paper.value(2, 3, "scis_T7") == pytest.approx(0.2739, abs=5e-5)
    # with the printed value the row would not sum to its total
    r = paper.row(2, 3)
    assert sum(r.scis) - 3848 + 38483 != r.scis_total


def test_text_percentages_match_tables():
    # Case 1 text: total smoothness reduced by 84.77 % vs [28] and 45.59 % vs [31]
    assert 1 - paper.ratio(1, 1, 2, "scis_total") == pytest.approx(0.8477, abs=5e-5)
    assert 1 - paper.ratio(1, 1, 3, "scis_total") == pytest.approx(0.4559, abs=5e-5)
    # Case 2 text: 84.25 % vs [28], 51.22 % vs [31]
    assert 1 - paper.ratio(2, 1, 2, "scis_total") == pytest.approx(0.8425, abs=5e-5)
    assert 1 - paper.ratio(2, 1, 3, "scis_total") == pytest.approx(0.5122, abs=5e-5)


def test_no_paper_values_for_unfiltered():
    assert paper.row(1, 4) is None and paper.value(2, 4, "scis_total") is None
    assert paper.ratio(1, 4, 1, "sscs") is None


def test_every_text_figure_follows_from_the_tables_but_one():
    """The text's 40 percentages of Section 4.2 against the tables: all agree to rounding but
    Case 1's T5 against [28] (printed 71.17 %, Table 1 gives 73.17 %)."""
    off = []
    for case in (1, 2):
        for other in (2, 3):
            for metric in [f"scis_T{i}" for i in range(1, 9)] + ["scis_total", "sscs"]:
                if abs(paper.text_figure(case, other, metric) - paper.derived(case, other, metric)) > 0.005:
                    off.append((case, other, metric))
    assert off == [(1, 2, "scis_T5")]
    assert paper.derived(1, 2, "scis_T5") == pytest.approx(73.17, abs=5e-3)


def test_the_conclusions_sscs_average_does_not_follow_from_the_tables():
    mean = (paper.derived(1, 2, "sscs") + paper.derived(2, 2, "sscs")) / 2
    assert mean == pytest.approx(-49.78, abs=5e-3) and paper.CONCLUSION[("sscs", 2)] == -50.81
    for key, other in ((("scis_total", 2), 2), (("scis_total", 3), 3), (("sscs", 3), 3)):
        metric = key[0]
        assert (paper.derived(1, other, metric) + paper.derived(2, other, metric)) / 2 == pytest.approx(
            paper.CONCLUSION[key], abs=0.05
        )
