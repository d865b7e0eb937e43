"""The identification's objective: log-ratio error against the paper's Table 1, funnel as constraint.

For one point, the proposed method (method 1) runs Case 1 on several seeds. The per-thruster
SCIS (8 values) and the SSCS are averaged over the seeds, and the objective is the root mean
square of `log(ours / paper)` over those 9 numbers (`log_ratio_error`): 0 is a perfect match,
0.1 is about 10 % off on average, in either direction alike. The funnel must hold on every
seed (`funnel_margin` < 1, the measured error inside `rho` after 1 s): `violation` is the worst
margin minus 1, feasible when <= 0; a run that fails counts as a violation of 1e3.
Optionally the reconstructed comparison methods R28 and R31 add a secondary term (their own
Table 1 log-ratio errors, times `reconstruction_weight`, default 0: they are reconstructions,
docs/controller.md).
"""

from __future__ import annotations

import math

import numpy as np

from .. import paper

METRICS = tuple(f"scis_T{i}" for i in range(1, 9)) + ("sscs",)
"""The 9 fitted numbers of one method's Table 1 row."""

FAILED_VIOLATION = 1e3
RATIO_FLOOR = 1e-6
"""A metric of 0 (a thruster that never leaves its dead zone) counts as 1e-6 of the paper's."""


def mean_metrics(rows: list[dict]) -> dict | None:
    """Per metric, the mean over the rows (seeds) of one method; None if any row failed."""
    if not rows or any(r.get("error") for r in rows):
        return None
    out = {m: float(np.mean([r[m] for r in rows])) for m in METRICS + ("scis_total",)}
    out["funnel_margin"] = float(max(r["funnel_margin"] for r in rows))
    out["funnel_margin_true"] = float(max(r.get("funnel_margin_true", math.nan) for r in rows))
    return out


def log_ratios(means: dict, case: int = 1, method: int = 1) -> dict:
    """`log(ours / paper)` per fitted metric."""
    return {m: math.log(max(means[m] / paper.value(case, method, m), RATIO_FLOOR)) for m in METRICS}


def log_ratio_error(means: dict, case: int = 1, method: int = 1) -> float:
    """Root mean square of the 9 log ratios (SCIS T1..T8 and SSCS) of one method."""
    lr = log_ratios(means, case, method)
    return math.sqrt(sum(v * v for v in lr.values()) / len(lr))


def evaluate(
    rows_by_method: dict[int, list[dict]], reconstruction_weight: float = 0.0, case: int = 1
) -> dict:
    """Objective, violation and the numbers behind them for one point.

    rows_by_method: method -> the sweep rows of its seeds (method 1 required; 2 and 3 only
    when `reconstruction_weight` > 0)."""
    m1 = mean_metrics(rows_by_method.get(1, []))
    if m1 is None:
        errors = [r.get("error") for r in rows_by_method.get(1, []) if r.get("error")]
        return dict(value=math.inf, violation=FAILED_VIOLATION, failed=True, error=(errors or ["no runs"])[0])
    value = log_ratio_error(m1, case, 1)
    out = dict(
        value=value,
        fit=value,
        violation=m1["funnel_margin"] - 1.0,
        failed=False,
        **{f"ours_{k}": v for k, v in m1.items()},
    )
    if reconstruction_weight > 0:
        for method in (2, 3):
            mm = mean_metrics(rows_by_method.get(method, []))
            if mm is None:
                out.update(
                    value=math.inf, violation=FAILED_VIOLATION, failed=True, error=f"method {method} failed"
                )
                return out
            e = log_ratio_error(mm, case, method)
            out[f"fit_method{method}"] = e
            out["value"] += reconstruction_weight * e
    return out
