"""Three masters over the 100 s closed loop of Case 1 (proposed method, seed 1, noise, current
and fault on), `eta` and `u` at every communication point (docs/interface.md's wiring):

1. the project's master, `t_k = k h` computed (odin_fmu.CoSim);
2. the project's master adding the step up, `t += h` (`CoSim.run(times="summed")`; Ecos does
   the same, python/tests/package/test_outside_importers.py);
3. fmpy 0.3.32's `simulate_ssp` on the project's SSP package (`SystemStructure.ssd`, Case 1),
   which also adds its step up.

1 and 2 agree bitwise: the FMUs step from their own clocks (src/fmu/instance/clock.rs).

3 cannot agree, and the tests below show why, in three steps:

- fmpy's result is bitwise that of its coupling scheme written out on our own Slaves
  (`odin_fmu.ssp.fmpy_scheme`, read from fmpy/ssp/simulation.py), at fmpy's summed times and
  at computed times alike: its times change nothing;
- the same scheme started from an exchange of the FMUs' outputs at t = 0, instead of fmpy's
  zeros, is bitwise our master: its Jacobi order (all components step, then the connections
  are applied) changes nothing either, because the controller's `u = E+ tau_ac` is the second
  command filter's state after the first step, not a function of the current measurement;
- so the whole difference is fmpy's start: `simulate_ssp` sets every connector to 0.0 and then
  every input from the connectors before the first doStep, so the plant's first 10 ms run with
  u = 0 and the controller seeds its filters, compensators and observer from
  eta_meas = nu_meas = 0. No SSP 1.0 connector start value (fmpy reads none) and no FMU input
  start value (fmpy overwrites it) can change that step, and the noisy loop does not forget it:
  measured, up to 0.53 rad (0.38 m) in eta and 560 N in u, still 0.13 after 60 s.

fmpy ignores parameter bindings too; Case 1 needs none (its values are the FMUs' start
values), which test_ssp.py checks, so the package's Case 1 is what fmpy runs.
"""

import subprocess
import sys

import numpy as np
import pytest

from odin_fmu import paths, ssp
from odin_fmu.master import CoSim

STOP, H = 100.0, 0.01
ETA = [f"plant.eta[{i}]" for i in range(1, 7)]
U = [f"ctrl.u[{j}]" for j in range(1, 9)]


@pytest.fixture(scope="module")
def masters(fmus):
    with CoSim(*fmus) as cs:
        return {
            times: cs.run(case=1, method=1, seed=1, stop=STOP, step=H, times=times)
            for times in ("computed", "summed")
        }


@pytest.fixture(scope="module")
def package(fmus, dist, tmp_path_factory):
    return ssp.build(
        tmp_path_factory.mktemp("three") / "OdinClosedLoop.ssp", *fmus, paths.guidance_path(dist)
    )


# fmpy runs in a child process: its default logger callbacks are process-wide.
SIMULATE_SSP = """
import sys, numpy as np
from fmpy.ssp.simulation import simulate_ssp
res = simulate_ssp(sys.argv[1], start_time=0.0, stop_time=float(sys.argv[2]), step_size=float(sys.argv[3]))
np.save(sys.argv[4], res)
"""


@pytest.fixture(scope="module")
def fmpy_result(package, tmp_path_factory):
    out = tmp_path_factory.mktemp("fmpy") / "simulate_ssp.npy"
    r = subprocess.run(
        [sys.executable, "-c", SIMULATE_SSP, str(package), str(STOP), str(H), str(out)],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    return np.load(out)


def columns(rec, names):
    return np.stack([rec[n] for n in names], axis=1)


def test_computed_and_summed_times_agree_bitwise(masters):
    a, b = masters["computed"], masters["summed"]
    assert a.t[-1] == STOP and b.t[-1] == 100.00000000001425, "the second master did add h up"
    assert not np.array_equal(a.t, b.t)
    np.testing.assert_array_equal(b.eta, a.eta)
    np.testing.assert_array_equal(b.u, a.u)
    assert ssp.bitwise_equal(a, b) == ["t"], "every output of both FMUs, bitwise"


def test_fmpy_is_its_scheme_at_its_summed_times_and_at_computed_times_bitwise(fmpy_result, package):
    fm = fmpy_result
    assert len(fm) == 10_000 and fm["time"][-1] == 99.99000000001425  # summed, labelled t_k
    for times in ("summed", "computed"):
        mine = ssp.fmpy_scheme(package, 1, STOP, H, times=times)
        assert len(mine) == len(fm)
        differ = [n for n in mine.dtype.names if n != "time" and not np.array_equal(mine[n], fm[n])]
        assert differ == [], f"{times}: {differ}"
        assert np.array_equal(mine["time"], fm["time"]) == (times == "summed")


def test_fmpy_scheme_started_from_the_outputs_is_our_master_bitwise(masters, package):
    """Row k of the scheme holds the outputs read after doStep(t_k): eta(t_{k+1}) and the u the
    controller gives for t_{k+1}."""
    ref = masters["computed"]
    started = ssp.fmpy_scheme(package, 1, STOP, H, start="outputs")
    np.testing.assert_array_equal(columns(started, ETA), ref.eta[1:])
    np.testing.assert_array_equal(columns(started, U), ref.u[1:])


def test_fmpy_differs_from_our_master_by_its_zero_start_alone(masters, fmpy_result):
    ref, fm = masters["computed"], fmpy_result
    # fmpy's start: no thrust over the first step (u_s read after the step that used u = 0)
    assert [fm[f"plant.u_s[{j}]"][0] for j in range(1, 9)] == [0.0] * 8 and ref.u_s[0, 0] == -100.0
    d_eta = np.abs(columns(fm, ETA) - ref.eta[1:]).max(axis=1)
    d_u = np.abs(columns(fm, U) - ref.u[1:]).max(axis=1)
    t = ref.t[1:]
    # measured (fmpy 0.3.32, these FMUs): the largest differences, and what is left late on
    assert 0.52 < d_eta.max() < 0.53 and 1.8 <= t[d_eta.argmax()] <= 1.9, (d_eta.max(), t[d_eta.argmax()])
    assert 560.0 < d_u.max() < 561.0 and t[d_u.argmax()] == H, (d_u.max(), t[d_u.argmax()])
    assert 0.1 < d_eta[t > 60.0].max() < 0.2, d_eta[t > 60.0].max()
