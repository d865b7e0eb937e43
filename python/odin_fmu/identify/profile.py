"""Identifiability: the objective along each identified factor, the others at the best point.

For every factor, `points` values across its stated range (every reading of a choice) are run
with the other factors held at the optimum. A factor is determined by the tables where the
objective rises steeply away from the optimum; `interval` reports the part of the range
where it stays within `tolerance` of the best value (the whole range: not determined).
"""

from __future__ import annotations

import math

import numpy as np

from . import space


def grid(f: space.Factor, best, points: int = 7) -> list:
    """The values of a profile: the choices, or `points` evenly spaced (in log for "log")
    positions plus the best value."""
    if f.kind == "choice":
        return list(f.choices)
    vals = [f.from_unit(x) for x in np.linspace(0.0, 1.0, points)]
    return sorted(set(vals) | {best})


def profiles(evaluator, best: dict, points: int = 7) -> dict[str, list[tuple]]:
    """factor -> [(value, fit, violation)] for every factor of `best`, in one batch."""
    plan = [(name, v) for name in best for v in grid(space.FACTORS[name], best[name], points)]
    results = evaluator.evaluate([{**best, name: v} for name, v in plan])
    out: dict[str, list[tuple]] = {name: [] for name in best}
    for (name, v), r in zip(plan, results):
        out[name].append((v, r.get("fit", math.inf), r["violation"]))
    return out


def interval(rows: list[tuple], best_value: float, tolerance: float = 0.02) -> list:
    """The values whose fit is within `tolerance` of `best_value` (and feasible)."""
    return [v for v, fit, viol in rows if fit <= best_value + tolerance and viol <= 0]


def ranking(prof: dict) -> list[dict]:
    """Factors by their local effect: the spread (max - min) of the fit along each profile,
    over the points that held the funnel, largest first (a factor with no such point first)."""
    rows = []
    for name, pts in prof.items():
        fits = [fit for _, fit, viol in pts if viol <= 0 and math.isfinite(fit)]
        feasible = len(fits) / len(pts) if pts else 0.0
        spread = max(fits) - min(fits) if fits else math.inf
        at = min((p for p in pts if p[2] <= 0), key=lambda p: p[1], default=(None,))[0]
        rows.append(
            dict(
                factor=name,
                spread=spread,
                best_fit=min(fits) if fits else math.inf,
                best_at=at,
                feasible_share=feasible,
                range=space.FACTORS[name].describe(),
            )
        )
    rows.sort(key=lambda r: -r["spread"])
    return rows


def ranking_markdown(rows: list[dict]) -> str:
    lines = [
        "| factor | range | spread of the objective | best along the range (at) | share holding the funnel |",
        "|---|---|---:|---|---:|",
    ]
    for r in rows:
        lines.append(
            f"| `{r['factor']}` | {r['range']} | {r['spread']:.3f} | {r['best_fit']:.3f} "
            f"({_fmt(r['best_at'])}) | {r['feasible_share']:.2f} |"
        )
    return "\n".join(lines) + "\n"


def markdown(prof: dict, best: dict, best_value: float, tolerance: float = 0.02) -> str:
    lines = [
        "| factor | identified | range | fit along the range (value: objective) | within "
        f"+{tolerance} of the best |",
        "|---|---|---|---|---|",
    ]
    for name, rows in prof.items():
        f = space.FACTORS[name]
        along = ", ".join(
            f"{_fmt(v)}: {fit:.3f}" + ("" if viol <= 0 else " (funnel left)") for v, fit, viol in rows
        )
        ok = interval(rows, best_value, tolerance)
        if f.kind == "choice":
            within = "{" + ", ".join(str(v) for v in ok) + "}"
        else:
            within = f"[{_fmt(min(ok))}, {_fmt(max(ok))}]" if ok else "none"
        lines.append(f"| `{name}` | {_fmt(best[name])} | {f.describe()} | {along} | {within} |")
    return "\n".join(lines) + "\n"


def _fmt(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)
