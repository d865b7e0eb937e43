"""The reference from outside: the guidance FMU (`OdinGuidance.fmu`, the paper's trajectory
as outputs) wired into the controller's reference inputs (`reference = 2`), against the
controller's internal reference (`reference = 1`), Case 1, seed 1, all disturbances on, 100 s.

- At a communication step equal to the controller's inner step (h = 1 ms) the first-order hold
  of the sampled reference is the formula at every inner step: the closed loops are bitwise
  equal (the claim is 1e-12; measured: 0).
- At h = 10 ms the controller holds the reference sampled at t_k over ten inner steps,
  `eta_d(t_k) + (t - t_k) eta_d_dot(t_k)`, where the internal reference evaluates the formula
  at each inner step: a difference of at most h^2/2 |eta_d_ddot| = 3.4e-6 m in the reference per
  step, grown by the noisy, sign-driven loop. Measured: 1.4e-3 m in position and 9.7e-3 rad in
  attitude (eta, and the controller's error e), 3.5 N in u, 2.6 N in the delivered thrust u_s;
  the funnel margin (max |e|/rho after 1 s, 0.3995) the same to 2e-7.

The guidance FMU's own values are the formula at t_k bitwise (tests/c_api_guidance.rs, and
below against the controller's `eta_d` output with `reference = 1`)."""

import fmpy
import numpy as np
import pytest

from odin_fmu import paths
from odin_fmu.master import CoSim

STOP = 100.0


@pytest.fixture(scope="module")
def guidance(dist):
    return paths.guidance_path(dist)


def runs(fmus, guidance, h):
    with CoSim(*fmus) as cs:
        internal = cs.run(case=1, seed=1, stop=STOP, step=h)
    with CoSim(*fmus, guidance_fmu=guidance) as cs:
        guided = cs.run(case=1, seed=1, stop=STOP, step=h)
    assert internal.params["reference"] == 1 and guided.params["reference"] == 2
    return internal, guided


def test_at_1_ms_the_guided_loop_is_the_internal_reference_bitwise(fmus, guidance):
    internal, guided = runs(fmus, guidance, 0.001)
    assert len(guided.t) == 100_001
    for name in ("eta", "u", "e", "rho", "tau_c", "d_hat"):
        np.testing.assert_array_equal(getattr(guided, name), getattr(internal, name), err_msg=name)


def test_at_10_ms_the_first_order_hold_leaves_a_measured_difference(fmus, guidance):
    internal, guided = runs(fmus, guidance, 0.01)
    # the controller tracked what the guidance published: the formula at t_k, bitwise
    np.testing.assert_array_equal(guided.ctrl["eta_d"], guided.guidance["eta_d"])
    np.testing.assert_array_equal(guided.guidance["eta_d"], internal.ctrl["eta_d"])
    d_eta = np.abs(guided.eta - internal.eta)
    d_pos, d_att = d_eta[:, :3].max(), d_eta[:, 3:].max()
    d_e = np.abs(guided.e - internal.e).max()
    d_u = np.abs(guided.u - internal.u).max()
    margin = [float((np.abs(r.e) / r.rho[:, None])[r.t >= 1.0].max()) for r in (internal, guided)]
    # measured: 1.38e-3 m, 9.704e-3 rad, e 9.704e-3, u 3.53 N; margins 0.39950 both (1.5e-7 apart)
    assert 1.3e-3 < d_pos < 1.5e-3 and 9.6e-3 < d_att < 9.8e-3, (d_pos, d_att)
    assert 9.6e-3 < d_e < 9.8e-3, d_e
    assert 3.4 < d_u < 3.7, d_u
    assert abs(margin[0] - margin[1]) < 1e-6 and max(margin) < 0.41, margin


def test_fmpy_simulates_the_guidance_fmu_alone(guidance):
    res = fmpy.simulate_fmu(
        str(guidance),
        stop_time=10.0,
        output_interval=0.01,
        output=["eta_d[1]", "eta_d[2]", "eta_d[3]", "eta_d_dot[2]", "eta_d_ddot[1]"],
    )
    t = res["time"]
    np.testing.assert_allclose(res["eta_d[1]"], 3.0 * (1.0 - np.cos(0.15 * t)), rtol=0, atol=1e-14)
    np.testing.assert_allclose(res["eta_d[2]"], 3.0 * np.sin(0.15 * t), rtol=0, atol=1e-14)
    np.testing.assert_allclose(res["eta_d[3]"], -0.2 * t, rtol=0, atol=1e-14)
    np.testing.assert_allclose(res["eta_d_dot[2]"], 0.45 * np.cos(0.15 * t), rtol=0, atol=1e-14)
    np.testing.assert_allclose(res["eta_d_ddot[1]"], 0.0675 * np.cos(0.15 * t), rtol=0, atol=1e-14)
