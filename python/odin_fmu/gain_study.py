"""The second command filter's gains r5, r6: SCIS, SSCS and funnel margin over a grid.

    odin-fmu gain-study                     # 8 x 8 grid + ratio panel, cases 1 2, 3 seeds
    odin-fmu gain-study --seeds 10 --scheduler tcp://10.0.0.5:8786
    odin-fmu gain-study --r5 1 58.09 --r6 10 1500 --ratios --seeds 1 --stop 10 --out results/gain-small

Why: the paper (doi 10.3390/jmse11112119, Section 4) prints r5 = 1, r6 = 10 for the second
command filter, with which the error leaves the funnel within 2 s; this repository's default
r5 = 58.09 keeps it inside (docs/controller.md). The study shows where in the (r5, r6) plane
the funnel holds, and what smoothness (SCIS) and energy (SSCS) each choice costs.

Method 1 (proposed) in both cases, on `odin_fmu.sweep.sweep` (a Dask LocalCluster of `--workers`
processes, default the CPUs; `--scheduler ADDRESS` a running cluster, `inline` this process).
Two panels, both over `--r6`:

- `r5`: the grid `--r5` x `--r6` (default r5 in {1, 3, 10, 20, 40, 58.09, 80, 120}, r6 in
  {10, 100, 300, 700, 1000, 1500, 2500, 4000});
- `ratio`: r5 = q sqrt(r6) for q in `--ratios` (default {0.32, 0.75, 1.0, 1.5, 2.0}; Levant's
  super-twisting differentiator wants about 1.5; no values: no ratio panel).

58.09 stands for the FMU's default r5 (read from the FMU) and the ratio 0.32 for the printed
pair's 1/sqrt(10) = 0.3162 (a value within 0.005 of either is replaced by it), so the cells of
the printed gains (r5 = 1, r6 = 10) and of the defaults (r5 = 58.09, r6 = 10) are exactly those
configurations; a point in both panels (or twice) is run once.

Per cell and case, over the seeds 1..`--seeds`: SCIS total and SSCS (mean, 95 % CI), funnel
margin (max over axes and t >= 1 s of |e_i|/rho; worst seed and mean), how many seeds left
the funnel (first |e_i| >= rho) and how many runs failed (FMU error; no metrics). Written to
`--out` (default `results/gain_study/`): `gain_study.csv` (one row per panel x case x cell),
`summary.md` (tables of worst margin, mean margin, SCIS, SSCS, the cells that hold the 0.9
bound in both cases, the run time), `gain_case{1,2}.png` (heatmaps: SCIS and SSCS on log
colour scales, worst margin with contours at 1.0 = funnel boundary and 0.9 = the bound,
printed gains marked o, defaults *), `runs.csv` / `runs.json` (every run, the sweep's
throughput). The run time is measured and printed.
"""

from __future__ import annotations

import math

import numpy as np

from . import metrics, paths, sweep
from .figures import pyplot
from .slave import open_slave

R5 = (1, 3, 10, 20, 40, 58.09, 80, 120)
R6 = (10, 100, 300, 700, 1000, 1500, 2500, 4000)
RATIOS = (0.32, 0.75, 1.0, 1.5, 2.0)
PRINTED = (1.0, 10.0)
"""The paper's printed second-filter gains (r5, r6)."""
DEFAULT = (58.09, 10.0)
"""The FMU's working defaults (r5, r6), used when the FMU cannot be asked."""
BOUND = 0.9
"""The bound a good setting keeps the funnel margin under: 10 % of rho in reserve for seeds
and disturbances the study does not run (1.0 is the funnel itself)."""
METHOD = 1
SNAP = 0.005


# ------------------------------------------------------------------ the cells
def default_gains(ctrl_fmu=None) -> tuple[float, float]:
    """(r5, r6) the controller FMU starts with (58.09, 10 unless changed)."""
    try:
        s = open_slave(ctrl_fmu or paths.fmu_paths()[1], "controller")
        try:
            sv = s.start_values()
            return float(sv["r5"]), float(sv["r6"])
        finally:
            s.free()
    except Exception:  # noqa: BLE001 - no FMU to ask: the documented values
        return DEFAULT


