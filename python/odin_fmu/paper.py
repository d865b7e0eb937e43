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
    dict(table=2, case=2, method=3, row="[31]", column="T7", printed=38483, used=3848,
         reason="row total 55,025 and the text's 27.39 % T7 reduction (1 - 2794/3848) imply 3848"),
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
