"""A two-objective study, Case 1 only: the fit of the proposed method alone against the fit of
all three methods jointly to Table 1, over open factors only, with the ordering claims and the
funnel as constraints.

    python -m odin_fmu.cli.pareto --base identified --factors noise_channels \\
        noise_sample_time current_sample_time current_mu observer_l --trials 120 --seeds 5

Objectives (both minimised): `proposed`, the RMS of log(ours / paper) over the proposed
method's 9 numbers of Table 1 (SCIS T1..T8, SSCS); `joint`, the same over the 27 numbers of the
three methods (24 SCIS, 3 SSCS). Constraint: every Case 1 ordering claim holds over the seeds
(`odin_fmu.claims.ordering_holds`: total SCIS below R28's and R31's, SSCS below R28's, funnel
kept by every method on every seed). Factors must be open settings or ours
(`settings.refuse_stated`). The other factors stay at the base preset's values. Optuna's TPE
sampler (multi-objective, with the constraint), batches evaluated on the Dask sweep, SQLite
storage (a killed study resumes). Writes `pareto.json`, `pareto.md` and `pareto.png` into
`--out` (default results/identify/pareto). Case 2 is never run here.
"""

from __future__ import annotations

import math
from pathlib import Path

from .. import claims
from . import evaluate, objective, settings, space, study


class JointEvaluator(evaluate.Evaluator):
    """Runs methods 1, 2, 3 per point on top of a base preset's parameters; returns per point
    the two fits, the ordering verdict and the numbers behind them."""

    def __init__(self, base_plant: dict, base_ctrl: dict, **kw):
        super().__init__(reconstruction_weight=1.0, **kw)
        self.base_plant, self.base_ctrl = dict(base_plant), dict(base_ctrl)

    def params(self, point: dict) -> tuple[dict, dict]:
        plant, ctrl = super().params(point)
        plant, ctrl = {**self.base_plant, **plant}, {**self.base_ctrl, **ctrl}
        bad = settings.preset_violations(plant, ctrl)
        if bad:
            raise ValueError("; ".join(bad))
        return plant, ctrl

    def evaluate(self, points: list[dict]) -> list[dict]:
        grouped = self.rows_by_point(points)
        return [score(g, self.case) for g in grouped]


def score(rows: list[dict], case: int = 1) -> dict:
    """Both fits and the ordering verdict of one point's rows (methods 1, 2, 3 x seeds)."""
    by = {m: [r for r in rows if r["method"] == m] for m in (1, 2, 3)}
    fits, out = {}, {}
    for m, rs in by.items():
        mm = objective.mean_metrics(rs)
        if mm is None:
            return dict(proposed=math.inf, joint=math.inf, ordering=False, failed=True)
        fits[m] = objective.log_ratio_error(mm, case, m)
        out[f"scis_total_{m}"], out[f"sscs_{m}"] = mm["scis_total"], mm["sscs"]
        out[f"pattern_{m}"] = (mm["scis_T1"] + mm["scis_T3"]) / (mm["scis_T2"] + mm["scis_T4"])
    cs = claims.evaluate([{**r, "error": r.get("error") or ""} for r in rows], cases=(case,))
    return dict(
        proposed=fits[1],
        joint=math.sqrt(sum(v * v for v in fits.values()) / 3),
        fit_r28=fits[2],
        fit_r31=fits[3],
        ordering=claims.ordering_holds(cs),
        failed=False,
        **out,
    )


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the non-dominated points (both coordinates minimised)."""
    front = []
    for i, (a, b) in enumerate(points):
        if not any((c <= a and d <= b) and (c < a or d < b) for j, (c, d) in enumerate(points) if j != i):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def run_study(storage, name, factors, evaluator, n_trials, batch, seed=1, enqueue=()):
    import optuna
    from optuna.trial import TrialState

    # The constraint (the ordering claims hold: <= 0, feasible) is set on each trial before it
    # is told (`Trial.set_constraint`), which TPE reads from the trial; the sampler's
    # `constraints_func` that did the same after the trial is deprecated since Optuna 5.0.
    sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True, n_startup_trials=16)
    st = optuna.create_study(
        storage=storage,
        study_name=name,
        directions=["minimize", "minimize"],
        sampler=sampler,
        load_if_exists=True,
    )
    have = st.user_attrs.get(study.SEARCH_ATTR)
    if have is None:
        st.set_user_attr(study.SEARCH_ATTR, list(factors))
        for p in enqueue:
            space.check(p)
            st.enqueue_trial(p)
    elif list(have) != list(factors):
        raise SystemExit(f"study {name!r} searches {have}, not {factors}")
    study.recover(st, n_trials)
    fs = [space.FACTORS[n] for n in factors]
    done = study.n_complete(st)
    while done < n_trials:
        trials = [st.ask() for _ in range(min(batch, n_trials - done))]
        pts = [{f.name: study._suggest(t, f) for f in fs} for t in trials]
        for t, res in zip(trials, evaluator.evaluate(pts)):
            for k, v in res.items():
                if isinstance(v, (int, float, str, bool)):
                    t.set_user_attr(k, v)
            t.set_constraint("ordering", 0.0 if res.get("ordering") else 1.0)
            vals = [res["proposed"], res["joint"]]
            st.tell(t, [v if math.isfinite(v) else 1e3 for v in vals])
        done = len(st.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)))
    return st


def figure(trials: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [t for t in trials if t["ordering"]]
    bad = [t for t in trials if not t["ordering"]]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    if bad:
        ax.scatter(
            [t["proposed"] for t in bad],
            [t["joint"] for t in bad],
            s=10,
            c="0.75",
            label="an ordering claim fails",
        )
    if ok:
        ax.scatter(
            [t["proposed"] for t in ok], [t["joint"] for t in ok], s=14, c="C0", label="ordering claims hold"
        )
        front = [ok[i] for i in pareto_front([(t["proposed"], t["joint"]) for t in ok])]
        ax.plot([t["proposed"] for t in front], [t["joint"] for t in front], "C3o-", label="Pareto front")
    ax.set_xlabel("fit of the proposed method (RMS log ratio, 9 numbers)")
    ax.set_ylabel("joint fit of all three methods (RMS log ratio, 27 numbers)")
    ax.set_title("Case 1 against Table 1 (Case 2 held out)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
