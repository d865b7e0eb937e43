"""Where the roughness comes from: per thruster SCIS of each method with one disturbance at a
time, from `odin-fmu reproduce` outputs (Case 1).

    odin-fmu reproduce --preset identified --cases 1 --methods 1 2 3 --no-figures \\
        --plant-set current_enabled=false --plant-set fault_enabled=false --out results/sources/noise
    ...                                    # likewise current, fault, none (all three off)
    python -m odin_fmu.cli.sources none=results/sources/none noise=results/sources/noise \\
        current=results/sources/current fault=results/sources/fault all=results/identified

This is an analysis, not a preset: switching a stated disturbance off changes a stated setting
on purpose, to see what each one contributes. Per method and source: the mean SCIS of T1..T8
over the seeds, the total, (T1+T3)/(T2+T4) and the SSCS, beside the paper's row (all sources
on).
"""

from __future__ import annotations

from pathlib import Path

from .. import paper
from . import choose

NAMES = {1: "proposed", 2: "R28", 3: "R31"}


def table(dirs: dict[str, Path], case: int = 1) -> str:
    L = [
        "| method | source | " + " | ".join(f"T{i}" for i in range(1, 9)) + " | total | "
        "(T1+T3)/(T2+T4) | SSCS |",
        "|---|---|" + "---:|" * 11,
    ]
    runs = {k: choose.read_runs(d) for k, d in dirs.items()}
    for m, name in NAMES.items():
        for src, rows in runs.items():
            mm = choose.means([r for r in rows if r["case"] == case], case, m)
            if mm is None:
                continue
            L.append(
                f"| {name} | {src} | "
                + " | ".join(f"{mm[f'scis_T{i}']:,.0f}" for i in range(1, 9))
                + f" | {mm['scis_total']:,.0f} | {choose.pattern(mm):.2f} | {mm['sscs']:.2f} |"
            )
        p = paper.row(case, m)
        pat = (p.scis[0] + p.scis[2]) / (p.scis[1] + p.scis[3])
        L.append(
            f"| {name} | paper, Table {case} | "
            + " | ".join(f"{v:,}" for v in p.scis)
            + f" | {p.scis_total:,} | {pat:.2f} | {p.sscs:.2f} |"
        )
    return "\n".join(L) + "\n"
