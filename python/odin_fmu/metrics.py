"""Metrics of the paper's Tables 1 and 2 and of the funnel, on recorded co-simulations.

All functions take plain arrays sampled at every communication step (N + 1 samples,
t_k = k h from 0 to 100 s inclusive, as `odin_fmu.Result` holds them):

    from odin_fmu import metrics
    metrics.scis(res.u_s)            # (8,) SCIS_i = sum_k |u_s,i[k] - u_s,i[k-1]|, N
    metrics.sscs(res.u_s)            # SSCS = sum_k sum_i u_s,i[k]^2, in 1e7 N^2
    metrics.funnel_margin(res.t, res.e, res.rho)        # max_{i, t >= 1 s} |e_i| / rho
    metrics.true_error(res.eta, res.eta_d)              # e from the true pose (res.e: measured)
    metrics.band_share(res.t, res.e, res.rho, 0.2)      # (6,) share of samples |e_i| <= theta_t rho
    metrics.mean_abs_error(res.t, res.e, window=40.0)   # (6,) mean |e_i| over the last 40 s
    metrics.summarize(res)           # all of these as one flat dict of floats
    metrics.mean_ci([...], 0.95)     # (mean, half width) over seeds, Student t

The funnel metrics use the controller's `e` (from the measured pose, what the funnel
constrains); `summarize` adds `funnel_margin_true` on the true pose.

SCIS and SSCS follow docs/controller.md (the paper's "SCIS = sum Delta u_s", "SSCS = sum
|u_s|^2" of doi 10.3390/jmse11112119, Section 4.2) on the plant's `u_s`, the thrust after dead
zone and saturation.

The t quantile is computed here because scipy is not a dependency: the Student t CDF
through the regularised incomplete beta function (continued fraction, Numerical Recipes
section 6.4), inverted by bisection; `python/tests/package/test_metrics.py` checks it against a
printed table (e.g. t_{0.975, 19} = 2.093).
"""

from __future__ import annotations

import math

import numpy as np

AXES = ("x", "y", "z", "phi", "theta", "psi")
THRUSTERS = tuple(f"T{i}" for i in range(1, 9))


def scis(u_s: np.ndarray) -> np.ndarray:
    """Smoothness index per thruster (N): sum over k >= 1 of |u_s[k] - u_s[k-1]|."""
    u_s = np.asarray(u_s, float)
    return np.abs(np.diff(u_s, axis=0)).sum(axis=0)


def sscs(u_s: np.ndarray) -> float:
    """Energy index: sum over all samples and thrusters of u_s^2, in units of 1e7 N^2."""
    u_s = np.asarray(u_s, float)
    return float(np.sum(u_s * u_s) / 1e7)


def _after(t, t_from):
    t = np.asarray(t, float)
    return t >= t_from - 1e-9


