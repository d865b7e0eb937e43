"""Metrics on synthetic signals against hand-computed values (odin_fmu.metrics)."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from odin_fmu import metrics

H = 0.01
T = np.arange(10001) * H  # 0..100 s inclusive, as a co-simulation records it


def test_scis_ramp_and_square_wave():
    u = np.zeros((11, 8))
    u[:, 0] = np.arange(11)  # ramp 0..10 N: 10 steps of 1 N
    u[:, 1] = [0, 5] * 5 + [0]  # square wave: 10 jumps of 5 N
    u[:, 2] = 150.0  # constant: 0
    u[:, 7] = -np.arange(11) * 2.5  # falling ramp: 25 N
    s = metrics.scis(u)
    assert s.tolist() == [10.0, 50.0, 0, 0, 0, 0, 0, 25.0]


def test_sscs_constant_thrust():
    u = np.full((10001, 8), 100.0)  # 8 thrusters x 10001 samples x 1e4 N^2
    assert metrics.sscs(u) == pytest.approx(8 * 10001 * 1e4 / 1e7)  # 80.008
    u[:, 4:] = -50.0  # half of them at 2500 N^2
    assert metrics.sscs(u) == pytest.approx(10001 * (4e4 + 4 * 2500) / 1e7)


def _funnel(e_before, e_after, rho=None):
    rho = np.full(T.size, 0.5) if rho is None else rho
    e = np.zeros((T.size, 6))
    e[T < 1.0, 0] = e_before * rho[T < 1.0]
    e[T >= 1.0 - 1e-9, 0] = e_after * rho[T >= 1.0 - 1e-9]
    return e, rho


def test_funnel_margin_ignores_first_second():
    e, rho = _funnel(2.0, 0.5)
    assert metrics.funnel_margin(T, e, rho) == pytest.approx(0.5)
    assert metrics.funnel_margin(T, e, rho, t_from=0.0) == pytest.approx(2.0)
    assert metrics.funnel_margin_axes(T, e, rho)[1:].tolist() == [0.0] * 5
    assert metrics.first_exit(T, e, rho) == 0.0
    e2, _ = _funnel(0.5, 0.5)
    e2[7000, 3] = -0.6  # one sample of roll at -1.2 rho, at t = 70 s
    assert metrics.funnel_margin(T, e2, rho) == pytest.approx(1.2)
    assert metrics.first_exit(T, e2, rho) == pytest.approx(70.0)
    assert math.isnan(metrics.first_exit(T, e, rho, t_from=1.0))


def test_funnel_margin_with_shrinking_rho():
    rho = np.where(T < 40, 1.0 * (1 - T / 40) ** 2 + 0.5, 0.5)  # Case 1's rho(t)
    e = np.zeros((T.size, 6))
    e[:, 2] = 0.3 * rho  # z at 0.3 rho throughout
    assert metrics.funnel_margin(T, e, rho) == pytest.approx(0.3)


def test_band_share():
    rho = np.full(T.size, 0.5)
    e = np.zeros((T.size, 6))
    e[::2, 0] = 0.5 * 0.3  # every other sample outside a 0.2 band
    e[:, 1] = 0.5 * 0.2  # exactly on the band edge counts as inside
    e[:, 2] = 0.5 * 0.25  # always outside
    share = metrics.band_share(T, e, rho, theta_t=0.2)
    assert share[0] == pytest.approx(5000 / 10001)
    assert share[1] == 1.0 and share[2] == 0.0 and share[3:].tolist() == [1.0] * 3
    assert metrics.band_share_all(T, e, rho, 0.2) == 0.0


def test_mean_abs_error_last_40s():
    e = np.zeros((T.size, 6))
    e[:, 0] = np.where(T < 60 - 1e-9, 1.0, -0.3)  # only |e| = 0.3 counts
    e[:, 1] = np.sin(2 * np.pi * T)  # whole periods on [60, 100]
    m = metrics.mean_abs_error(T, e, window=40.0)
    assert m[0] == pytest.approx(0.3)
    assert m[1] == pytest.approx(2 / np.pi, rel=1e-3)  # mean |sin| = 2/pi
    assert m[2] == 0.0


# t_{0.975, df} from a printed table (e.g. NIST/SEMATECH e-Handbook, Table 1.3.6.7.2)
T975 = {
    1: 12.706,
    2: 4.303,
    3: 3.182,
    4: 2.776,
    5: 2.571,
    9: 2.262,
    10: 2.228,
    19: 2.093,
    20: 2.086,
    30: 2.042,
    60: 2.000,
    100: 1.984,
}


@pytest.mark.parametrize("df, q", sorted(T975.items()))
def test_t_quantile_against_table(df, q):
    assert metrics.t_quantile(0.975, df) == pytest.approx(q, abs=6e-4)


def test_t_quantile_properties():
    assert metrics.t_quantile(0.5, 7) == pytest.approx(0.0, abs=1e-10)
    assert metrics.t_quantile(0.025, 19) == pytest.approx(-metrics.t_quantile(0.975, 19))
    assert metrics.t_quantile(0.975, 1e7) == pytest.approx(1.959964, abs=1e-5)  # normal limit
    assert metrics.t_quantile(0.995, 10) == pytest.approx(3.169, abs=6e-4)
    assert metrics.t_cdf(0.0, 3) == pytest.approx(0.5)
    # df = 1 is the Cauchy distribution: CDF = 1/2 + atan(x)/pi
    assert metrics.t_cdf(2.0, 1) == pytest.approx(0.5 + math.atan(2.0) / math.pi, abs=1e-12)


def test_mean_ci():
    mean, half = metrics.mean_ci([1.0, 2.0, 3.0])
    assert mean == 2.0
    assert half == pytest.approx(metrics.t_quantile(0.975, 2) * 1.0 / math.sqrt(3))
    assert half == pytest.approx(2.4841, abs=1e-3)
    m1, h1 = metrics.mean_ci([5.0])
    assert m1 == 5.0 and math.isnan(h1)
    m2, h2 = metrics.mean_ci([4.0, float("nan"), 4.0])  # NaNs dropped, zero spread
    assert (m2, h2) == (4.0, 0.0)


def test_summarize_on_synthetic_result():
    rho = np.full(T.size, 0.5)
    e = np.zeros((T.size, 6))
    e[:, 0] = 0.2  # x at 0.4 rho: outside a 0.2 band, inside the funnel
    u_s = np.zeros((T.size, 8))
    u_s[:, 0] = np.where(np.arange(T.size) % 2, 10.0, 0.0)
    res = SimpleNamespace(
        t=T, e=e, rho=rho, u_s=u_s, params={"theta_t": 0.2}, constraint_violated=np.zeros(T.size, bool)
    )
    m = metrics.summarize(res)
    assert m["scis_T1"] == 10.0 * 10000 and m["scis_total"] == 1e5
    assert m["sscs"] == pytest.approx(5000 * 100 / 1e7)
    assert m["funnel_margin"] == pytest.approx(0.4) and m["funnel_margin_x"] == pytest.approx(0.4)
    assert m["band_share_x"] == 0.0 and m["band_share_y"] == 1.0 and m["band_share_all"] == 0.0
    assert m["mean_abs_e_x"] == pytest.approx(0.2)
    assert math.isnan(m["first_exit"]) and m["constraint_violated"] == 0.0


def test_true_error_wraps_angles():
    eta = np.array([[1.0, 2.0, 3.0, np.pi - 0.1, 0.2, -np.pi + 0.05]])
    eta_d = np.array([[0.5, 2.0, 4.0, -np.pi + 0.1, 0.0, np.pi - 0.05]])
    e = metrics.true_error(eta, eta_d)
    assert e[0, :3].tolist() == [0.5, 0.0, -1.0]
    assert e[0, 3] == pytest.approx(-0.2) and e[0, 4] == pytest.approx(0.2)
    assert e[0, 5] == pytest.approx(0.1)