def _snap(x: float, refs, tol: float = SNAP) -> float:
    for r in refs:
        if abs(x - r) <= tol:
            return r
    return float(x)


def cells(r5s, r6s, ratios, default=None) -> list[dict]:
    """The panels' cells: dicts of panel ("r5" or "ratio"), y (the value as given: r5 or
    r5/sqrt(r6)), r5, r6 (the values run) and ratio = r5/sqrt(r6)."""
    d5, d6 = default or DEFAULT
    refs = [(PRINTED[0], PRINTED[1]), (d5, d6)]
    out = []
    for y in r5s:
        r5 = _snap(float(y), [d5])
        out += [dict(panel="r5", y=float(y), r5=r5, r6=float(r6), ratio=r5 / math.sqrt(r6)) for r6 in r6s]
    for y in ratios:
        q = _snap(float(y), [r5 / math.sqrt(r6) for r5, r6 in refs])
        for r6 in r6s:
            r5 = q * math.sqrt(r6)
            for a, b in refs:  # exactly the printed / default pair, not 1 ulp off
                if float(r6) == b and math.isclose(r5, a, rel_tol=1e-9):
                    r5 = a
            out.append(dict(panel="ratio", y=float(y), r5=r5, r6=float(r6), ratio=q))
    return out


def make_runs(points, cases, seeds, stop, step=0.01) -> list[dict]:
    """One run per distinct (case, r5, r6) and seed, method 1."""
    seen, runs = set(), []
    for case in cases:
        for p in points:
            key = (case, p["r5"], p["r6"])
            if key in seen:
                continue
            seen.add(key)
            runs += sweep.make_runs(
                seeds=seeds,
                methods=[METHOD],
                cases=[case],
                ctrl_params={"r5": p["r5"], "r6": p["r6"]},
                stop=stop,
                step=step,
            )
    return runs


# ------------------------------------------------------------------ statistics
def cell_stats(rows) -> dict:
    """Statistics of one cell's runs (sweep rows of one case, r5, r6)."""
    ok = [r for r in rows if not r["error"]]
    n_fail = len(rows) - len(ok)
    margins = [r["funnel_margin"] for r in ok]
    exits = [r["first_exit"] for r in ok if np.isfinite(r["first_exit"])]
    st = dict(
        n_seeds=len(rows),
        n_failed=n_fail,
        seeds_out=len(exits),
        first_exit_min=min(exits) if exits else math.nan,
        failed_at_min=min((r["failed_at"] for r in rows if r["error"]), default=math.nan),
    )
    for k in ("scis_total", "sscs"):
        m, h = metrics.mean_ci([r[k] for r in ok]) if ok else (math.nan, math.nan)
        st[f"{k}_mean"], st[f"{k}_ci95"] = m, h
    st["margin_worst"] = max(margins) if margins else math.nan
    st["margin_worst_seed"] = ok[int(np.argmax(margins))]["seed"] if ok else None
    st["margin_mean"] = float(np.mean(margins)) if margins else math.nan
    st["band_share_all_mean"] = float(np.mean([r["band_share_all"] for r in ok])) if ok else math.nan
    # the funnel held on every seed, and with the BOUND's reserve
    st["holds"] = bool(n_fail == 0 and st["seeds_out"] == 0 and st["margin_worst"] < 1.0)
    st["within_bound"] = bool(st["holds"] and st["margin_worst"] < BOUND)
    return st


def table(points, cases, rows) -> list[dict]:
    """One dict per panel x case x cell: the cell and its statistics."""
    by = {}
    for r in rows:
        by.setdefault((r["case"], r["r5"], r["r6"]), []).append(r)
    out = []
    for panel in dict.fromkeys(p["panel"] for p in points):
        for case in cases:
            for p in (q for q in points if q["panel"] == panel):
                out.append(
                    dict(
                        panel=panel,
                        case=case,
                        y=p["y"],
                        r5=p["r5"],
                        r6=p["r6"],
                        ratio=p["ratio"],
                        **cell_stats(by[(case, p["r5"], p["r6"])]),
                    )
                )
    return out


