"""The 100 s closed loop of Case 1 in three importers we did not write, wired as
docs/interface.md says, against the project's master: `eta` and `u` at every communication
point, bitwise.

- Ecos (ecospy) adds the step up (t = 100.00000000001425 after 10,000 steps of 0.01 s);
- libcosim (libcosimpy, on FMI Library) keeps time in nanoseconds;
- an fmu-manipulation-toolbox container FMU holding both FMUs, simulated by fmpy;
- libcosim again, reading the project's SSP package (`odin_fmu.ssp`) for Case 1 and Case 2,
  and its guided variant (`Guided.ssd`: a third FMU, OdinGuidance, supplies the controller's
  reference, `reference = 2`), against the project's master with the same three FMUs.

The FMUs step from their own time (a clock of equal steps, see docs/fmi.md), so each master's
way of forming times leaves the result bit for bit the same."""

import subprocess
import sys
import zipfile

import numpy as np
import pytest

from odin_fmu import paths
from odin_fmu.master import CoSim

STOP, H = 100.0, 0.01
N = round(STOP / H)
ETA = [f"eta[{i}]" for i in range(1, 7)]
U = [f"u[{i}]" for i in range(1, 9)]
MEAS = [f"{s}[{i}]" for s in ("eta_meas", "nu_meas") for i in range(1, 7)]


def master_run(dist, case, guided=False):
    """eta and u of the project's master at every communication point (`guided`: with the
    guidance FMU on the controller's reference inputs)."""
    guidance = paths.guidance_path(dist) if guided else None
    with CoSim(dist / "OdinAuv.fmu", dist / "RegionTrackingController.fmu", guidance_fmu=guidance) as cs:
        r = cs.run(case=case, method=1, seed=1, stop=STOP)
    return r.plant["eta"], r.ctrl["u"]


@pytest.fixture(scope="module")
def reference(dist):
    return master_run(dist, 1)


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
    return record_libcosim(ex, p, c)


def run_libcosim_ssp(directory):
    """libcosim on an unpacked SSP package. The step size is passed: SSP 1.0 has none (ours is
    in an annotation of our own), and libcosimpy 0.0.6 crashed (segfault) when given none."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(str(directory), step_size=round(H * 1e9))
    index = {i.name.decode(): i.index for i in ex.slave_infos()}
    return record_libcosim(ex, index["plant"], index["ctrl"])


def record_libcosim(ex, p, c):
    """eta and u after each of N steps (libcosim's first step initialises, then records t = h)."""
    from libcosimpy.CosimObserver import CosimObserver

    pv = {v.name.decode(): v.reference for v in ex.slave_variables(p)}
    cv = {v.name.decode(): v.reference for v in ex.slave_variables(c)}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    eta, u = [], []
    for _ in range(N):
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


def unpacked_variant(dist, tmp_path, case):
    """The project's SSP package unpacked, with the variant `case` as its SystemStructure.ssd:
    libcosim reads a directory's SystemStructure.ssd, so another variant (Case2.ssd,
    Guided.ssd) is put in that place in a copy."""
    from odin_fmu import ssp

    package = ssp.build(
        tmp_path / "OdinClosedLoop.ssp",
        dist / "OdinAuv.fmu",
        dist / "RegionTrackingController.fmu",
        paths.guidance_path(dist),
    )
    unpacked = tmp_path / "unpacked"
    with zipfile.ZipFile(package) as zf:
        zf.extractall(unpacked)
    if case != 1:
        (unpacked / "SystemStructure.ssd").write_bytes((unpacked / ssp.variant(case)).read_bytes())
    return unpacked


@pytest.mark.parametrize("case", [1, 2])
def test_libcosim_runs_the_ssp_package_bitwise(dist, tmp_path, case):
    eta, u = run_libcosim_ssp(unpacked_variant(dist, tmp_path, case))
    want_eta, want_u = master_run(dist, case)
    np.testing.assert_array_equal(eta, want_eta[1:])
    np.testing.assert_array_equal(u, want_u[1:])
    if case != 1:
        assert not np.array_equal(eta, master_run(dist, 1)[0][1:]), "the case's parameters were applied"


def test_libcosim_runs_the_guided_ssp_bitwise(dist, tmp_path):
    """Three FMUs: the guidance's outputs reach the controller, whose bound `reference = 2`
    libcosim applies (without it the run would be the internal reference's, which differs at
    10 ms: python/tests/package/test_guidance.py)."""
    from odin_fmu import ssp

    eta, u = run_libcosim_ssp(unpacked_variant(dist, tmp_path, ssp.GUIDED))
    want_eta, want_u = master_run(dist, 1, guided=True)
    np.testing.assert_array_equal(eta, want_eta[1:])
    np.testing.assert_array_equal(u, want_u[1:])
    assert not np.array_equal(eta, master_run(dist, 1)[0][1:]), "the guidance's reference was used"
