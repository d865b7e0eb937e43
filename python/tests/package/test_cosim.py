"""End to end: the master on the real FMUs (built by the `fmus` fixture if needed)."""

import math

import numpy as np
import pytest

from odin_fmu import master, metrics
from odin_fmu.cli import reproduce as reproduce_cli

H = 0.01


def sat(u):
    """Dead zone and saturation of the thrusters (docs/model.md)."""
    return np.select([u >= 160, u >= 10, u >= -15, u > -115], [150.0, u - 10, 0.0, u + 15], -100.0)


def eta_d(t):
    """The paper's desired trajectory (doi 10.3390/jmse11112119, Section 4.1)."""
    z = np.zeros_like(t)
    return np.stack([3 * (1 - np.cos(0.15 * t)), 3 * np.sin(0.15 * t), -0.2 * t, z, z, z], axis=1)


def rho(t, rho_init, rho_final, T=40.0):
    """Eq. 3 of the paper in closed form with q1/q2 = 1/2 (docs/controller.md)."""
    return np.where(t < T, (rho_init - rho_final) * np.clip(1 - t / T, 0, None) ** 2 + rho_final, rho_final)


def test_interface_variables(cosim):
    for base, n in [("u", 8), ("eta", 6), ("nu", 6), ("eta_meas", 6), ("nu_meas", 6), ("u_s", 8)]:
        assert cosim.plant.names(base) == [f"{base}[{i}]" for i in range(1, n + 1)]
    for base, n in [
        ("eta_meas", 6),
        ("nu_meas", 6),
        ("u", 8),
        ("eta_d", 6),
        ("e", 6),
        ("sigma_r", 6),
        ("tau_c", 6),
        ("tau_ac", 6),
        ("d_hat", 6),
    ]:
        assert cosim.ctrl.names(base) == [f"{base}[{i}]" for i in range(1, n + 1)]
    for name in (
        "rho",
        "constraint_violated",
        "rho_init",
        "rho_final",
        "t_converge",
        "theta_t",
        "epsilon",
        "k1",
        "k2",
        "method",
    ):
        assert name in cosim.ctrl.variables, name
    for name in ("noise_seed", "noise_enabled", "current_enabled", "fault_enabled"):
        assert name in cosim.plant.variables, name


def test_methods_include_proposed(cosim):
    methods = cosim.methods()
    assert 1 in methods
    assert set(methods) <= set(master.METHODS)


@pytest.mark.parametrize("case", [1, 2])
def test_closed_loop_10s_funnel_holds(cosim, case):
    r = cosim.run(case=case, method=1, seed=1, stop=10.0)
    assert r.t.shape == (1001,) and r.e.shape == (1001, 6) and r.u_s.shape == (1001, 8)
    assert np.all(np.isfinite(r.e)) and np.all(np.isfinite(r.u_s))
    margin = metrics.funnel_margin(r.t, r.e, r.rho, t_from=1.0)
    first = metrics.first_exit(r.t, r.e, r.rho)
    assert margin < 1.0, f"funnel left: margin {margin:.3f}, first at t = {first}"


# The plumbing tests below run 1 s only: they check the master, not the controller's quality.
def test_time_grid_is_computed_not_summed(cosim):
    r = cosim.run(case=1, seed=1, stop=1.0)
    assert np.array_equal(r.t, np.arange(101) * H)
    assert r.t[-1] == 1.0 and r.e.shape == (101, 6) and r.u_s.shape == (101, 8)


def test_wiring_and_timing(cosim):
    """Sample k holds both FMUs at t_k: the controller's eta_d and rho are those of t_k, its e
    is eta_meas[k] - eta_d(t_k), and the plant's u_s is the dead zone and saturation of the
    controller's u of the same sample."""
    for case, (r0, rT) in [(1, (1.5, 0.5)), (2, (1.2, 0.2))]:
        r = cosim.run(case=case, seed=2, stop=1.0)
        assert np.allclose(r.eta_d, eta_d(r.t), atol=1e-9)
        assert np.allclose(r.rho, rho(r.t, r0, rT), atol=1e-9)
        assert np.allclose(r.u_s, sat(r.u), atol=1e-9)
        # the controller's error is taken on the measurement the plant gave at the same t_k
        assert np.allclose(r.e, metrics.true_error(r.eta_meas, r.eta_d), atol=1e-9)
        assert r.params["rho_init"] == r0 and r.params["rho_final"] == rT


def test_reset_reproduces_and_seed_matters(cosim):
    a = cosim.run(case=2, seed=7, stop=1.0)
    b = cosim.run(case=2, seed=7, stop=1.0)
    c = cosim.run(case=2, seed=8, stop=1.0)
    for k in a.plant:
        assert np.array_equal(a.plant[k], b.plant[k]), k
    for k in a.ctrl:
        assert np.array_equal(a.ctrl[k], b.ctrl[k]), k
    assert not np.array_equal(a.eta_meas, c.eta_meas)


