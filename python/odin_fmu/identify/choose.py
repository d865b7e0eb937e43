"""Choose a preset among candidates from their Case 1 reproductions: the one that keeps every
stated setting and every ordering claim, and fits Table 1 best (all three methods jointly).

    odin-fmu reproduce --preset identified --plant-set noise_channels=4039 --cases 1 \\
        --no-figures --out results/choose/xyz+velocity        # one per candidate
    python -m odin_fmu.cli.choose results/choose/*       # the comparison, best first

Each candidate directory is an `odin-fmu reproduce` output (its `runs.csv` and
`run_info.json`). The fit is the root mean square of log(ours / paper) over the 24 SCIS (T1..T8
of the three methods) and the 3 SSCS of Table 1, on the seed means (`joint`); `proposed` is the
same over the proposed method's 9 numbers. The ordering claims are those of
`odin_fmu.claims.ordering_holds` (Case 1 only: Case 2 is held out). The targets are the
study's (docs/identification.md).
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from .. import claims, paper
from . import settings

METRICS = tuple(f"scis_T{i}" for i in range(1, 9)) + ("sscs",)


def read_runs(d: Path) -> list[dict]:
    """runs.csv of a reproduction as rows of numbers (error kept as text)."""
    out = []
    for r in csv.DictReader((Path(d) / "runs.csv").open()):
        row = {}
        for k, v in r.items():
            if k == "error":
                row[k] = v
            elif k in ("case", "method", "seed"):
                row[k] = int(v)
            else:
                try:
                    row[k] = float(v)
                except (TypeError, ValueError):
                    row[k] = math.nan
        out.append(row)
    return out


def means(rows, case: int, method: int) -> dict | None:
    ok = [r for r in rows if r["case"] == case and r["method"] == method and not r["error"]]
    if not ok:
        return None
    return {m: float(np.mean([r[m] for r in ok])) for m in (*METRICS, "scis_total")}


def log_errors(rows, case: int = 1, methods=(1, 2, 3)) -> list[float] | None:
    """log(ours / paper) of the Table's 9 numbers per method, concatenated."""
    out = []
    for m in methods:
        mm = means(rows, case, m)
        if mm is None:
            return None
        out += [math.log(max(mm[k], 1e-9) / paper.value(case, m, k)) for k in METRICS]
    return out


def rms(values) -> float:
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else math.nan


def pattern(mm: dict) -> float:
    return (mm["scis_T1"] + mm["scis_T3"]) / (mm["scis_T2"] + mm["scis_T4"])


def assess(d: Path, case: int = 1) -> dict:
    """One candidate: its settings, fits, ordering claims and the study's targets."""
    d = Path(d)
    rows = [r for r in read_runs(d) if r["case"] == case]
    info = json.loads((d / "run_info.json").read_text()) if (d / "run_info.json").is_file() else {}
    cs = claims.evaluate(rows, cases=(case,))
    joint, prop = log_errors(rows, case), log_errors(rows, case, (1,))
    p1 = means(rows, case, 1)
    out = dict(
        dir=str(d),
        name=d.name,
        seeds=len({r["seed"] for r in rows}),
        joint=rms(joint) if joint else math.nan,
        proposed=rms(prop) if prop else math.nan,
        ordering=claims.ordering_holds(cs),
        claims_hold=sum(c.holds for c in cs),
        claims_run=sum(c.verdict != "not run" for c in cs),
        args=info.get("args", {}),
    )
    if p1:
        pp = paper.row(case, 1)
        out.update(
            scis_total=p1["scis_total"],
            scis_total_off=p1["scis_total"] / pp.scis_total - 1,
            sscs=p1["sscs"],
            sscs_off=p1["sscs"] / pp.sscs - 1,
            thrusters_within_20=sum(abs(p1[f"scis_T{i + 1}"] / v - 1) <= 0.2 for i, v in enumerate(pp.scis)),
            pattern=pattern(p1),
            pattern_paper=(pp.scis[0] + pp.scis[2]) / (pp.scis[1] + pp.scis[3]),
        )
        for m, name in ((2, "r28"), (3, "r31")):
            mm = means(rows, case, m)
            if mm:
                out[f"{name}_total_off"] = mm["scis_total"] / paper.value(case, m, "scis_total") - 1
                out[f"{name}_ratio"] = mm["scis_total"] / p1["scis_total"]
    return out


def markdown(results: list[dict]) -> str:
    L = [
        "| candidate | seeds | joint fit (27) | proposed fit (9) | ordering claims | claims held | "
        "proposed SCIS vs paper | SSCS vs paper | thrusters within 20 % | (T1+T3)/(T2+T4) | "
        "R28 total vs paper | R31 total vs paper | R28/proposed | R31/proposed |",
        "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in results:
        pc = lambda k: f"{100 * r[k]:+.1f} %" if k in r else "–"  # noqa: E731
        num = lambda k, d=2: f"{r[k]:.{d}f}" if k in r else "–"  # noqa: E731
        L.append(
            f"| {r['name']} | {r['seeds']} | {r['joint']:.3f} | {r['proposed']:.3f} | "
            f"{'hold' if r['ordering'] else 'FAIL'} | {r['claims_hold']} of {r['claims_run']} | "
            f"{pc('scis_total_off')} | {pc('sscs_off')} | {r.get('thrusters_within_20', '–')} of 8 | "
            f"{num('pattern')} | {pc('r28_total_off')} | {pc('r31_total_off')} | "
            f"{num('r28_ratio')} | {num('r31_ratio')} |"
        )
    return "\n".join(L) + "\n"


def choose(results: list[dict]) -> dict | None:
    """The best candidate by the joint fit among those whose ordering claims hold."""
    ok = [r for r in results if r["ordering"] and math.isfinite(r["joint"])]
    return min(ok, key=lambda r: r["joint"]) if ok else None


def candidate_violations(args: dict) -> list[str]:
    """The stated settings a reproduction's preset and --plant-set / --set change (its
    run_info.json args, as text)."""
    import ast

    from .. import presets
    from ..reproduce import assignments

    plant, ctrl = {}, {}
    name = args.get("preset")
    if name and name != "None":
        p = presets.load(name)
        plant, ctrl = dict(p.plant), dict(p.ctrl)
    plant.update(assignments(ast.literal_eval(args.get("plant_set", "[]"))))
    ctrl.update(assignments(ast.literal_eval(args.get("set", "[]"))))
    return settings.preset_violations(plant, ctrl)
