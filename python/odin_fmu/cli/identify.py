"""`odin-fmu identify`: screen, search, profile and export the settings the paper leaves open.

    odin-fmu identify --fix noise_reading=1   # every stage, the defaults below
    odin-fmu identify --stages screen         # Morris screening only
    odin-fmu identify --stages refine profile export --factors noise_channels observer_l
    odin-fmu identify --trials 1500 --seeds 5 --storage sqlite:///results/identify/study.db

Stages (in this order; each reads what the earlier ones wrote to `--out`, default
`results/identify/`). Case 1 only is run; Case 2 is never used here (`odin-fmu reproduce
--preset identified` predicts it):
1. `screen`: Morris elementary effects of every free factor of `odin_fmu.identify.space`
   over its whole range (`--trajectories`, `--screen-seeds`) -> `screening.md`, `.json`.
2. `search`: a first Optuna study (`odin_fmu.identify.study`, name `<study>-global`) over
   the `--top` factors of the screening, `--global-trials` trials -> `global_best.json`.
3. `local`: every free factor moved alone across its range at that optimum
   (`odin_fmu.identify.profile`, `--screen-seeds` seeds) -> `local.md`, `local.json`. A global
   screen averages over regions the tables rule out (noise far rougher than the paper's);
   this ranks the factors where the fit is.
4. `refine`: the final study (name `<study>`) over the `--top` factors of the local ranking
   (or `--factors`), `--trials` complete trials of `--seeds` seeds -> `best.json`.
5. `profile`: the objective along each identified factor -> `profiles.md`, `profiles.json`.
6. `export`: the preset `identified` (presets/identified.json and its two .ssv files).
`report` (not in the default list) compares two reproductions, `--s1-dir` (default
results/s1, from `reproduce --preset s1`) and `--identified-dir` (default results/identified)
beside the paper -> `<out>/comparison.md` (`odin_fmu.identify.report`).
Both studies live in SQLite (`--storage`, default `<out>/study.db`); an interrupted stage
resumes where it stopped.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .. import paths, presets
from ..identify import evaluate, profile, report, screen, settings, space, study

STAGES = ("screen", "search", "local", "refine", "profile", "export")
ALL_STAGES = (*STAGES, "report")


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    ap.add_argument("--stages", nargs="+", choices=ALL_STAGES, default=list(STAGES))
    ap.add_argument("--s1-dir", type=Path, default=None, help="report: reproduce output of S1")
    ap.add_argument(
        "--identified-dir", type=Path, default=None, help="report: reproduce output of the identified preset"
    )
    ap.add_argument("--out", type=Path, default=None, help="output directory (default results/identify)")
    ap.add_argument("--seeds", type=int, default=5, help="seeds per point in search and profile (default 5)")
    ap.add_argument(
        "--trials", type=int, default=1500, help="complete trials of the final study (default 1500)"
    )
    ap.add_argument(
        "--global-trials", type=int, default=200, help="complete trials of the first study (default 200)"
    )
    ap.add_argument("--batch", type=int, default=8, help="trials per sweep batch (default 8)")
    ap.add_argument("--storage", default=None, help="Optuna RDB URL (default sqlite:///<out>/study.db)")
    ap.add_argument("--study", default="case1", help="study name in the storage (default case1)")
    ap.add_argument("--sampler-seed", type=int, default=1)
    ap.add_argument(
        "--factors",
        nargs="+",
        default=None,
        metavar="FACTOR",
        help="factors to search (default: the screening's --top): open settings "
        "and our substitutes only (odin_fmu.identify.settings); one of " + ", ".join(space.FACTORS),
    )
    ap.add_argument("--top", type=int, default=6, help="factors kept by the screening (default 6)")
    ap.add_argument(
        "--fix",
        action="append",
        default=[],
        metavar="FACTOR=VALUE",
        help="hold a factor at a value in every stage (it is then not screened or searched)",
    )
    ap.add_argument("--trajectories", type=int, default=10, help="Morris trajectories (default 10)")
    ap.add_argument("--screen-seeds", type=int, default=2, help="seeds per screening point (default 2)")
    ap.add_argument(
        "--reuse",
        action="store_true",
        help="screen: analyse the saved screening_points.json again if its design is the same",
    )
    ap.add_argument("--profile-points", type=int, default=7)
    ap.add_argument(
        "--reconstruction-weight",
        type=float,
        default=0.0,
        help="weight of R28's and R31's Table 1 errors (default 0: fit the proposed method only)",
    )
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument(
        "--scheduler", default=None, help="Dask scheduler address or 'inline' (default LocalCluster)"
    )
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--dist", type=Path, default=None)
    ap.add_argument("--presets", type=Path, default=None, help="preset directory (default presets/)")
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    return ap


def check_factors(names) -> None:
    """SystemExit for a factor the paper states (naming where) or one the space lacks."""
    settings.refuse_stated(names)
    unknown = [n for n in names if n not in space.FACTORS]
    if unknown:
        raise SystemExit(f"identify: unknown factor {unknown[0]!r}; factors: {', '.join(space.FACTORS)}")


def fixed_factors(items: list[str]) -> dict:
    """`--fix FACTOR=VALUE` items as factor values (numbers parsed; choices matched as text)."""
    out = {}
    for item in items:
        name, sep, text = item.partition("=")
        settings.refuse_stated([name])
        f = space.FACTORS.get(name)
        if not sep or f is None:
            raise SystemExit(
                f"--fix {item!r}: expected FACTOR=VALUE, FACTOR one of {', '.join(space.FACTORS)}"
            )
        if f.kind == "choice":
            match = [c for c in f.choices if str(c) == text]
            if not match:
                raise SystemExit(f"--fix {item!r}: {name} is one of {f.describe()}")
            out[name] = match[0]
        else:
            out[name] = float(text)
    space.check(out)
    return out


def _search(a, storage, name, factors, n_trials, seeds, kw, dest: Path, log: dict, stage: str) -> bool:
    """One Optuna study over `factors` until `n_trials` trials are complete; its best feasible
    trial goes to `dest`. False if no trial held the funnel."""
    t0 = time.perf_counter()
    st = study.open_study(storage, name, factors, a.sampler_seed)
    with evaluate.Evaluator(seeds=seeds, **kw) as ev:
        told = study.run(st, ev, factors, n_trials, a.batch, progress=not a.quiet)
        runs = ev.runs_done
    wall = time.perf_counter() - t0
    found = study.best(st)
    if found is None:
        print(f"{stage}: no trial held the funnel on every seed", file=sys.stderr)
        return False
    params, attrs, value = found
    _write(
        dest,
        dict(
            factors=factors,
            params=params,
            fixed=kw["fixed"],
            value=value,
            attrs=attrs,
            trials=study.n_complete(st),
            seeds=list(seeds),
            storage=storage,
            study=name,
            told_this_run=told,
            runs_this_run=runs,
            wall_s_this_run=wall,
            evaluations_per_s=told / wall if wall > 0 and told else None,
        ),
    )
    print(f"{stage}: {told} trials ({runs} runs) in {wall:.0f} s; best {value:.4f} {params}", file=sys.stderr)
    log[stage] = dict(trials=told, runs=runs, wall_s=wall)
    return True


def _write(path: Path, obj) -> None:
    path.write_text(json.dumps(obj, indent=2, default=str) + "\n")


def run(a: argparse.Namespace) -> int:
    if a.factors:  # before any build or run: a stated setting is never a factor
        check_factors(a.factors)
    fixed_factors(a.fix)
    out = a.out or paths.results_dir() / "identify"
    out.mkdir(parents=True, exist_ok=True)
    storage = a.storage or f"sqlite:///{(out / 'study.db').resolve()}"
    if not a.no_build and set(a.stages) - {"report"}:
        paths.build_fmus(dist=a.dist)
    seeds = tuple(range(1, a.seeds + 1))
    log = {}
    kw = dict(
        stop=a.stop,
        scheduler=a.scheduler,
        n_workers=a.workers,
        dist=a.dist,
        reconstruction_weight=a.reconstruction_weight,
    )
    fixed = fixed_factors(a.fix)
    kw["fixed"] = fixed
    free = [f for f in space.FACTOR_LIST if f.name not in fixed]
    factors = a.factors

    if "screen" in a.stages:
        t0 = time.perf_counter()
        x, points = screen.design(a.trajectories, factors=free)
        saved = out / "screening_points.json"
        if a.reuse and saved.is_file() and json.loads(saved.read_text())["points"] == points:
            results, runs = json.loads(saved.read_text())["results"], 0
        else:
            with evaluate.Evaluator(seeds=tuple(range(1, a.screen_seeds + 1)), **kw) as ev:
                results = ev.evaluate(points)
                runs = ev.runs_done
            _write(saved, dict(points=points, results=results))
        rows = screen.analyze(x, results, factors=free)
        feas = screen.feasibility(points, results, free)
        wall = time.perf_counter() - t0
        _write(
            out / "screening.json",
            dict(
                rows=rows,
                feasibility=feas,
                fixed=fixed,
                points=len(points),
                runs=runs,
                wall_s=wall,
                trajectories=a.trajectories,
                seeds=a.screen_seeds,
            ),
        )
        (out / "screening.md").write_text(
            (f"Held: {fixed}\n\n" if fixed else "") + screen.markdown(rows) + "\nShare of points that "
            "held the funnel, per reading:\n\n"
            + "\n".join(
                f"- `{k}`: " + ", ".join(f"{c}: {v:.2f}" for c, v in d.items()) for k, d in feas.items()
            )
            + "\n"
        )
        rate = runs / max(wall, 1e-9)
        print(
            f"screen: {len(points)} points, {runs} runs in {wall:.0f} s ({rate:.1f} runs/s)", file=sys.stderr
        )
        log["screen"] = dict(points=len(points), runs=runs, wall_s=wall)

    def top(source: str) -> list[str] | None:
        f = out / source
        if not f.is_file():
            return None
        return [r["factor"] for r in json.loads(f.read_text())["rows"] if r["factor"] not in fixed][: a.top]

    if "search" in a.stages:
        chosen = top("screening.json")
        if chosen is None:
            print("identify: no screening.json; run the screen stage first", file=sys.stderr)
            return 2
        if not _search(
            a,
            storage,
            f"{a.study}-global",
            chosen,
            a.global_trials,
            seeds,
            kw,
            out / "global_best.json",
            log,
            "search",
        ):
            return 1
    if "local" in a.stages:
        gb = out / "global_best.json"
        if not gb.is_file():
            print("identify: no global_best.json; run the search stage first", file=sys.stderr)
            return 2
        g = json.loads(gb.read_text())
        incumbent = {**{f.name: f.default for f in free}, **g["params"]}
        t0 = time.perf_counter()
        with evaluate.Evaluator(seeds=tuple(range(1, a.screen_seeds + 1)), **kw) as ev:
            prof = profile.profiles(ev, incumbent, a.profile_points)
            runs = ev.runs_done
        rows = profile.ranking(prof)
        _write(
            out / "local.json",
            dict(
                rows=rows,
                incumbent=incumbent,
                profiles=prof,
                runs=runs,
                wall_s=time.perf_counter() - t0,
                seeds=a.screen_seeds,
            ),
        )
        (out / "local.md").write_text(profile.ranking_markdown(rows))
    if "refine" in a.stages:
        chosen = factors or top("local.json")
        if chosen is None:
            print("identify: no --factors and no local.json; run the local stage first", file=sys.stderr)
            return 2
        if not _search(a, storage, a.study, chosen, a.trials, seeds, kw, out / "best.json", log, "refine"):
            return 1

    best_file = out / "best.json"
    if ("profile" in a.stages or "export" in a.stages) and not best_file.is_file():
        print("identify: no best.json; run the search stage first", file=sys.stderr)
        return 2
    if "profile" in a.stages:
        b = json.loads(best_file.read_text())
        with evaluate.Evaluator(seeds=seeds, **kw) as ev:
            prof = profile.profiles(ev, b["params"], a.profile_points)
        _write(out / "profiles.json", prof)
        (out / "profiles.md").write_text(profile.markdown(prof, b["params"], b["value"]))
    if "export" in a.stages:
        b = json.loads(best_file.read_text())
        params = space.to_params({**b.get("fixed", {}), **b["params"]})
        desc = (
            f"identified from Table 1 of doi 10.3390/jmse11112119 (Case 1, proposed method, "
            f"{len(b['seeds'])} seeds); objective {b['value']:.4f}"
        )
        files = presets.write("identified", params["plant"], params["ctrl"], desc, a.presets, a.dist)
        print("export: " + ", ".join(str(f) for f in files), file=sys.stderr)
    if "report" in a.stages:
        text = report.compare(
            a.s1_dir or paths.results_dir() / "s1", a.identified_dir or paths.results_dir() / "identified"
        )
        (out / "comparison.md").write_text(text)
        print(text)
    _write(
        out / "run_info.json",
        dict(stages=a.stages, factors=factors, log=log, args={k: str(v) for k, v in vars(a).items()}),
    )
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="odin-fmu identify", description=__doc__.split("\n\n")[0])
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
