"""The plant (and the guidance) as Model Exchange under outside integrators, against the CS
plant (docs/model-exchange.md): fmpy's CVODE and fixed-step Euler over 100 s, FMI 2.0 and 3.0,
disturbances on and off; the closed loop with the ME plant against the CS controller, bitwise
under an RK4 at 1 ms with the fault off, and with CVODE within tolerance and inside the funnel.

The tolerances are the measured differences with a margin of about 3 (in the comments). With
the disturbances on, CVODE differs from CS mostly through the current's rotation into the body
frame, which both hold over an integrator step: 1 ms in CS, a CVODE step (at most the 10 ms
between fmpy's completedIntegratorStep calls and the current's samples) in ME."""

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from odin_fmu.me import closed_loop

STATES = [f"{b}[{i}]" for b in ("eta", "nu") for i in range(1, 7)]
MEASURED = [f"{b}_meas[{i}]" for b in ("eta", "nu") for i in range(1, 7)]
QUIET = {"noise_enabled": False, "current_enabled": False, "fault_enabled": False}

# (solver, disturbances on) -> (tolerance on eta and nu, on the measurements), over 100 s.
TOLERANCE = {
    # measured: eta 5.3e-4, nu 1.4e-4; measurements 4.4e-4
    ("CVode", True): (2e-3, 2e-3),
    # measured: eta 3.5e-9, nu 1.2e-8
    ("CVode", False): (5e-8, 5e-8),
    # Euler at 1 ms, first order: measured eta 2.8e-3, nu 1.1e-2; measurements 1.3e-3
    ("Euler", True): (4e-2, 4e-2),
    ("Euler", False): (4e-2, 4e-2),
}


def at(result, times):
    """The rows of an ME result at `times`: the last one at each (after the event's update)."""
    idx = np.searchsorted(result["time"], times, side="right") - 1
    assert np.allclose(result["time"][idx], times, rtol=0, atol=1e-9)
    return result[idx]


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
@pytest.mark.parametrize("solver", ["CVode", "Euler"])
@pytest.mark.parametrize("disturbances", [True, False], ids=["disturbed", "quiet"])
def test_fmpy_integrates_the_me_plant_as_the_cs_plant_steps(dist, standard, solver, disturbances):
    fmu = str((dist / "fmi3" if standard == "fmi3" else dist) / "OdinAuv.fmu")
    md = read_model_description(fmu)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert [d.variable.name for d in md.derivatives] == [f"der({x})" for x in STATES]
    start = {} if disturbances else QUIET
    kw = dict(stop_time=100.0, output_interval=0.01, output=STATES + MEASURED, start_values=start)
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", **kw)
    solver_kw = dict(relative_tolerance=1e-10) if solver == "CVode" else dict(step_size=1e-3)
    me = at(simulate_fmu(fmu, fmi_type="ModelExchange", solver=solver, **kw, **solver_kw), cs["time"])
    tol_x, tol_m = TOLERANCE[(solver, disturbances)]
    dx = max(np.max(np.abs(cs[n] - me[n])) for n in STATES)
    dm = max(np.max(np.abs(cs[n] - me[n])) for n in MEASURED)
    assert dx < tol_x and dm < max(tol_m, tol_x), f"states {dx:.3e}, measurements {dm:.3e}"
    if solver == "CVode" and not disturbances:
        assert dx > 0.0, "a variable-step solver is not the CS RK4 to the bit"


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_the_me_guidance_is_the_cs_guidance(dist, standard):
    fmu = str((dist / "fmi3" if standard == "fmi3" else dist) / "OdinGuidance.fmu")
    names = [f"eta_d[{i}]" for i in range(1, 4)] + ["eta_d_dot[1]", "eta_d_ddot[2]"]
    kw = dict(stop_time=100.0, output_interval=0.01, output=names)
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", **kw)
    me = at(simulate_fmu(fmu, fmi_type="ModelExchange", solver="Euler", step_size=0.01, **kw), cs["time"])
    for n in names:
        assert np.array_equal(cs[n], me[n]), n


@pytest.fixture(scope="module")
def loops(dist):
    """The closed loop with the plant as CS, and as ME under RK4 at 1 ms and under CVODE."""
    return {
        (solver, fault): closed_loop(dist, t_end=100.0, solver=solver, plant_start={"fault_enabled": fault})
        for solver in ("CS", "RK4", "CVode")
        for fault in (False, True)
    }


def test_rk4_through_me_closes_the_cs_loop_bitwise_with_the_fault_off(loops):
    cs, me = loops[("CS", False)], loops[("RK4", False)]
    for key in ("u", "e", "eta"):
        assert np.array_equal(cs[key], me[key]), key


def test_with_the_fault_on_rk4_through_me_is_the_cs_loop_to_rounding(loops):
    # CS takes k_f from an angle-sum table, ME from k_f(t): measured 5.7e-11 N in u, 5.3e-13 in e.
    cs, me = loops[("CS", True)], loops[("RK4", True)]
    assert 0 < np.max(np.abs(cs["u"] - me["u"])) < 1e-8
    assert np.max(np.abs(cs["e"] - me["e"])) < 1e-11


@pytest.mark.parametrize("fault", [False, True], ids=["fault_off", "fault_on"])
def test_cvode_closes_the_loop_within_tolerance_inside_the_funnel(loops, fault):
    cs, me = loops[("CS", fault)], loops[("CVode", fault)]
    # measured over 100 s: |e - e_CS| 0.022 m (fault off), 0.018 m (on); the controller's thrust
    # follows the noisy measurements, 5.3 N and 2.0 N apart at most.
    assert np.max(np.abs(cs["e"] - me["e"])) < 0.06
    after = me["t"] >= 1.0
    ratio = np.max(np.abs(me["e"][after]).max(axis=1) / me["rho"][after])
    assert ratio < 0.45, f"max |e|/rho = {ratio:.3f} (CS: 0.3995)"
