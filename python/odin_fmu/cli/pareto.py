"""`python -m odin_fmu.cli.pareto`: the two-objective study of `odin_fmu.identify.pareto` (Case 1
only; what it fits, its constraint and what it writes are there).

    python -m odin_fmu.cli.pareto --base identified --factors noise_channels \\
        noise_sample_time current_sample_time current_mu observer_l --trials 120 --seeds 5
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from .. import paths, presets
from ..identify import pareto, settings, space
from ..identify.pareto import JointEvaluator, figure, pareto_front, run_study


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=pareto.__doc__.split("\n\n")[0])
    ap.add_argument("--base", default="identified", help="preset whose values the factors start from")
    ap.add_argument("--factors", nargs="+", required=True)
    ap.add_argument("--trials", type=int, default=120)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--batch", type=int, default=8)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--scheduler", default=None)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--study", default="pareto")
    ap.add_argument("--dist", type=Path, default=None)
    ap.add_argument(
        "--enqueue",
        type=Path,
        default=None,
        help="JSON list of factor points to evaluate first (a fresh study only)",
    )
    a = ap.parse_args(argv)
    settings.refuse_stated(a.factors)
    unknown = [f for f in a.factors if f not in space.FACTORS]
    if unknown:
        raise SystemExit(f"unknown factors {unknown}; factors: {', '.join(space.FACTORS)}")
    out = a.out or paths.results_dir() / "identify" / "pareto"
    out.mkdir(parents=True, exist_ok=True)
    base = presets.load(a.base)
    storage = f"sqlite:///{(out / 'study.db').resolve()}"
    t0 = time.perf_counter()
    with JointEvaluator(
        base.plant,
        base.ctrl,
        seeds=tuple(range(1, a.seeds + 1)),
        stop=a.stop,
        scheduler=a.scheduler,
        n_workers=a.workers,
        dist=a.dist,
    ) as ev:
        first = json.loads(a.enqueue.read_text()) if a.enqueue else []
        st = run_study(storage, a.study, a.factors, ev, a.trials, a.batch, enqueue=first)
        runs = ev.runs_done
    wall = time.perf_counter() - t0
    from optuna.trial import TrialState

    trials = [
        dict(
            number=t.number,
            params=t.params,
            **{
                k: t.user_attrs.get(k)
                for k in (
                    "proposed",
                    "joint",
                    "fit_r28",
                    "fit_r31",
                    "ordering",
                    "scis_total_1",
                    "scis_total_2",
                    "scis_total_3",
                    "sscs_1",
                    "sscs_2",
                    "sscs_3",
                    "pattern_1",
                )
            },
        )
        for t in st.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    ]
    trials = [t for t in trials if t["proposed"] is not None]
    ok = [t for t in trials if t["ordering"]]
    front = [ok[i] for i in pareto_front([(t["proposed"], t["joint"]) for t in ok])]
    (out / "pareto.json").write_text(
        json.dumps(
            dict(
                base=a.base,
                factors=a.factors,
                seeds=a.seeds,
                trials=len(trials),
                runs_this_call=runs,
                wall_s_this_call=wall,
                front=front,
                all=trials,
            ),
            indent=2,
            default=str,
        )
        + "\n"
    )
    L = [
        f"Base preset `{a.base}`; factors {', '.join(a.factors)}; {len(trials)} trials of "
        f"{a.seeds} seeds x 3 methods (Case 1); {runs} runs in {wall:.0f} s this call; "
        f"{len(ok)} trials keep every ordering claim.",
        "",
        "| trial | proposed fit | joint fit | R28 fit | R31 fit | proposed SCIS | R28/proposed | "
        "R31/proposed | (T1+T3)/(T2+T4) | parameters |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for t in front:
        p1 = t["scis_total_1"]
        L.append(
            f"| {t['number']} | {t['proposed']:.3f} | {t['joint']:.3f} | {t['fit_r28']:.3f} | "
            f"{t['fit_r31']:.3f} | {p1:,.0f} | {t['scis_total_2'] / p1:.2f} | "
            f"{t['scis_total_3'] / p1:.2f} | {t['pattern_1']:.2f} | "
            + ", ".join(
                f"{k} = {v:.4g}" if isinstance(v, float) else f"{k} = {v}" for k, v in t["params"].items()
            )
            + " |"
        )
    (out / "pareto.md").write_text("\n".join(L) + "\n")
    figure(trials, out / "pareto.png")
    print("\n".join(L))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
