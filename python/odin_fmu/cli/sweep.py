"""`odin-fmu sweep`: a Monte Carlo sweep (odin_fmu.sweep) of seeds x methods x cases x grids on
Dask, to Parquet or CSV.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from .. import paths
from .. import sweep as library
from ..master import CASES, CoSim
from ..sweep import make_runs, split_params, sweep


def _value(text: str):
    low = text.strip().lower()
    if low in ("true", "false"):
        return low == "true"
    try:
        return int(text) if text.strip().lstrip("-").isdigit() else float(text)
    except ValueError:
        raise SystemExit(f"{text!r}: not a number or true/false") from None


def _seeds(text: str) -> list[int]:
    """'100' -> 1..100; '5-20' -> 5..20; '1,4,9' -> those."""
    if "," in text:
        return [int(s) for s in text.split(",") if s.strip()]
    if "-" in text.strip()[1:]:
        a, b = text.split("-", 1)
        return list(range(int(a), int(b) + 1))
    return list(range(1, int(text) + 1))


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `odin-fmu sweep`."""
    ap.add_argument("--seeds", type=_seeds, default=_seeds("10"), help="N (1..N), A-B or a,b,c (default 10)")
    ap.add_argument("--cases", type=int, nargs="+", default=[1, 2], choices=sorted(CASES))
    ap.add_argument(
        "--methods",
        type=int,
        nargs="+",
        default=None,
        help="controller methods (default: every one the FMU accepts)",
    )
    ap.add_argument(
        "--grid",
        action="append",
        default=[],
        metavar="NAME=V1,V2,...",
        help="parameter grid (controller or plant, by name; ctrl./plant. prefix if both)",
    )
    ap.add_argument(
        "--set", action="append", default=[], metavar="NAME=VALUE", help="parameter fixed in every run"
    )
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument(
        "--scheduler",
        default=None,
        help="address of a running Dask scheduler, or 'inline' (default: LocalCluster)",
    )
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: CPUs)")
    ap.add_argument(
        "--out",
        type=Path,
        default=None,
        help="output table, .parquet or .csv (default results/sweep.parquet)",
    )
    ap.add_argument("--digest", action="store_true", help="add record_sha256 (bitwise checks)")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument(
        "--dist",
        type=Path,
        default=None,
        help="directory of the two FMUs (default: ODIN_DIST, else the checkout's dist/)",
    )
    ap.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs")
    ap.add_argument(
        "--store",
        type=Path,
        default=None,
        help="SQLite store of finished runs (default: --out with suffix .sqlite)",
    )
    ap.add_argument(
        "--no-resume",
        action="store_true",
        help="compute every run again (default: take the runs the store has)",
    )
    return ap


def run(a: argparse.Namespace) -> int:
    """`odin-fmu sweep` with parsed options."""
    if a.out is None:
        a.out = paths.results_dir() / "sweep.parquet"
    if a.out.suffix not in (".parquet", ".pq", ".csv"):
        raise SystemExit("--out must end in .parquet or .csv")
    if not a.no_build:
        paths.build_fmus(dist=a.dist)
    plant_fmu, ctrl_fmu = paths.require_fmus(a.dist)
    grid = {}
    for g in a.grid:
        name, _, vals = g.partition("=")
        if not vals:
            raise SystemExit(f"--grid {g}: not NAME=V1,V2,...")
        grid[name.strip()] = [_value(v) for v in vals.split(",") if v.strip()]
    fixed = {}
    for s in a.set:
        name, _, val = s.partition("=")
        if not val:
            raise SystemExit(f"--set {s}: not NAME=VALUE")
        fixed[name.strip()] = _value(val)
    with CoSim(plant_fmu, ctrl_fmu) as cs:
        have = cs.methods()
        g_ctrl, g_plant = split_params(grid, cs)
        f_ctrl, f_plant = split_params(fixed, cs)
    methods = sorted(have) if a.methods is None else [m for m in a.methods if m in have]
    missing = sorted(set(a.methods or []) - set(have))
    if missing:
        print(f"methods {missing} are not in the FMU (it has {have}); skipped", file=sys.stderr)
    if not methods:
        raise SystemExit("no method to run")
    runs = make_runs(
        seeds=a.seeds,
        methods=methods,
        cases=a.cases,
        grid=g_ctrl,
        plant_grid=g_plant,
        ctrl_params=f_ctrl,
        plant_params=f_plant,
        stop=a.stop,
        step=a.step,
    )
    n_points = math.prod(len(v) for v in grid.values()) if grid else 1
    print(
        f"{len(runs)} runs: {len(a.cases)} cases x {len(methods)} methods {methods} x "
        f"{n_points} grid points x {len(a.seeds)} seeds, {a.stop:g} s each",
        file=sys.stderr,
    )
    summary: dict = {}
    store = a.store or a.out.with_suffix(".sqlite")
    df = sweep(
        runs,
        a.scheduler,
        plant_fmu=plant_fmu,
        ctrl_fmu=ctrl_fmu,
        n_workers=a.workers,
        progress=not a.no_progress,
        digest=a.digest,
        out=a.out,
        info=summary,
        store=store,
        resume=not a.no_resume,
    )
    print(
        f"throughput {summary['runs_per_s']:.2f} runs/s ({summary['wall_s']:.1f} s for "
        f"{summary['n_computed']} runs computed, {summary['n_reused']} from {store}; "
        f"{summary['n_failed']} of {len(df)} failed); wrote {a.out} and "
        f"{a.out.with_suffix('.json')}"
    )
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=library.__doc__.split("\n\n")[0])
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
