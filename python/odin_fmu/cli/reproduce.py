"""`odin-fmu reproduce`: the paper's Tables 1, 2 and Figs. 3-8 (odin_fmu.reproduce) from the
command line; the options and what each writes are in `odin_fmu.reproduce`.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

from .. import claims, paths, presets
from .. import reproduce as library
from ..figures import fig_compare, fig_errors, fig_thrust
from ..master import METHODS, CoSim
from ..report import write_report
from ..reproduce import PRESETS, assignments, file_preset, preset_exits, run_all
from ..tables import aggregate, markdown, ratio_rows, summary_rows, write_csv


def _sha256(p):
    return hashlib.sha256(Path(p).read_bytes()).hexdigest()


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `odin-fmu reproduce`."""
    ap.add_argument("--seeds", type=int, default=None, help="seeds 1..N (default 20, --quick 3)")
    ap.add_argument("--quick", action="store_true", help="3 seeds")
    ap.add_argument("--cases", type=int, nargs="+", default=[1, 2], choices=[1, 2])
    ap.add_argument(
        "--methods",
        type=int,
        nargs="+",
        default=None,
        help="controller methods (default: every one the FMU implements)",
    )
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--fig-seed", type=int, default=1)
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument(
        "--jobs",
        type=int,
        default=min(4, os.cpu_count() or 1),
        help="LocalCluster worker processes (default: CPUs, at most 4)",
    )
    ap.add_argument(
        "--scheduler",
        default=None,
        help="address of a running Dask scheduler, or 'inline' (default: LocalCluster)",
    )
    ap.add_argument(
        "--preset",
        choices=sorted({*PRESETS, *presets.names()}),
        default=None,
        help="printed: the paper's r5 = 1, r6 = 10 for the proposed method; s1, "
        "identified, ...: presets/NAME.json for both FMUs (default --out results/NAME)",
    )
    ap.add_argument("--out", type=Path, default=None, help="output directory (default results/)")
    ap.add_argument(
        "--dist",
        type=Path,
        default=None,
        help="directory of the two FMUs (default: ODIN_DIST, else the checkout's dist/)",
    )
    ap.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs")
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="controller parameter for every run, after the case's (e.g. r5=10)",
    )
    ap.add_argument(
        "--plant-set",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="plant parameter for every run (e.g. current_enabled=false)",
    )
    ap.add_argument(
        "--no-resume",
        action="store_true",
        help="compute every run again (default: take the runs OUT/runs.sqlite has)",
    )
    return ap


