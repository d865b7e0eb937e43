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

from . import presets, sweep
from .identify import settings
from .master import CASES
from .tables import LABEL, aggregate, markdown, write_csv

__all__ = [
    "PRESETS",
    "aggregate",
    "make_runs",
    "markdown",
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


# ------------------------------------------------------------------ options
def assignments(items):
    """`["r5=10", "fault_enabled=false"]` -> `{"r5": 10.0, "fault_enabled": False}` (the
    `--set` / `--plant-set` values of a reproduction, typed)."""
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
