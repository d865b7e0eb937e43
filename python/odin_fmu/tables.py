"""The reproduction's tables: statistics over seeds, the Markdown report and the CSV rows,
with the paper's values (doi 10.3390/jmse11112119, Section 4.2, Tables 1 and 2) beside.

    from odin_fmu import tables
    stats, ratios = tables.aggregate(rows)      # rows: one dict per run (odin_fmu.reproduce)
    md = tables.markdown(stats, ratios, methods=[1, 2, 3, 4], cases=[1, 2], n_seeds=20, stop=100.0)
    tables.write_csv(path, tables.summary_rows(stats))

`stats[(case, method)][metric]` is (mean, half width of the 95 % confidence interval, n) over
the runs that completed; `ratios[(case, num, den)][metric]` the same of the per-seed ratios.
"""

from __future__ import annotations

import csv

import numpy as np

from . import metrics, paper
from .master import METHODS

LABEL = {1: "proposed", 2: "R28 (reconstructed)", 3: "R31 (reconstructed)", 4: "unfiltered"}
TABLE_METRICS = [f"scis_{t}" for t in metrics.THRUSTERS] + ["scis_total", "sscs"]
RATIO_PAIRS = [(2, 1), (3, 1), (2, 3), (4, 1)]
RATIO_METRICS = ["scis_total", "sscs"]


def aggregate(rows):
    """stats[(case, method)][metric] = (mean, ci95, n) over the runs that completed, plus
    `funnel_margin_max` (worst seed), `first_exit` over the seeds that left the funnel (n = how
    many did) and `runs_failed` (n failed, NaN, n runs) with `failed_at` (first failure time);
    ratios[(case, num, den)][metric] likewise, of the per-seed ratios metric(num) / metric(den)
    (same seed: same noise and current)."""
    stats, by, failed = {}, {}, {}
    for r in rows:
        key = (r["case"], r["method"])
        (failed if r.get("error") else by).setdefault(key, []).append(r)
    for key in sorted(set(by) | set(failed)):
        rs, fs = by.get(key, []), failed.get(key, [])
        st = {}
        if rs:
            names = [k for k in rs[0] if k not in ("case", "method", "seed", "error", "failed_at")]
            st = {k: (*metrics.mean_ci([r[k] for r in rs]), len(rs)) for k in names}
            st["funnel_margin_max"] = (max(r["funnel_margin"] for r in rs), np.nan, len(rs))
            # first_exit is NaN for a seed whose funnel held: n = the number of seeds that left
            exits = [r["first_exit"] for r in rs if np.isfinite(r["first_exit"])]
            st["first_exit"] = (*metrics.mean_ci(exits), len(exits)) if exits else (np.nan, np.nan, 0)
        st["runs_failed"] = (float(len(fs)), np.nan, len(rs) + len(fs))
        st["failed_at"] = (min((f.get("failed_at", np.nan) for f in fs), default=np.nan), np.nan, len(fs))
        stats[key] = st
    ratios = {}
    for case, m in by:
        for num, den in RATIO_PAIRS:
            if m != num or (case, den) not in by:
                continue
            a = {r["seed"]: r for r in by[(case, num)]}
            b = {r["seed"]: r for r in by[(case, den)]}
            common = sorted(set(a) & set(b))
            ratios[(case, num, den)] = {
                k: (*metrics.mean_ci([a[s][k] / b[s][k] for s in common]), len(common)) for k in RATIO_METRICS
            }
    return stats, ratios


# ------------------------------------------------------------------ tables
def fmt(x, digits=0, thousands=True):
    if x is None or (isinstance(x, float) and not np.isfinite(x)):
        return "–"
    return f"{x:,.{digits}f}" if thousands else f"{x:.{digits}f}"


def fmt_ci(mean, half, digits=0):
    s = fmt(mean, digits)
    return s if not np.isfinite(half) else f"{s} ± {fmt(half, digits)}"


def _digits(metric):
    return 2 if metric == "sscs" else 0


def summary_rows(stats):
    """One CSV row per (case, method, metric) with the paper's value beside."""
    out = []
    for (case, method), st in sorted(stats.items()):
        for k, (mean, half, n) in st.items():
            p = paper.value(case, method, k)
            out.append(
                dict(
                    case=case,
                    method=method,
                    method_name=METHODS.get(method, str(method)),
                    metric=k,
                    n=n,
                    mean=mean,
                    ci95=half,
                    ci_low=mean - half,
                    ci_high=mean + half,
                    paper="" if p is None else p,
                    sim_over_paper="" if p is None else mean / p,
                )
            )
    return out


def ratio_rows(ratios):
    out = []
    for (case, num, den), st in sorted(ratios.items()):
        for k, (mean, half, n) in st.items():
            p = paper.ratio(case, num, den, k)
            out.append(
                dict(
                    case=case,
                    ratio=f"{METHODS[num]}/{METHODS[den]}",
                    metric=k,
                    n=n,
                    mean=mean,
                    ci95=half,
                    paper="" if p is None else p,
                )
            )
    return out