def run(a: argparse.Namespace) -> int:
    """`odin-fmu reproduce` with parsed options."""
    user_ctrl, user_plant = assignments(a.set), assignments(a.plant_set)
    ctrl_set, plant_set = dict(user_ctrl), dict(user_plant)
    preset = PRESETS.get(a.preset) if a.preset else None
    if a.preset and preset is None:
        p_plant, p_ctrl, preset = file_preset(a.preset)
        plant_set, ctrl_set = {**p_plant, **user_plant}, {**p_ctrl, **user_ctrl}
    if a.out is None:
        a.out = paths.results_dir() / (preset["out"] if preset else "")
    n_seeds = a.seeds or (3 if a.quick else 20)
    seeds = list(range(1, n_seeds + 1))

    if not a.no_build:
        paths.build_fmus(dist=a.dist)
    plant_fmu, ctrl_fmu = paths.require_fmus(a.dist)
    wall0 = time.perf_counter()
    with CoSim(plant_fmu, ctrl_fmu) as cs:
        available = cs.methods()
    methods = a.methods or sorted(available)
    missing = [m for m in methods if m not in available]
    if missing:
        print(f"methods {missing} are not implemented by the FMU; skipped", file=sys.stderr)
        methods = [m for m in methods if m in available]

    method_params = {m: dict(preset["ctrl"]) for m in preset["methods"]} if preset else None
    if preset and preset["methods"] and not set(preset["methods"]) & set(methods):
        print(
            f"--preset {a.preset} changes methods {list(preset['methods'])} only, none of which runs",
            file=sys.stderr,
        )
    sweep_info: dict = {}
    # every finished run goes to OUT/runs.sqlite at once; a reproduction run again (after a
    # kill, or with more seeds) computes only the runs that are not there (docs/sweeps.md)
    a.out.mkdir(parents=True, exist_ok=True)
    rows, keep = run_all(
        a.cases,
        methods,
        seeds,
        a.stop,
        a.fig_seed,
        a.jobs,
        ctrl_set,
        plant_set,
        plant_fmu=plant_fmu,
        ctrl_fmu=ctrl_fmu,
        scheduler=a.scheduler,
        method_params=method_params,
        keep=not a.no_figures,
        info=sweep_info,
        store=a.out / "runs.sqlite",
        resume=not getattr(a, "no_resume", False),
        context={"preset": a.preset},
    )
    for r in rows:
        if r["error"]:
            print(f"case {r['case']} method {r['method']} seed {r['seed']}: {r['error']}", file=sys.stderr)
    stats, ratios = aggregate(rows)

    a.out.mkdir(parents=True, exist_ok=True)
    write_csv(a.out / "runs.csv", rows, ("case", "method", "seed", "wall_s", "error"))
    write_csv(
        a.out / "summary.csv",
        summary_rows(stats),
        ("case", "method", "method_name", "metric", "n", "mean", "ci95", "paper"),
    )
    write_csv(
        a.out / "ratios.csv", ratio_rows(ratios), ("case", "ratio", "metric", "n", "mean", "ci95", "paper")
    )
    note = "; ".join(
        f"{what} overrides in every run: " + ", ".join(f"{k} = {v}" for k, v in d.items())
        for what, d in (("Controller", user_ctrl), ("Plant", user_plant))
        if d
    )
    if preset:
        note = " ".join(
            filter(None, [preset["note"], preset_exits(stats, preset, a.cases), note + "." if note else ""])
        )
    (a.out / "tables.md").write_text(
        markdown(stats, ratios, methods, a.cases, n_seeds, a.stop, note)
        + "\n"
        + claims.write(a.out, rows, a.cases)
    )
    if not a.no_figures:
        for (case, m), res in sorted(keep.items()):
            fig_errors(res, a.out / f"fig_case{case}_{METHODS.get(m, m)}_errors.png")
            fig_thrust(res, a.out / f"fig_case{case}_{METHODS.get(m, m)}_thrust.png")
        fig_compare(keep, stats, a.cases, methods, a.out / "fig_compare.png")
    import fmpy

    info = dict(
        args={k: str(v) for k, v in vars(a).items()},
        seeds=seeds,
        methods=methods,
        available_methods=available,
        wall_s=time.perf_counter() - wall0,
        mean_run_wall_s=float(np.mean([r["wall_s"] for r in rows])) if rows else None,
        failed_runs=sum(1 for r in rows if r["error"]),
        preset=a.preset,
        preset_params=({METHODS.get(m, m): p for m, p in method_params.items()} if method_params else None),
        sweep={k: v for k, v in sweep_info.items() if k not in ("versions",)},
        fmus={p.name: _sha256(p) for p in (plant_fmu, ctrl_fmu)},
        python=sys.version.split()[0],
        numpy=np.__version__,
        fmpy=fmpy.__version__,
        machine=f"{platform.platform()}, {os.cpu_count()} CPUs",
    )
    (a.out / "run_info.json").write_text(json.dumps(info, indent=2, default=str))
    write_report(a.out)  # report.html beside tables.md, from the folder's .md, figures, run_info
    print(f"wrote {a.out} ({len(rows)} runs, {info['wall_s']:.1f} s)")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=library.__doc__.split("\n\n")[0])
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