def funnel_ratio(e: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """|e_i| / rho, shape of e."""
    return np.abs(np.asarray(e, float)) / np.asarray(rho, float)[:, None]


def funnel_margin_axes(t, e, rho, t_from: float = 1.0) -> np.ndarray:
    """(6,) max over t >= t_from of |e_i| / rho (below 1: inside the funnel)."""
    return funnel_ratio(e, rho)[_after(t, t_from)].max(axis=0)


def funnel_margin(t, e, rho, t_from: float = 1.0) -> float:
    """max over i and t >= t_from of |e_i| / rho."""
    return float(funnel_margin_axes(t, e, rho, t_from).max())


def first_exit(t, e, rho, t_from: float = 0.0) -> float:
    """First time >= t_from at which some |e_i| >= rho, or NaN if the funnel holds."""
    t = np.asarray(t, float)
    out = (funnel_ratio(e, rho) >= 1.0).any(axis=1) & _after(t, t_from)
    return float(t[np.argmax(out)]) if out.any() else float("nan")


def band_share(t, e, rho, theta_t: float, t_from: float = 0.0) -> np.ndarray:
    """(6,) share of the samples with t >= t_from at which |e_i| <= theta_t rho."""
    inside = funnel_ratio(e, rho)[_after(t, t_from)] <= theta_t
    return inside.mean(axis=0)


def band_share_all(t, e, rho, theta_t: float, t_from: float = 0.0) -> float:
    """Share of the samples at which all six errors are inside the band at once."""
    inside = funnel_ratio(e, rho)[_after(t, t_from)] <= theta_t
    return float(inside.all(axis=1).mean())


def mean_abs_error(t, e, window: float = 40.0) -> np.ndarray:
    """(6,) mean |e_i| over the samples with t >= t_end - window."""
    t = np.asarray(t, float)
    return np.abs(np.asarray(e, float)[_after(t, t[-1] - window)]).mean(axis=0)


def true_error(eta: np.ndarray, eta_d: np.ndarray) -> np.ndarray:
    """eta - eta_d from the plant's true pose, angles (columns 3..5) wrapped to [-pi, pi).
    The controller's `e` is the same difference taken on the measured pose."""
    e = np.asarray(eta, float) - np.asarray(eta_d, float)
    e[:, 3:] = (e[:, 3:] + np.pi) % (2 * np.pi) - np.pi
    return e


def summarize(res, t_from: float = 1.0, window: float = 40.0) -> dict[str, float]:
    """Every metric of one run as a flat dict (keys such as `scis_T3`, `band_share_psi`)."""
    theta_t = float(res.params["theta_t"])
    sc = scis(res.u_s)
    out = {f"scis_{n}": float(v) for n, v in zip(THRUSTERS, sc)}
    out["scis_total"] = float(sc.sum())
    out["sscs"] = sscs(res.u_s)
    out["funnel_margin"] = funnel_margin(res.t, res.e, res.rho, t_from)
    out.update(
        {
            f"funnel_margin_{a}": float(v)
            for a, v in zip(AXES, funnel_margin_axes(res.t, res.e, res.rho, t_from))
        }
    )
    out["first_exit"] = first_exit(res.t, res.e, res.rho)
    eta = getattr(res, "eta", None)
    if eta is not None:  # the same margin, band share and mean |e| on the true (noise-free) pose
        e_true = true_error(eta, res.eta_d)
        out["funnel_margin_true"] = funnel_margin(res.t, e_true, res.rho, t_from)
        out["band_share_true_all"] = band_share_all(res.t, e_true, res.rho, theta_t)
        out.update(
            {f"mean_abs_e_true_{a}": float(v) for a, v in zip(AXES, mean_abs_error(res.t, e_true, window))}
        )
    out.update(
        {f"band_share_{a}": float(v) for a, v in zip(AXES, band_share(res.t, res.e, res.rho, theta_t))}
    )
    out["band_share_all"] = band_share_all(res.t, res.e, res.rho, theta_t)
    out.update({f"mean_abs_e_{a}": float(v) for a, v in zip(AXES, mean_abs_error(res.t, res.e, window))})
    cv = getattr(res, "constraint_violated", None)
    if cv is not None:
        out["constraint_violated"] = float(np.any(cv))
    return out


# ---------------------------------------------------------------- statistics over seeds
def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny, qab, qap, qam = 1e-300, a + b, a + 1.0, a - 1.0
    c, d = 1.0, 1.0 - qab * x / qap
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 300):
        m2 = 2 * m
        for aa in (
            m * (b - m) * x / ((qam + m2) * (a + m2)),
            -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2)),
        ):
            d = 1.0 + aa * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + aa / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def betainc(a: float, b: float, x: float) -> float:
    """Regularised incomplete beta function I_x(a, b)."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    ln = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(ln) * _betacf(a, b, x) / a
    return 1.0 - math.exp(ln) * _betacf(b, a, 1.0 - x) / b


def t_cdf(x: float, df: float) -> float:
    """CDF of Student's t distribution with df degrees of freedom."""
    tail = 0.5 * betainc(df / 2.0, 0.5, df / (df + x * x))
    return 1.0 - tail if x >= 0 else tail


def t_quantile(p: float, df: float) -> float:
    """Inverse of `t_cdf` (bisection to 1e-12), e.g. t_quantile(0.975, 19) = 2.0930."""
    if not 0.0 < p < 1.0:
        raise ValueError("p must lie in (0, 1)")
    if p < 0.5:
        return -t_quantile(1.0 - p, df)
    lo, hi = 0.0, 1.0
    while t_cdf(hi, df) < p:
        lo, hi = hi, hi * 2.0
    while hi - lo > 1e-12 * max(1.0, hi):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_cdf(mid, df) < p else (lo, mid)
    return 0.5 * (lo + hi)


def mean_ci(values, level: float = 0.95) -> tuple[float, float]:
    """Mean and half width of the two-sided `level` confidence interval of the mean
    (Student t with n - 1 degrees of freedom); the half width is NaN for n < 2."""
    x = np.asarray(values, float)
    x = x[np.isfinite(x)]
    n = x.size
    if n == 0:
        return float("nan"), float("nan")
    if n < 2:
        return float(x[0]), float("nan")
    half = t_quantile(0.5 + level / 2.0, n - 1) * x.std(ddof=1) / math.sqrt(n)
    return float(x.mean()), float(half)