def test_noise_switch(cosim):
    r = cosim.run(case=1, seed=1, stop=1.0, plant_params={"noise_enabled": False})
    assert np.array_equal(r.eta_meas, r.eta) and np.array_equal(r.nu_meas, r.nu)
    assert r.plant_params["noise_enabled"] is False


def test_every_method_runs_10s(cosim):
    for m in cosim.methods():
        r = cosim.run(case=1, method=m, seed=1, stop=10.0)
        assert np.all(np.isfinite(r.u_s)), m
        assert r.method == m


def test_case1_100s_region_tracking(cosim):
    r = cosim.run(case=1, method=1, seed=1, stop=100.0, step=0.01)
    assert r.t.shape == (10001,) and r.t[-1] == 100.0
    theta_t, rho_T = r.params["theta_t"], r.params["rho_final"]
    margin = metrics.funnel_margin(r.t, r.e, r.rho, t_from=1.0)
    assert margin < 1.0, f"funnel left: margin {margin:.3f} at t = {metrics.first_exit(r.t, r.e, r.rho)}"
    assert not np.any(r.constraint_violated)
    # region tracking: the error settles in the band but does not converge to zero
    mae = metrics.mean_abs_error(r.t, r.e, window=40.0)
    assert np.all(mae[:3] > 0.2 * theta_t * rho_T), mae[:3]
    sc, ss = metrics.scis(r.u_s), metrics.sscs(r.u_s)
    assert np.all(np.isfinite(sc)) and math.isfinite(ss) and sc.sum() > 0 and ss > 0
    print(
        f"\nCase 1, proposed, seed 1: SCIS {sc.sum():.0f} N (paper 14,621), "
        f"SSCS {ss:.2f} 1e7 N^2 (paper 6.41), margin {margin:.3f}, wall {r.wall_s:.2f} s"
    )


def test_reproduce_cli_quick(cosim, tmp_path):
    assert (
        reproduce_cli.main(
            ["--quick", "--seeds", "2", "--stop", "5", "--jobs", "1", "--no-build", "--out", str(tmp_path)]
        )
        == 0
    )
    for name in (
        "tables.md",
        "summary.csv",
        "ratios.csv",
        "runs.csv",
        "run_info.json",
        "fig_compare.png",
        "fig_case1_proposed_errors.png",
        "fig_case2_proposed_thrust.png",
    ):
        assert (tmp_path / name).stat().st_size > 0, name
    runs = (tmp_path / "runs.csv").read_text().splitlines()
    assert len(runs) == 1 + 2 * 2 * len(cosim.methods())  # header + case x seed x method
    md = (tmp_path / "tables.md").read_text()
    assert "## Case 1" in md and "## Case 2" in md and "14,621" in md and "3,848" in md


def test_bad_parameter_raises_and_next_run_recovers(cosim):
    with pytest.raises(master.CoSimError, match="method"):
        cosim.run(case=1, method=0, stop=1.0)  # rejected at exitInitializationMode
    r = cosim.run(case=1, method=1, stop=1.0)  # fmi2Reset from the error state
    assert r.t[-1] == 1.0
    with pytest.raises(KeyError, match="no_such_parameter"):
        cosim.run(case=1, stop=1.0, ctrl_params={"no_such_parameter": 1.0})


def test_timed_run_records_the_same_and_times_every_group(cosim):
    """One loop for both: `timing=True` only wraps the FMU calls."""
    a = cosim.run(case=2, seed=4, stop=1.0)
    b = cosim.run(case=2, seed=4, stop=1.0, timing=True)
    for side in ("plant", "ctrl"):
        for k in getattr(a, side):
            assert np.array_equal(getattr(a, side)[k], getattr(b, side)[k]), k
    tm = b.timing
    assert a.timing is None and tm["steps"] == 100 and tm["record_rows"] == 101
    assert all(tm[k] > 0 for k in ("fmi_get_set", "doStep_plant", "doStep_ctrl", "init", "loop"))
    assert tm["loop"] >= tm["fmi_get_set"] + tm["doStep_plant"] + tm["doStep_ctrl"]


def test_cli_lists_the_subcommands(capsys):
    from odin_fmu import cli

    with pytest.raises(SystemExit):
        cli.main(["--help"])
    out = capsys.readouterr().out
    for name in ("reproduce", "sweep", "gain-study", "ssp", "simulate"):
        assert name in out


def test_cli_simulate(cosim, capsys):
    from odin_fmu import cli

    dist = str(cosim.plant.path.parent)
    assert (
        cli.main(["simulate", "--stop", "1", "--repeat", "1", "--timing", "--no-build", "--dist", dist]) == 0
    )
    out = capsys.readouterr().out
    assert "instrumented run" in out and "SCIS total" in out