def markdown(stats, ratios, methods, cases, n_seeds, stop, note=""):
    """The Markdown report: per case the SCIS/SSCS table with paper rows, ratios, funnel."""
    L = [
        f"# Tables 1 and 2 reproduced ({n_seeds} seeds, 0-{stop:g} s)",
        "",
        *([note, ""] if note else []),
        "Simulated values are mean ± half width of the 95 % confidence interval over seeds "
        "(Student t). R28 and R31 are reconstructions of the paper's refs. 28 and 31 "
        "(docs/controller.md, the comparison methods): compare trends, not exact numbers. "
        "Paper values are from Tables 1, 2; Table 2's T7 entry for [31] is printed 38,483, used as 3848 "
        "(the row total 55,025 and the text's 27.39 % imply it).",
        "",
    ]
    for case in cases:
        L += [
            f"## Case {case}",
            "",
            "### SCIS (N) per thruster, total; SSCS (10^7 N^2)",
            "",
            "| method | source | " + " | ".join(metrics.THRUSTERS) + " | Total | SSCS |",
            "|---|---|" + "---:|" * 10,
        ]
        for m in sorted(set(methods) | set(paper.TABLES.get(case, {}))):
            st = stats.get((case, m))
            if st is not None and "sscs" in st:
                n = st["sscs"][2]
                L.append(
                    f"| {LABEL.get(m, m)} | sim (n={n}) | "
                    + " | ".join(fmt_ci(st[k][0], st[k][1], _digits(k)) for k in TABLE_METRICS)
                    + " |"
                )
            else:
                why = (
                    "not in the FMU"
                    if m not in methods
                    else (
                        f"all {st['runs_failed'][2]} runs failed, first at t = {st['failed_at'][0]:.2f} s"
                        if st is not None
                        else "not run"
                    )
                )
                L.append(
                    f"| {LABEL.get(m, m)} | sim ({why}) | " + " | ".join("–" for _ in TABLE_METRICS) + " |"
                )
            if paper.row(case, m) is not None:
                L.append(
                    f"| {LABEL.get(m, m)} | paper, Table {case} | "
                    + " | ".join(fmt(paper.value(case, m, k), _digits(k)) for k in TABLE_METRICS)
                    + " |"
                )
        L += [
            "",
            "### Ratios between methods (per seed, then mean ± CI)",
            "",
            "| ratio | SCIS total sim | SCIS total paper | SSCS sim | SSCS paper |",
            "|---|---:|---:|---:|---:|",
        ]
        if not any((case, num, den) in ratios for num, den in RATIO_PAIRS):
            L.append("| (no pair of methods with completed runs) | | | | |")
        for num, den in RATIO_PAIRS:
            r = ratios.get((case, num, den))
            if r is None:
                continue
            cells = []
            for k in RATIO_METRICS:
                cells += [fmt_ci(r[k][0], r[k][1], 2), fmt(paper.ratio(case, num, den, k), 2)]
            L.append(f"| {METHODS[num]} / {METHODS[den]} | " + " | ".join(cells) + " |")
        L += [
            "",
            "### Funnel and region tracking",
            "",
            "Funnel margin: max over axes and t >= 1 s of |e_i|/rho (< 1: inside), e the "
            "controller's error on the measured pose; margin (true e): the same on the true pose. In band: "
            "share of samples with |e_i| <= theta_t rho. Mean |e| over the last 40 s "
            "(m for x, y, z; rad for phi, theta, psi); true: the same on the plant's true pose "
            "against eta_d, which carries no measurement noise.",
            "",
            "| method | runs failed | funnel margin | worst seed | margin (true e) | seeds out | in band "
            + " / ".join(metrics.AXES)
            + " | all axes | all axes (true e) | mean abs e "
            + " / ".join(metrics.AXES)
            + " | mean abs true e "
            + " / ".join(metrics.AXES)
            + " |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
        ]
        for m in methods:
            st = stats.get((case, m))
            if st is None:
                continue
            nf, _, nr = st["runs_failed"]
            failed = f"{nf:.0f} of {nr}" + (f" (first at {st['failed_at'][0]:.2f} s)" if nf else "")
            if "funnel_margin" not in st:
                L.append(f"| {LABEL.get(m, m)} | {failed} | " + " | ".join("–" for _ in range(9)) + " |")
                continue
            fm = st["funnel_margin"]
            out = st["first_exit"]
            n_out = out[2]
            worst = st["funnel_margin_max"][0]
            band = " / ".join(fmt(st[f"band_share_{a}"][0], 2) for a in metrics.AXES)
            mae = " / ".join(fmt(st[f"mean_abs_e_{a}"][0], 3, False) for a in metrics.AXES)
            true = st.get("funnel_margin_true", (np.nan, np.nan))
            nan = (np.nan, np.nan)
            mae_true = " / ".join(fmt(st.get(f"mean_abs_e_true_{a}", nan)[0], 3, False) for a in metrics.AXES)
            L.append(
                f"| {LABEL.get(m, m)} | {failed} | {fmt_ci(fm[0], fm[1], 3)} | {fmt(worst, 3)} | "
                f"{fmt_ci(true[0], true[1], 3)} | "
                f"{n_out} | {band} | {fmt(st['band_share_all'][0], 2)} | "
                f"{fmt(st.get('band_share_true_all', nan)[0], 2)} | {mae} | {mae_true} |"
            )
        L.append("")
    return "\n".join(L)


def write_csv(path, rows, header=()):
    """Rows (dicts) as CSV; with no rows, just the `header` line."""
    keys = list(dict.fromkeys([*header, *(k for r in rows for k in r)]))
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
