"""The paper, S1 and the identified preset side by side: Case 1 (fitted) and Case 2 (predicted).

Reads two `odin-fmu reproduce` outputs (their `summary.csv` and `ratios.csv`: 20 seeds, every
method) and writes per case the SCIS of T1..T8, the total, the SSCS and the horizontal pattern
(T1 + T3)/(T2 + T4) of the proposed method, the ratios of R28 and R31 to it, the funnel over
the seeds, and the targets of the study as met or missed. Nothing here is fitted.
"""

from __future__ import annotations

import csv
from pathlib import Path

from .. import paper

TARGETS = {
    1: dict(total=0.10, sscs=0.10, per_thruster=0.20, n_thrusters=6),
    2: dict(total=0.25, sscs=0.25, pattern=0.20),
}
"""Case 1 (fitted): SCIS total and SSCS within 10 %, at least 6 of 8 thrusters within 20 %.
Case 2 (held out): SCIS total and SSCS within 25 %, (T1 + T3)/(T2 + T4) within 20 %."""


def _read(d: Path) -> tuple[dict, dict]:
    summary = {
        (int(r["case"]), int(r["method"]), r["metric"]): r for r in csv.DictReader((d / "summary.csv").open())
    }
    ratios = {(int(r["case"]), r["ratio"], r["metric"]): r for r in csv.DictReader((d / "ratios.csv").open())}
    return summary, ratios


def _mean(summary, case, method, metric) -> float:
    r = summary.get((case, method, metric))
    return float(r["mean"]) if r and r["mean"] not in ("", "nan") else float("nan")


def pattern(t: list[float]) -> float:
    """(T1 + T3)/(T2 + T4)."""
    return (t[0] + t[2]) / (t[1] + t[3])


def _off(x: float, ref: float) -> str:
    return f"{100 * (x / ref - 1):+.0f} %"


def compare(s1_dir: Path, identified_dir: Path) -> str:
    runs = {"S1": _read(Path(s1_dir)), "identified": _read(Path(identified_dir))}
    L = []
    for case in (1, 2):
        role = "fitted" if case == 1 else "held out: a prediction"
        p = paper.row(case, 1)
        L += [
            f"### Case {case} ({role}), proposed method, 20 seeds",
            "",
            "| | paper | S1 | S1 vs paper | identified | identified vs paper |",
            "|---|---:|---:|---:|---:|---:|",
        ]
        vals = {k: [_mean(s, case, 1, f"scis_T{i}") for i in range(1, 9)] for k, (s, _) in runs.items()}
        for i in range(8):
            s1, ident = vals["S1"][i], vals["identified"][i]
            L.append(
                f"| SCIS T{i + 1} | {p.scis[i]:,} | {s1:,.0f} | {_off(s1, p.scis[i])} | "
                f"{ident:,.0f} | {_off(ident, p.scis[i])} |"
            )
        tot = {k: _mean(s, case, 1, "scis_total") for k, (s, _) in runs.items()}
        ss = {k: _mean(s, case, 1, "sscs") for k, (s, _) in runs.items()}
        pat = {k: pattern(v) for k, v in vals.items()}
        pp = pattern(list(p.scis))
        L.append(
            f"| SCIS total | {p.scis_total:,} | {tot['S1']:,.0f} | {_off(tot['S1'], p.scis_total)} | "
            f"{tot['identified']:,.0f} | {_off(tot['identified'], p.scis_total)} |"
        )
        L.append(
            f"| SSCS (1e7 N^2) | {p.sscs:.2f} | {ss['S1']:.2f} | {_off(ss['S1'], p.sscs)} | "
            f"{ss['identified']:.2f} | {_off(ss['identified'], p.sscs)} |"
        )
        L.append(
            f"| (T1+T3)/(T2+T4) | {pp:.2f} | {pat['S1']:.2f} | {_off(pat['S1'], pp)} | "
            f"{pat['identified']:.2f} | {_off(pat['identified'], pp)} |"
        )
        L += ["", "| ratio | paper | S1 | identified |", "|---|---:|---:|---:|"]
        for num in ("R28", "R31"):
            for metric in ("scis_total", "sscs"):
                pr = paper.ratio(case, 2 if num == "R28" else 3, 1, metric)
                key = (case, f"{num}/proposed", metric)
                cells = [float(rt[key]["mean"]) if key in rt else float("nan") for _, rt in runs.values()]
                L.append(f"| {num} / proposed, {metric} | {pr:.2f} | {cells[0]:.2f} | {cells[1]:.2f} |")
        L += ["", "| funnel (worst seed's max \\|e\\|/rho) | S1 | identified |", "|---|---:|---:|"]
        for m, label in ((1, "proposed"), (2, "R28"), (3, "R31")):
            cells = [_mean(s, case, m, "funnel_margin_max") for s, _ in runs.values()]
            L.append(f"| {label} | {cells[0]:.3f} | {cells[1]:.3f} |")
        L += ["", "Targets for the identified preset:", ""]
        t = TARGETS[case]
        it, iss = tot["identified"], ss["identified"]
        L.append(f"- SCIS total within {t['total']:.0%}: {_verdict(it, p.scis_total, t['total'])}")
        L.append(f"- SSCS within {t['sscs']:.0%}: {_verdict(iss, p.sscs, t['sscs'])}")
        if "per_thruster" in t:
            n = sum(abs(v / ref - 1) <= t["per_thruster"] for v, ref in zip(vals["identified"], p.scis))
            ok = "met" if n >= t["n_thrusters"] else "missed"
            L.append(
                f"- at least {t['n_thrusters']} of 8 thrusters within {t['per_thruster']:.0%}: {n} of 8, {ok}"
            )
        if "pattern" in t:
            L.append(
                f"- (T1+T3)/(T2+T4) within {t['pattern']:.0%} of {pp:.2f}: "
                f"{_verdict(pat['identified'], pp, t['pattern'])}"
            )
        held = [_mean(runs["identified"][0], case, m, "funnel_margin_max") < 1 for m in (1, 3)]
        L.append(
            f"- funnel held on every seed by the proposed method and R31: {'met' if all(held) else 'missed'}"
        )
        L.append("")
    return "\n".join(L)


def _verdict(x: float, ref: float, tol: float) -> str:
    off = x / ref - 1
    return f"{100 * off:+.1f} %, {'met' if abs(off) <= tol else 'missed'}"
