"""`odin-fmu gain-study`: the second command filter's gains r5, r6 over a grid
(odin_fmu.gain_study).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .. import gain_study as library
from .. import paths, sweep
from ..gain_study import PRINTED, R5, R6, RATIOS, cells, default_gains, heatmaps, make_runs, markdown, table
from ..master import CASES
from ..tables import write_csv


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `odin-fmu gain-study`."""
    ap.add_argument("--seeds", type=int, default=3, help="seeds 1..N (default 3)")
    ap.add_argument("--cases", type=int, nargs="+", default=[1, 2], choices=sorted(CASES))
    ap.add_argument("--r5", type=float, nargs="+", default=list(R5))
    ap.add_argument("--r6", type=float, nargs="+", default=list(R6))
    ap.add_argument(
        "--ratios",
        type=float,
        nargs="*",
        default=list(RATIOS),
        help="r5/sqrt(r6) of the second panel (none: no second panel)",
    )
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument(
        "--scheduler",
        default=None,
        help="address of a running Dask scheduler, or 'inline' (default: LocalCluster)",
    )
    ap.add_argument(
        "--workers", "--jobs", type=int, default=None, help="LocalCluster workers (default: CPUs)"
    )
    ap.add_argument("--out", type=Path, default=None, help="output directory (default results/gain_study)")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument(
        "--dist",
        type=Path,
        default=None,
        help="directory of the two FMUs (default: ODIN_DIST, else the checkout's dist/)",
    )
    ap.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs")
    return ap


def run(a: argparse.Namespace) -> int:
    """`odin-fmu gain-study` with parsed options."""
    t_start = time.perf_counter()
    if a.out is None:
        a.out = paths.results_dir() / "gain_study"
    if not a.no_build:
        paths.build_fmus(dist=a.dist)
    plant_fmu, ctrl_fmu = paths.require_fmus(a.dist)
    t0 = time.perf_counter()
    default = default_gains(ctrl_fmu)
    seeds = list(range(1, a.seeds + 1))
    points = cells(a.r5, a.r6, a.ratios, default)
    runs = make_runs(points, a.cases, seeds, a.stop, a.step)
    n_cells = len(points) * len(a.cases)
    print(
        f"gain study: {len(points)} cells x {len(a.cases)} cases x {len(seeds)} seeds = "
        f"{n_cells * len(seeds)} cell runs, {len(runs)} distinct, {a.stop:g} s each",
        file=sys.stderr,
    )
    a.out.mkdir(parents=True, exist_ok=True)
    info: dict = {}
    df = sweep.sweep(
        runs,
        a.scheduler,
        plant_fmu=plant_fmu,
        ctrl_fmu=ctrl_fmu,
        n_workers=a.workers,
        progress=not a.no_progress,
        out=a.out / "runs.csv",
        info=info,
    )
    rows = df.drop(columns=[c for c in ("result",) if c in df.columns]).to_dict("records")
    for r in rows:
        r["error"] = r["error"] if isinstance(r["error"], str) else ""
    tab = table(points, a.cases, rows)
    t_sweep = time.perf_counter() - t0
    write_csv(a.out / "gain_study.csv", tab)
    if not a.no_figures:
        for case in a.cases:
            heatmaps(tab, case, a.out / f"gain_case{case}.png", default)
    total = time.perf_counter() - t_start
    timing = dict(
        total_s=total,
        sweep_and_stats_s=t_sweep,
        n_runs=len(runs),
        n_cell_runs=n_cells * len(seeds),
        sweep={k: v for k, v in info.items() if k != "versions"},
    )
    (a.out / "summary.md").write_text(markdown(tab, a.cases, len(seeds), a.stop, timing, default))
    (a.out / "gain_study.json").write_text(
        json.dumps(
            dict(args={k: str(v) for k, v in vars(a).items()}, default=default, printed=PRINTED, **timing),
            indent=2,
            default=str,
        )
        + "\n"
    )
    print(
        f"gain study: {len(runs)} runs in {total:.1f} s in all (sweep {info['wall_s']:.1f} s, "
        f"{info['runs_per_s']:.2f} runs/s, {info['n_failed']} failed); wrote {a.out}"
    )
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=library.__doc__.split("\n\n")[0])
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
