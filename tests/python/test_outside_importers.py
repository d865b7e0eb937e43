"""The 100 s closed loop of Case 1 in three importers we did not write, wired as
docs/interface.md says, against the project's master: `eta` and `u` at every communication
point, bitwise.

- Ecos (ecospy) adds the step up (t = 100.00000000001425 after 10,000 steps of 0.01 s);
- libcosim (libcosimpy, on FMI Library) keeps time in nanoseconds;
- an fmu-manipulation-toolbox container FMU holding both FMUs, simulated by fmpy.

The FMUs step from their own time (a clock of equal steps, see docs/fmi.md), so each master's
way of forming times leaves the result bit for bit the same."""

import subprocess
import sys

import numpy as np
import pytest

from odin_fmu.master import CoSim

STOP, H = 100.0, 0.01
N = round(STOP / H)
ETA = [f"eta[{i}]" for i in range(1, 7)]
U = [f"u[{i}]" for i in range(1, 9)]
MEAS = [f"{s}[{i}]" for s in ("eta_meas", "nu_meas") for i in range(1, 7)]


@pytest.fixture(scope="module")
def reference(dist):
    r = CoSim(dist / "OdinAuv.fmu", dist / "RegionTrackingController.fmu").run(
        case=1, method=1, seed=1, stop=STOP
    )
    return r.plant["eta"], r.ctrl["u"]


def run_ecos(dist):
    from ecospy.EcosSimulation import EcosSimulation
    from ecospy.EcosSimulationStructure import EcosSimulationStructure

    ss = EcosSimulationStructure()
    ss.add_model("plant", str(dist / "OdinAuv.fmu"))
    ss.add_model("ctrl", str(dist / "RegionTrackingController.fmu"))
    for name in MEAS:
        ss.make_real_connection(f"plant::{name}", f"ctrl::{name}")
    for name in U:
        ss.make_real_connection(f"ctrl::{name}", f"plant::{name}")
    sim = EcosSimulation(structure=ss, step_size=H)
    sim.init()
    eta, u = [], []
    for k in range(N + 1):
        if k:
            sim.step(1)
        eta.append([sim.get_real(f"plant::{x}") for x in ETA])
        u.append([sim.get_real(f"ctrl::{x}") for x in U])
    t_end = sim.get_time()
    sim.terminate()
    sim.free()
    return np.array(eta), np.array(u), t_end


def run_libcosim(dist):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_step_size(round(H * 1e9))  # nanoseconds
    p = ex.add_local_slave(CosimLocalSlave(fmu_path=str(dist / "OdinAuv.fmu"), instance_name="plant"))
    c = ex.add_local_slave(
        CosimLocalSlave(fmu_path=str(dist / "RegionTrackingController.fmu"), instance_name="ctrl")
    )
    pv = {v.name.decode(): v.reference for v in ex.slave_variables(p)}
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(c)}
    for name in MEAS:
        ex.connect_real_variables(p, pv[name], c, cv[name])
    for name in U:
        ex.connect_real_variables(c, cv[name], p, pv[name])
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    eta, u = [], []
    for _ in range(N):  # libcosim's first step initialises, then records t = h
        ex.step(1)
        eta.append(obs.last_real_values(p, [pv[x] for x in ETA]))
        u.append(obs.last_real_values(c, [cv[x] for x in U]))
    return np.array(eta), np.array(u)


def build_container(dist, out_dir):
    from fmu_manipulation_toolbox.assembly import AssemblyNode

    for m in ("OdinAuv", "RegionTrackingController"):
        (out_dir / f"{m}.fmu").write_bytes((dist / f"{m}.fmu").read_bytes())
    node = AssemblyNode(
        "OdinClosedLoop.fmu", step_size=H, auto_link=False, auto_input=False, auto_output=False
    )
    node.add_fmu("OdinAuv.fmu")
    node.add_fmu("RegionTrackingController.fmu")
    for name in MEAS:
        node.add_link("OdinAuv.fmu", name, "RegionTrackingController.fmu", name)
    for name in U:
        node.add_link("RegionTrackingController.fmu", name, "OdinAuv.fmu", name)
        node.add_output("RegionTrackingController.fmu", name, name)
    for name in ETA:
        node.add_output("OdinAuv.fmu", name, name)
    node.make_fmu(out_dir)
    return out_dir / "OdinClosedLoop.fmu"


def test_ecos_adds_up_time_and_agrees_bitwise(dist, reference):
    eta, u, t_end = run_ecos(dist)
    assert t_end != STOP, "Ecos formed its times by adding the step up"
    assert abs(t_end - STOP) < 1e-9
    np.testing.assert_array_equal(eta, reference[0])
    np.testing.assert_array_equal(u, reference[1])


def test_libcosim_agrees_bitwise(dist, reference):
    eta, u = run_libcosim(dist)
    np.testing.assert_array_equal(eta, reference[0][1:])
    np.testing.assert_array_equal(u, reference[1][1:])


# fmpy simulates the container in a child process: fmpy's C logger proxy is process-wide, and
# the project's master in this process has set it up for instances already freed.
SIMULATE_CONTAINER = """
import sys, fmpy, numpy as np
res = fmpy.simulate_fmu(sys.argv[1], stop_time=float(sys.argv[2]), step_size=float(sys.argv[3]),
                        output_interval=float(sys.argv[3]))
np.save(sys.argv[4], np.column_stack([res[n] for n in sys.argv[5:]]))
"""


def test_a_container_fmu_of_both_agrees_bitwise_through_fmpy(dist, reference, tmp_path):
    container = build_container(dist, tmp_path)
    out = tmp_path / "container.npy"
    r = subprocess.run(
        [sys.executable, "-c", SIMULATE_CONTAINER, str(container), str(STOP), str(H), str(out), *ETA, *U],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    values = np.load(out)
    np.testing.assert_array_equal(values[:, : len(ETA)], reference[0])
    np.testing.assert_array_equal(values[:, len(ETA) :], reference[1])