# ------------------------------------------------------------------ output
def _num(x, sig=3) -> str:
    if x is None or not np.isfinite(x):
        return "–"
    if abs(x) >= 1000:
        return f"{x / 1000:,.{max(0, sig - len(str(int(abs(x) // 1000))))}f}k"
    return f"{x:.{sig}g}" if abs(x) >= 1 else f"{x:.{sig - 1}f}" if abs(x) >= 0.1 else f"{x:.{sig}g}"


def _label(v) -> str:
    return f"{v:g}"


def _grid(tab, panel, case, key):
    """(ys, r6s, 2-D array [y, r6]) of `key` for a panel and case."""
    t = [c for c in tab if c["panel"] == panel and c["case"] == case]
    ys = list(dict.fromkeys(c["y"] for c in t))
    r6s = list(dict.fromkeys(c["r6"] for c in t))
    a = np.full((len(ys), len(r6s)), np.nan)
    for c in t:
        v = c[key]
        a[ys.index(c["y"]), r6s.index(c["r6"])] = np.nan if v is None else v
    return ys, r6s, a


def _cell_text(c, key):
    if c["n_failed"] == c["n_seeds"]:
        return "failed"
    s = _num(c[key])
    if key.startswith("margin") and c["n_failed"]:
        s += f" ({c['n_failed']} failed)"
    return s


