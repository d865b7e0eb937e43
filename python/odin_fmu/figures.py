"""The figures: per-run errors and thrust like the paper's Figs. 3-8 (doi
10.3390/jmse11112119, Section 4.2), the comparison of methods, and the matplotlib set-up
(Agg, no display) that every figure of the package uses.

    from odin_fmu import figures
    plt = figures.pyplot()                        # matplotlib.pyplot on the Agg backend
    figures.fig_errors(res, "errors.png")         # six errors with +-rho and +-theta_t rho
    figures.fig_thrust(res, "thrust.png")         # u_s of T1..T8 with the saturation lines
    figures.fig_compare(keep, stats, cases, methods, "compare.png")

matplotlib is the `plot` extra of the package; it is imported only when a figure is drawn.
"""

from __future__ import annotations

import numpy as np

from . import metrics, paper
from .master import METHODS
from .tables import LABEL


def pyplot():
    """matplotlib.pyplot with the Agg backend (files only, no display)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _failed(res):
    return "" if res.failed_at is None else f"; RUN FAILED at t = {res.failed_at:.2f} s"


def _finish(plt, fig, path, res, what):
    """Title a per-run figure (case, method, seed, failure), save it and close it."""
    fig.suptitle(
        f"Case {res.case}, {LABEL.get(res.method, res.method)}: {what} (seed {res.seed}){_failed(res)}"
    )
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def fig_errors(res, path):
    plt = pyplot()
    fig, axs = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    th = float(res.params["theta_t"])
    for i, (ax, name) in enumerate(zip(axs.T.ravel(), metrics.AXES)):
        ax.plot(res.t, res.e[:, i], lw=0.8, label="e")
        for s in (1, -1):
            ax.plot(res.t, s * res.rho, "r-.", lw=0.8, label="±rho" if s > 0 else None)
            ax.plot(res.t, s * th * res.rho, "g:", lw=0.8, label="±theta_t rho" if s > 0 else None)
        ax.set_ylabel(f"{name} ({'m' if i < 3 else 'rad'})")
        ax.set_ylim(-1.3 * res.rho.max(), 1.3 * res.rho.max())
        ax.grid(alpha=0.3)
    axs[0, 0].legend(fontsize=7, loc="upper right")
    for ax in axs[-1]:
        ax.set_xlabel("t (s)")
    _finish(plt, fig, path, res, "tracking errors")


def fig_thrust(res, path):
    plt = pyplot()
    fig, axs = plt.subplots(4, 2, figsize=(10, 9), sharex=True)
    for i in range(8):
        ax = axs[i % 4, i // 4]  # T1-T4 horizontal (left), T5-T8 vertical (right)
        ax.plot(res.t, res.u_s[:, i], lw=0.6)
        for lim in (150.0, -100.0):
            ax.axhline(lim, color="r", ls="-.", lw=0.8)
        ax.set_ylabel(f"T{i + 1} u_s (N)")
        ax.set_ylim(-115, 165)
        ax.grid(alpha=0.3)
    for ax in axs[-1]:
        ax.set_xlabel("t (s)")
    _finish(plt, fig, path, res, "thrust after dead zone and saturation")


def fig_compare(keep, stats, cases, methods, path):
    plt = pyplot()
    fig, axs = plt.subplots(len(cases), 3, figsize=(14, 4 * len(cases)), squeeze=False)
    for row, case in enumerate(cases):
        a0, a1, a2 = axs[row]
        for m in methods:
            res = keep.get((case, m))
            if res is None:
                continue
            a0.plot(res.t, metrics.funnel_ratio(res.e, res.rho).max(axis=1), lw=0.7, label=LABEL.get(m, m))
            a1.plot(res.t, res.u_s[:, 0], lw=0.5, label=LABEL.get(m, m))
        a0.axhline(1, color="r", ls="-.", lw=0.8)
        th = next((r.params["theta_t"] for (c, _), r in keep.items() if c == case), None)
        if th is not None:
            a0.axhline(th, color="g", ls=":", lw=0.8)
        a0.set_title(f"Case {case}: max_i |e_i| / rho (funnel 1, band theta_t)")
        a1.set_title(f"Case {case}: T1 thrust u_s (N)")
        a0.set_xlabel("t (s)")
        a1.set_xlabel("t (s)")
        a0.legend(fontsize=7)
        x = np.arange(len(methods))
        sim = [stats.get((case, m), {}).get("scis_total", (np.nan, np.nan))[0] for m in methods]
        pap = [paper.value(case, m, "scis_total") or np.nan for m in methods]
        a2.bar(x - 0.2, sim, 0.4, label="sim")
        a2.bar(x + 0.2, pap, 0.4, label="paper")
        a2.set_xticks(x, [METHODS.get(m, m) for m in methods])
        a2.set_title(f"Case {case}: SCIS total (N)")
        a2.legend(fontsize=7)
        for a in (a0, a1, a2):
            a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
