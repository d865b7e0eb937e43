"""Screening: Morris elementary effects (SALib) of every factor on the objective and on the
numbers it fits, so that only the few factors the tables are sensitive to are identified.

Each factor is mapped to [0, 1] (`space.Factor.from_unit`: uniform, log-uniform, or the bins
of its readings); SALib's Morris design moves one factor at a time along `trajectories` paths
on a `levels`-level grid, and `SALib.analyze.morris` returns per factor and output `mu_star`
(mean |elementary effect|: the importance) and `sigma` (their spread: non-linearity or
interaction). Outputs: the objective (`value`), and as log ratios to the paper's Table 1 row:
SCIS total, SSCS, the horizontal thrusters' share of the SCIS (T1..T4 over all) and the
horizontal pattern (T1 + T3)/(T2 + T4), each over the seeds' mean. `feasibility` gives, per
reading of every choice factor, the share of the design's points that held the funnel on every
seed.
"""

from __future__ import annotations

import math

import numpy as np

from .. import paper
from . import space

CLIP = 5.0
"""Outputs are clipped to +-5 (a factor of 150) so that one degenerate point (a thruster that
never leaves its dead zone) cannot dominate the elementary effects."""
OUTPUTS = ("value", "log_scis_total", "log_sscs", "log_horizontal_share", "log_pattern")


def problem(factors=space.FACTOR_LIST) -> dict:
    return {
        "num_vars": len(factors),
        "names": [f.name for f in factors],
        "bounds": [[0.0, 1.0]] * len(factors),
    }


def outputs(res: dict) -> dict:
    """The screened outputs of one objective dict (NaN where the point failed), each a log
    ratio to the paper's Table 1 row of the proposed method (0: equal to the paper)."""
    if res.get("failed"):
        return {k: math.nan for k in OUTPUTS}
    t = [max(res[f"ours_scis_T{i}"], 1e-9) for i in range(1, 9)]
    p = paper.row(1, 1)
    total = max(res["ours_scis_total"], 1e-9)
    return _clip(
        value=res["fit"],
        log_scis_total=math.log(total / p.scis_total),
        log_sscs=math.log(max(res["ours_sscs"], 1e-9) / p.sscs),
        log_horizontal_share=math.log(sum(t[:4]) / total / (sum(p.scis[:4]) / p.scis_total)),
        log_pattern=math.log(
            (t[0] + t[2]) / (t[1] + t[3]) / ((p.scis[0] + p.scis[2]) / (p.scis[1] + p.scis[3]))
        ),
    )


def _clip(**values) -> dict:
    return {k: min(max(v, -CLIP), CLIP) for k, v in values.items()}


LEVELS = 6
"""Grid levels: six, so that every reading of a choice factor (at most six) is visited."""


def design(trajectories: int = 10, levels: int = LEVELS, seed: int = 1, factors=space.FACTOR_LIST):
    """The Morris sample in [0, 1]^k and the points (factor dicts) it stands for."""
    from SALib.sample import morris as morris_sample

    x = morris_sample.sample(problem(factors), trajectories, num_levels=levels, seed=seed)
    points = [{f.name: f.from_unit(v) for f, v in zip(factors, row)} for row in x]
    return x, points


def analyze(
    x: np.ndarray, results: list[dict], levels: int = LEVELS, factors=space.FACTOR_LIST
) -> list[dict]:
    """One row per factor: `mu_star_<output>`, `sigma_<output>` for every screened output.
    A failed point's outputs are replaced by the worst finite value of that output (so a
    factor that makes runs fail shows as important, not as missing)."""
    from SALib.analyze import morris as morris_analyze

    rows = [{"factor": f.name, "group": f.group, "range": f.describe()} for f in factors]
    ys = np.array([[outputs(r)[k] for k in OUTPUTS] for r in results], float)
    for j, name in enumerate(OUTPUTS):
        y = ys[:, j].copy()
        finite = np.isfinite(y)
        if not finite.any():
            continue
        y[~finite] = np.nanmax(y[finite])
        si = morris_analyze.analyze(problem(factors), x, y, num_levels=levels, print_to_console=False)
        for i, row in enumerate(rows):
            row[f"mu_star_{name}"] = float(si["mu_star"][i])
            row[f"sigma_{name}"] = float(si["sigma"][i])
    rows.sort(key=lambda r: -r.get("mu_star_value", 0.0))
    return rows


def feasibility(points: list[dict], results: list[dict], factors=space.FACTOR_LIST) -> dict:
    """choice factor -> {reading: share of its points that held the funnel on every seed}."""
    out = {}
    for f in factors:
        if f.kind != "choice":
            continue
        share = {}
        for c in f.choices:
            ok = [r["violation"] <= 0 for p, r in zip(points, results) if p[f.name] == c]
            share[str(c)] = sum(ok) / len(ok) if ok else math.nan
        out[f.name] = share
    return out


def markdown(rows: list[dict]) -> str:
    """The screening as a Markdown table, most important first (by mu* on the objective)."""
    head = "| factor | range | " + " | ".join(f"mu* {o}" for o in OUTPUTS) + " | sigma value |"
    lines = [head, "|---|---|" + "---:|" * (len(OUTPUTS) + 1)]
    for r in rows:
        cells = " | ".join(f"{r.get(f'mu_star_{o}', math.nan):.3f}" for o in OUTPUTS)
        lines.append(f"| `{r['factor']}` | {r['range']} | {cells} | {r.get('sigma_value', math.nan):.3f} |")
    return "\n".join(lines) + "\n"
