"""The paper's Tables 1 and 2 as data (per-thruster SCIS, total SCIS, SSCS).

Source: the paper, doi 10.3390/jmse11112119 (J. Mar. Sci. Eng. 2023, 11, 2119), Section 4.2,
Table 1 (Case 1) and Table 2 (Case 2). Rows "This paper", "[28]", "[31]" map to the
controller's `method` 1 (proposed), 2 (R28) and 3 (R31); the unfiltered ablation (method 4)
has no paper values.

    from odin_fmu import paper
    paper.row(2, 3).scis          # (15216, 4871, 14742, 4877, 3761, 3916, 3848, 3794)
    paper.row(2, 3).scis_total    # 55025
    paper.row(1, 1).sscs          # 6.41 (1e7 N^2)
    paper.ratio(1, 2, 1, "scis_total")   # 95976 / 14621 = 6.56
    paper.value(1, 1, "scis_T3")  # 2695, by the metric names of metrics.summarize

Correction: Table 2 prints 38,483 as T7 of ref. [31]. The row total 55,025 and the text's
"27.39 %" reduction of T7 for the proposed method against [31] (1 - 2794/3848 = 27.39 %)
both imply 3848, a stray digit; `TABLES` holds 3848 and `CORRECTIONS` records the change.
Every row of both tables then sums to its printed total (checked by `check()` and by the
tests).
"""

from __future__ import annotations

from dataclasses import dataclass

THRUSTERS = tuple(f"T{i}" for i in range(1, 9))
ROW_LABEL = {1: "This paper", 2: "[28]", 3: "[31]"}


@dataclass(frozen=True)
class Row:
    """One row of Table 1 or 2: SCIS of T1..T8 (N), total SCIS (N), SSCS (1e7 N^2)."""

    scis: tuple[int, ...]
    scis_total: int
    sscs: float


TABLES: dict[int, dict[int, Row]] = {
    1: {  # Table 1, Case 1
        1: Row((2546, 1244, 2695, 1466, 1932, 1546, 1414, 1778), 14621, 6.41),
        2: Row((30522, 7107, 18611, 5532, 7202, 9463, 9319, 8220), 95976, 12.92),
        3: Row((6737, 2887, 6680, 2932, 1877, 1918, 1938, 1902), 26871, 6.13),
    },
    2: {  # Table 2, Case 2
        1: Row((5089, 2305, 5261, 2301, 3140, 2937, 2794, 3012), 26839, 7.05),
        2: Row((50970, 6857, 38130, 9365, 12694, 21701, 19615, 11102), 170434, 13.87),
        3: Row((15216, 4871, 14742, 4877, 3761, 3916, 3848, 3794), 55025, 7.15),  # T7 corrected
    },
}

CORRECTIONS = [
    dict(
        table=2,
        case=2,
        method=3,
        row="[31]",
        column="T7",
        printed=38483,
        used=3848,
        reason="row total 55,025 and the text's 27.39 % T7 reduction (1 - 2794/3848) imply 3848",
    ),
]


def row(case: int, method: int) -> Row | None:
    """The paper's row for a case and controller method, None if the paper has none."""
    return TABLES.get(case, {}).get(method)


def value(case: int, method: int, metric: str) -> float | None:
    """A cell by metric name: `scis_T1`..`scis_T8`, `scis_total`, `sscs`; None if absent."""
    r = row(case, method)
    if r is None:
        return None
    if metric == "scis_total":
        return r.scis_total
    if metric == "sscs":
        return r.sscs
    if metric.startswith("scis_T"):
        return r.scis[int(metric[6:]) - 1]
    return None


def ratio(case: int, num: int, den: int, metric: str) -> float | None:
    """The paper's ratio metric(num) / metric(den), None if either is absent."""
    a, b = value(case, num, metric), value(case, den, metric)
    return None if a is None or b is None else a / b


def check() -> None:
    """Assert that every row's thrusters sum to its printed total."""
    for case, rows in TABLES.items():
        for method, r in rows.items():
            assert sum(r.scis) == r.scis_total, (case, method, sum(r.scis), r.scis_total)


# ------------------------------------------------------------------ the text's figures
# Percentages printed in the text (Section 4.2 (1) for Case 1, 4.2 (2) for Case 2, Section 5
# for the averages), as printed, so that they can be checked against the tables above (see
# `derived` and odin_fmu.claims). Convention: an SCIS figure is the proposed method's
# reduction against the other method, 100 (1 - ours/theirs); an SSCS figure is its change,
# 100 (ours/theirs - 1) (the text's "decreased by 50.39 %" is -50.39, "increased by 4.57 %"
# is +4.57).
TEXT_SCIS: dict[tuple[int, int], tuple[float, ...]] = {
    (1, 2): (91.66, 82.50, 85.52, 73.50, 71.17, 83.66, 84.83, 78.37),
    (1, 3): (62.21, 56.91, 59.66, 50.00, -2.93, 19.40, 27.04, 6.52),
    # Case 2 against [28]: the text lists nine figures for eight thrusters; the ninth,
    # 49.17 %, is the SSCS change repeated (`TEXT_EXTRA`)
    (2, 2): (90.02, 66.38, 86.20, 75.43, 75.26, 86.47, 85.76, 72.87),
    (2, 3): (66.55, 52.68, 64.31, 52.82, 16.51, 25.00, 27.39, 20.61),
}
TEXT_SCIS_TOTAL = {(1, 2): 84.77, (1, 3): 45.59, (2, 2): 84.25, (2, 3): 51.22}
TEXT_SSCS = {(1, 2): -50.39, (1, 3): 4.57, (2, 2): -49.17, (2, 3): -1.40}
TEXT_EXTRA = {(2, 2): 49.17}
"""A ninth figure in a list of eight thrusters (Section 4.2 (2), against [28])."""
CONCLUSION = {("scis_total", 2): 84.50, ("scis_total", 3): 48.40, ("sscs", 2): -50.81, ("sscs", 3): 1.59}
"""Section 5: the averages over the two cases (SCIS reduction, SSCS change) against [28] and
[31]. The text attributes both SCIS averages to [28]; the second (48.40 %) is the average of
the reductions against [31] (45.59 %, 51.22 %)."""


def reduction(ours: float, theirs: float) -> float:
    """100 (1 - ours/theirs): how much smoother (SCIS) ours is, in percent."""
    return 100.0 * (1.0 - ours / theirs)


def change(ours: float, theirs: float) -> float:
    """100 (ours/theirs - 1): ours against theirs, in percent (SSCS)."""
    return 100.0 * (ours / theirs - 1.0)


def derived(case: int, other: int, metric: str) -> float:
    """The text's figure computed from Table `case`: the SCIS reduction (`scis_T1`..`scis_T8`,
    `scis_total`) or the SSCS change (`sscs`) of the proposed method against method `other`."""
    a, b = value(case, 1, metric), value(case, other, metric)
    return change(a, b) if metric == "sscs" else reduction(a, b)


def text_figure(case: int, other: int, metric: str) -> float | None:
    """The figure the text prints for `derived(case, other, metric)`."""
    if metric == "sscs":
        return TEXT_SSCS.get((case, other))
    if metric == "scis_total":
        return TEXT_SCIS_TOTAL.get((case, other))
    return TEXT_SCIS[(case, other)][int(metric[6:]) - 1]


def printed_t7_reduction() -> float:
    """The T7 reduction against [31] in Case 2 with Table 2's printed 38,483 (the text: 27.39)."""
    return reduction(value(2, 1, "scis_T7"), CORRECTIONS[0]["printed"])