def markdown(tab, cases, n_seeds, stop, timing, default) -> str:
    d5, d6 = default
    L = [
        f"# Second command filter gains r5, r6: method 1, {n_seeds} seeds, 0-{stop:g} s",
        "",
        f"Run time {timing['total_s']:.1f} s in all ({timing['n_runs']} runs, "
        f"{timing['sweep']['runs_per_s']:.2f} runs/s on {timing['sweep']['n_workers']} x "
        f"{timing['sweep']['threads_per_worker']} workers, mean run "
        f"{timing['sweep']['run_cpu_mean_s']:.3f} s CPU).",
        "",
        "Funnel margin: max over axes and t >= 1 s of |e_i|/rho (< 1: inside the funnel; the "
        f"bound {BOUND}); worst = the largest over seeds. SCIS total (N) and SSCS "
        "(10^7 N^2): means over seeds (a run that failed has none). Printed gains: "
        f"r5 = {PRINTED[0]:g}, r6 = {PRINTED[1]:g}; defaults: r5 = {d5:.2f}, "
        f"r6 = {d6:g}. Cells: `!` some seed left the funnel, `F` some run failed. Where the "
        "funnel is left the AUV runs away with thrusters at their limits: SCIS is then low and "
        "SSCS high, neither a sign of a good setting.",
        "",
    ]
    panels = list(dict.fromkeys(c["panel"] for c in tab))
    for case in cases:
        L += [f"## Case {case}", ""]
        for c in tab:
            if c["panel"] == panels[0] and c["case"] == case and (c["r5"], c["r6"]) in (PRINTED, default):
                what = "printed" if (c["r5"], c["r6"]) == PRINTED else "default"
                L.append(
                    f"- {what} (r5 = {c['r5']:.4g}, r6 = {c['r6']:g}): worst margin "
                    f"{_num(c['margin_worst'])}, mean {_num(c['margin_mean'])}, seeds out "
                    f"{c['seeds_out']} of {c['n_seeds'] - c['n_failed']}"
                    + (f" (first at {c['first_exit_min']:.2f} s)" if c["seeds_out"] else "")
                    + f", SCIS {_num(c['scis_total_mean'])}, SSCS {_num(c['sscs_mean'])}"
                )
        L.append("")
        for panel in panels:
            name = "r5" if panel == "r5" else "r5/sqrt(r6)"
            for key, title in (
                ("margin_worst", "worst funnel margin"),
                ("margin_mean", "mean funnel margin"),
                ("scis_total_mean", "SCIS total (N)"),
                ("sscs_mean", "SSCS (10^7 N^2)"),
            ):
                t = [c for c in tab if c["panel"] == panel and c["case"] == case]
                r6s = list(dict.fromkeys(c["r6"] for c in t))
                L += [
                    f"### Case {case}, {title}: {name} (rows) x r6 (columns)",
                    "",
                    f"| {name} | " + " | ".join(_label(r) for r in r6s) + " |",
                    "|---:|" + "---:|" * len(r6s),
                ]
                for y in dict.fromkeys(c["y"] for c in t):
                    row = [c for c in t if c["y"] == y]
                    cells_ = []
                    for c in row:
                        s = _cell_text(c, key)
                        mark = "F" if c["n_failed"] else "!" if c["seeds_out"] else ""
                        if key == "margin_worst" and (c["r5"], c["r6"]) in (PRINTED, default):
                            s = f"**{s}**"
                        cells_.append(s + (f" {mark}" if mark and key == "margin_worst" else ""))
                    L.append(f"| {_label(y)} | " + " | ".join(cells_) + " |")
                L.append("")
    # the cells that keep the bound in every case, smoothest first
    good = {}
    for c in tab:
        good.setdefault((c["r5"], c["r6"]), {})[c["case"]] = c
    both = [
        (k, v) for k, v in good.items() if len(v) == len(cases) and all(x["within_bound"] for x in v.values())
    ]
    both.sort(key=lambda kv: sum(x["scis_total_mean"] for x in kv[1].values()))
    L += [
        f"## Cells within the {BOUND} bound in every case (all seeds), smoothest first",
        "",
        "| r5 | r6 | r5/sqrt(r6) | "
        + " | ".join(f"Case {c} worst margin | Case {c} SCIS | Case {c} SSCS" for c in cases)
        + " |",
        "|---:|---:|---:|" + "---:|---:|---:|" * len(cases),
    ]
    for (r5, r6), v in both[:12]:
        L.append(
            f"| {r5:.4g} | {r6:g} | {r5 / math.sqrt(r6):.3g} | "
            + " | ".join(
                f"{_num(v[c]['margin_worst'])} | {_num(v[c]['scis_total_mean'])} | {_num(v[c]['sscs_mean'])}"
                for c in cases
            )
            + " |"
        )
    if not both:
        L.append("| (none) | | |" + " | | |" * len(cases))
    L += ["", f"{len(both)} of {len(good)} distinct (r5, r6) hold the bound in every case.", ""]
    return "\n".join(L)


