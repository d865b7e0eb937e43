"""Reproduce the paper's Tables 1, 2 and Figs. 3-8 with the two FMUs.

    odin-fmu reproduce                # both cases, every method the FMU has, 20 seeds
    odin-fmu reproduce --quick        # 3 seeds (for tests and a first look)
    odin-fmu reproduce --seeds 5 --cases 2 --methods 1 3 --out results/small --jobs 1

The paper is doi 10.3390/jmse11112119: Section 4.1 gives the two cases, Section 4.2 Tables 1
and 2 (SCIS per thruster, total, SSCS) and Figs. 3-8.

It builds the FMUs first if `dist/` is missing or older than the Rust sources
(`cargo run -p fmu-build`; `--no-build` skips that), runs Case 1 and Case 2 for every
controller method the FMU implements (probed, see `odin_fmu.master.CoSim.methods`) and seeds
1..N (the seed sets the plant's measurement noise and current), and writes to `--out`
(default `results/` of the checkout, else of the current directory):

- `tables.md`: per case, SCIS per thruster, total and SSCS (mean +- 95 % CI over seeds) with
  the paper's row beside each method; the ratios between methods (per seed, then averaged)
  beside the paper's ratios; funnel margin, share of time in the allowed band, mean |e| over
  the last 40 s. The paper's Table 2 T7 entry for [31] is used as corrected (38,483 -> 3848,
  see `odin_fmu.paper`). The tables are made by `odin_fmu.tables`, the figures by
  `odin_fmu.figures`.
- `summary.csv` (case, method, metric, n, mean, ci95, paper), `ratios.csv`, `runs.csv` (one
  row per run and every metric of `metrics.summarize`), `run_info.json` (versions, timings).
- figures from the run with `--fig-seed` (default 1), like the paper's Figs. 3-8:
  `fig_case{c}_{method}_errors.png` (six errors with +-rho and +-theta_t rho),
  `fig_case{c}_{method}_thrust.png` (u_s of T1..T8 with the 150 N / -100 N saturation lines),
  and `fig_compare.png` (all methods on one figure per case).

The runs go through `odin_fmu.sweep.sweep`: a Dask `LocalCluster` of `--jobs`
worker processes (default: the number of CPUs, at most 4), each keeping one reused CoSim;
`--scheduler tcp://host:port` uses a running Dask cluster instead (its workers need the FMU
paths), `--scheduler inline` runs in this process without Dask. Only the `--fig-seed` runs
ship their records back (for the figures).
`--set r5=10 --set r6=100` overrides controller parameters in every run (after the case's),
`--plant-set current_enabled=false` plant ones. `--preset printed` gives the proposed method
(only) the paper's printed second-filter gains `r5 = 1`, `r6 = 10` instead of the defaults
`r5 = 58.09`, `r6 = 10` (README, "The controller: deviations from the
printed paper"): the error then leaves the funnel on every seed, which the funnel table
shows; its output goes to `results/printed/` unless `--out` is given (`--set` still wins).
A run that fails (an FMU returns fmi2Error, e.g. non-finite controller states) is reported in
the tables as failed, with its time; its record up to the failure still gives the figures.
`--dist DIR` (or `ODIN_DIST=DIR`) takes the FMUs from DIR (see `odin_fmu.paths`).
Each finished run is written at once to `runs.sqlite` in the output directory (the sweep's
store, `odin_fmu.store`, keyed by the run, the preset, both FMUs' SHA-256 and the code, with
the `--fig-seed` runs' records); run again, a reproduction computes only the runs that store
lacks, so one killed half-way resumes where it stopped (`--no-resume`: all again;
docs/sweeps.md). `run_info.json` says how many runs came from the store (`sweep.n_reused`).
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

from . import claims, paths, presets, sweep
from .identify import settings
from .figures import fig_compare, fig_errors, fig_thrust
from .master import CASES, METHODS, CoSim
from .report import write_report
from .tables import LABEL, aggregate, markdown, ratio_rows, summary_rows, write_csv

__all__ = [
    "PRESETS",
    "add_arguments",
    "aggregate",
    "main",
    "make_runs",
    "markdown",
    "reproduce",
    "run_all",
    "to_row",
    "write_csv",
]


# ------------------------------------------------------------------ running
PRESETS = {
    "printed": dict(
        methods=(1,),
        ctrl={"r5": 1.0, "r6": 10.0},
        out="printed",
        note="Preset `printed`: the proposed method runs with the paper's printed "
        "second-filter gains r5 = 1, r6 = 10 (this repository's defaults: "
        'r5 = 58.09, r6 = 10; README, "The controller: '
        'deviations from the printed paper"); the other methods are unchanged.',
    ),
}
"""Named controller-parameter sets for some methods (`--preset NAME`), applied before `--set`.
Any other `--preset NAME` is a file preset (`odin_fmu.presets`, `presets/NAME.json`): its plant
and controller values apply to every run (before `--plant-set` / `--set`), and the case's gains
still apply on top where the paper states them (a file preset may not set those; one it may set,
`adapt_omega`, applies to both cases over the case's value)."""


def stated_case_keys() -> set[str]:
    """The case keys (`CASES`) the paper states (`identify.settings.stated_setting`): the
    performance function's and the gains. A file preset may not set these; `adapt_omega`, ours
    (R28's constant), it may."""
    return {k for c in CASES.values() for k in c if settings.stated_setting(k) is not None}


def file_preset(name: str) -> tuple[dict, dict, dict]:
    """(plant values, controller values, preset entry) of the file preset `name`. A preset may
    set a case key that is ours or open (`adapt_omega`), not a stated one (`stated_case_keys`);
    its value then applies to both cases, over the case's own (the `identified` preset's
    `adapt_omega` is one value for Cases 1 and 2)."""
    p = presets.load(name)
    clash = sorted(set(p.ctrl) & stated_case_keys())
    if clash:
        raise SystemExit(
            f"preset {name} sets {clash}, which the paper states per case; remove them from the preset"
        )
    listed = lambda d: (  # noqa: E731
        ", ".join(f"{k} = {v:.6g}" if isinstance(v, float) else f"{k} = {v}" for k, v in d.items()) or "none"
    )
    note = (
        f"Preset `{name}` (presets/{name}.json) in every run; plant: {listed(p.plant)}; "
        f"controller: {listed(p.ctrl)}."
    )
    return p.plant, p.ctrl, dict(methods=(), ctrl={}, out=name, note=note)


ROW_KEYS = ("case", "method", "seed", "wall_s", "error")
"""The leading columns of a reproduce row (then every metric; `failed_at` for a failed run)."""


def preset_exits(stats, preset, cases) -> str:
    """One sentence: per case and preset method, how many seeds left the funnel, when first."""
    parts = []
    for case in cases:
        for m in preset["methods"]:
            st = stats.get((case, m))
            if not st or "first_exit" not in st:
                continue
            mean, _, n_out = st["first_exit"]
            n = st["runs_failed"][2]
            nf = int(st["runs_failed"][0])
            when = f", first exit at {mean:.2f} s on average" if n_out else ""
            fail = f", {nf} failed (first at {st['failed_at'][0]:.2f} s)" if nf else ""
            parts.append(
                f"Case {case} {LABEL.get(m, m)}: {n_out} of {n - nf} completed runs "
                f"left the funnel{when}, worst margin {st['funnel_margin_max'][0]:,.3g}{fail}"
            )
    return "; ".join(parts) + "." if parts else ""


def make_runs(cases, methods, seeds, stop, fig_seed=None, ctrl_set=None, plant_set=None, method_params=None):
    """The sweep's run dicts, case x method x seed (seeds innermost). `method_params`: method ->
    controller overrides for that method only (a preset), applied before `ctrl_set`. The
    `fig_seed` runs are `keep=True` (their records come back)."""
    runs = []
    for c in cases:
        for m in methods:
            cp = {**(method_params or {}).get(m, {}), **(ctrl_set or {})}
            runs += sweep.make_runs(
                seeds=seeds,
                methods=[m],
                cases=[c],
                ctrl_params=cp,
                plant_params=dict(plant_set or {}),
                stop=stop,
            )
    for r in runs:
        if fig_seed is not None and r["seed"] == fig_seed:
            r["keep"] = True
    return runs


def to_row(flat: dict, exclude=()) -> dict:
    """A sweep row as the row `aggregate` and runs.csv take: case, method, seed, wall_s,
    error, then every metric (a completed run) or `failed_at` (a failed one). Dropped: the
    sweep's bookkeeping (run_index, start/stop/step, method_name, cpu_s, worker, ...), the
    parameter columns (`exclude`) and the Result."""
    row = {k: flat[k] for k in ROW_KEYS}
    drop = set(sweep.RESERVED) | {"method_name", "keep"} | set(exclude)
    if flat["error"]:
        row["failed_at"] = flat["failed_at"]
    else:
        row.update((k, v) for k, v in flat.items() if k not in drop and k not in row)
    return row


def run_all(
    cases,
    methods,
    seeds,
    stop,
    fig_seed,
    jobs,
    ctrl_set=None,
    plant_set=None,
    plant_fmu=None,
    ctrl_fmu=None,
    scheduler=None,
    method_params=None,
    keep=True,
    info=None,
    store=None,
    resume=True,
    context=None,
):
    """All runs on the sweep (`scheduler`: None = a LocalCluster of `jobs` workers, an address,
    a Client or "inline"); returns (rows sorted by case, method, seed, {(case, method): Result
    of fig_seed}); `keep=False` ships no records back. `info` gets the sweep's summary.
    `store`, `resume`, `context`: as in `odin_fmu.sweep.sweep` (each finished run is stored;
    the runs the store has are not computed again)."""
    runs = make_runs(
        cases, methods, seeds, stop, fig_seed if keep else None, ctrl_set, plant_set, method_params
    )
    params = set()
    for r in runs:
        params |= {
            *r["ctrl_params"],
            *(f"ctrl.{k}" for k in r["ctrl_params"]),
            *(f"plant.{k}" for k in r["plant_params"]),
        }
    flat = sweep.sweep(
        runs,
        scheduler,
        plant_fmu=plant_fmu,
        ctrl_fmu=ctrl_fmu,
        n_workers=max(1, jobs),
        frame=False,
        info=info,
        store=store,
        resume=resume,
        context=context,
    )
    rows, kept = [], {}
    for f in flat:
        rows.append(to_row(f, params))
        if f.get("result") is not None:
            kept[(f["case"], f["method"])] = f["result"]
    rows.sort(key=lambda r: (r["case"], r["method"], r["seed"]))
    return rows, kept


# ------------------------------------------------------------------ main
def _sha256(p):
    return hashlib.sha256(Path(p).read_bytes()).hexdigest()


def _assignments(items):
    """`["r5=10", "fault_enabled=false"]` -> `{"r5": 10.0, "fault_enabled": False}`."""
    out = {}
    for it in items:
        name, _, text = it.partition("=")
        low = text.strip().lower()
        if low in ("true", "false"):
            out[name.strip()] = low == "true"
        else:
            try:
                out[name.strip()] = int(text) if text.strip().lstrip("-").isdigit() else float(text)
            except ValueError:
                raise SystemExit(f"--set {it}: not NAME=number or NAME=true/false") from None
    return out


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


def reproduce(a: argparse.Namespace) -> int:
    """`odin-fmu reproduce` with parsed options."""
    user_ctrl, user_plant = _assignments(a.set), _assignments(a.plant_set)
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
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    return reproduce(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