def heatmaps(tab, case, path, default) -> None:
    """One figure per case: a row per panel; SCIS, SSCS (log colour scales) and the worst
    margin (colours log10, diverging at 1; contours at 1.0 and the bound). The printed
    gains' cell is framed magenta, the defaults' cyan."""
    plt = pyplot()
    from matplotlib.colors import LogNorm, TwoSlopeNorm
    from matplotlib.patches import Patch, Rectangle

    panels = list(dict.fromkeys(c["panel"] for c in tab))
    sizes = [len(_grid(tab, p, case, "r5")[0]) for p in panels]
    fig, axs = plt.subplots(
        len(panels),
        3,
        figsize=(18, 1.6 + 0.6 * sum(sizes) + 0.9 * len(panels)),
        squeeze=False,
        gridspec_kw={"height_ratios": sizes},
    )
    specs = (
        ("scis_total_mean", "SCIS total (N), mean over seeds", "viridis"),
        ("sscs_mean", "SSCS (1e7 N^2), mean over seeds", "viridis"),
        ("margin_worst", "worst funnel margin max |e_i|/rho (t >= 1 s)", "RdYlGn_r"),
    )
    for j, (key, title, cmap) in enumerate(specs):
        vals = np.concatenate([_grid(tab, p, case, key)[2].ravel() for p in panels])
        vals = vals[np.isfinite(vals) & (vals > 0)]
        if not vals.size:
            vals = np.array([0.5, 2.0])
        margin = key == "margin_worst"
        if margin:  # log10 of the margin, diverging at 1 (the funnel boundary)
            lo, hi = math.log10(min(vals.min(), 0.5)), math.log10(max(vals.max(), 2.0))
            norm = TwoSlopeNorm(0.0, lo, hi)
        else:
            norm = LogNorm(vals.min(), vals.max() if vals.max() > vals.min() else vals.min() * 1.01)
        for i, panel in enumerate(panels):
            ax = axs[i, j]
            ys, r6s, a = _grid(tab, panel, case, key)
            a = np.where(np.isfinite(a) & (a > 0), a, np.nan)
            im = ax.imshow(
                np.log10(a) if margin else a,
                origin="lower",
                aspect="auto",
                cmap=cmap,
                norm=norm,
                interpolation="nearest",
            )
            for c in (q for q in tab if q["panel"] == panel and q["case"] == case):
                y, x = ys.index(c["y"]), r6s.index(c["r6"])
                v = c[key]
                shade = (
                    norm(math.log10(v) if margin else v)
                    if (v is not None and np.isfinite(v) and v > 0)
                    else 0.5
                )
                light = 0.2 < shade < 0.8 if margin else shade > 0.55
                txt = _cell_text(c, key).replace("failed", "F")
                ax.text(x, y, txt, ha="center", va="center", fontsize=7.5, color="k" if light else "w")
                for pair, colour in ((PRINTED, "m"), (tuple(default), "c")):
                    if (c["r5"], c["r6"]) == pair:
                        ax.add_patch(
                            Rectangle((x - 0.47, y - 0.47), 0.94, 0.94, fill=False, ec=colour, lw=2.5)
                        )
            if margin and min(a.shape) >= 2:
                z = np.log10(np.where(np.isfinite(a), a, 1e6))
                if z.min() < 0.0 < z.max() or z.min() < math.log10(BOUND) < z.max():
                    cs = ax.contour(
                        np.arange(len(r6s)),
                        np.arange(len(ys)),
                        z,
                        levels=[math.log10(BOUND), 0.0],
                        colors=["b", "k"],
                        linestyles=["--", "-"],
                        linewidths=1.6,
                    )
                    ax.clabel(cs, fmt={cs.levels[0]: f"{BOUND:g}", cs.levels[-1]: "1.0"}, fontsize=7)
            ax.set_xticks(range(len(r6s)), [_label(r) for r in r6s])
            ax.set_yticks(range(len(ys)), [_label(y) for y in ys])
            ax.set_xlabel("r6")
            ax.set_ylabel("r5" if panel == "r5" else "r5 / sqrt(r6)")
            ax.set_title(f"Case {case}: {title}", fontsize=10)
            cb = fig.colorbar(im, ax=ax, fraction=0.05, pad=0.02)
            if margin:
                ticks = [
                    t
                    for t in (0.2, 0.3, 0.5, 1, 2, 5, 10, 30, 100, 300, 1000)
                    if norm.vmin <= math.log10(t) <= norm.vmax
                ]
                cb.set_ticks([math.log10(t) for t in ticks], labels=[f"{t:g}" for t in ticks])
    fig.legend(
        handles=[
            Patch(
                fill=False, ec="m", lw=2.5, label=f"printed gains r5 = {PRINTED[0]:g}, r6 = {PRINTED[1]:g}"
            ),
            Patch(fill=False, ec="c", lw=2.5, label=f"defaults r5 = {default[0]:.2f}, r6 = {default[1]:g}"),
            plt.Line2D([], [], color="k", lw=1.6, label="margin 1.0: funnel boundary"),
            plt.Line2D([], [], color="b", ls="--", lw=1.6, label=f"margin {BOUND:g}: the bound"),
        ],
        loc="lower center",
        ncol=4,
        fontsize=9,
        frameon=False,
    )
    fig.suptitle(
        f"Case {case}, method 1 (proposed): second command filter gains r5, r6 "
        f"(cell text: value; F = every run failed)"
    )
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)
