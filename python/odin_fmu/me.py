"""The plant as Model Exchange in a closed loop: fmpy's CVODE (or a fixed-step RK4 written here)
integrates `OdinAuv` between the communication points, the controller stays a Co-Simulation FMU
(docs/model-exchange.md).

    from odin_fmu.me import closed_loop
    r = closed_loop("dist", t_end=100.0, h=0.01, solver="CVode")
    r["t"], r["u"], r["e"], r["rho"], r["eta"]

At each communication point `t_k` the master handles a time event that is due (Event Mode, the
event iteration, Continuous-Time Mode, the solver restarted), reads the plant's `eta_meas`,
`nu_meas` into the controller, sets the controller's `u` on the plant, then integrates the plant
to `t_{k+1}` and steps the controller. The plant's time events fall on its sample grids (10 ms by
default, so on the communication points) and at the fault's onset and ramp end; CVODE is asked
to stop at each communication point, so it never integrates across one.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave

__all__ = ["closed_loop"]


def _vrs(md, names):
    by_name = {v.name: v.valueReference for v in md.modelVariables}
    return [by_name[n] for n in names]


def _block(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


class _Plant:
    """`OdinAuv` instantiated for Model Exchange (or, `me=False`, Co-Simulation: the reference)."""

    def __init__(self, fmu, unzipdir, start_values, me=True):
        self.md = read_model_description(fmu)
        kind, interface = (FMU2Model, self.md.modelExchange) if me else (FMU2Slave, self.md.coSimulation)
        self.fmu = kind(
            guid=self.md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=interface.modelIdentifier,
            instanceName="plant",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for name, value in (start_values or {}).items():
            (vr,) = _vrs(self.md, [name])
            if isinstance(value, bool):
                self.fmu.setBoolean([vr], [value])
            elif isinstance(value, int):
                self.fmu.setInteger([vr], [value])
            else:
                self.fmu.setReal([vr], [float(value)])
        self.fmu.exitInitializationMode()
        self.nx = len(self.md.derivatives)
        self.next_event = self._event_iteration(enter=False) if me else None
        self.u = _vrs(self.md, _block("u", 8))
        self.meas = _vrs(self.md, _block("eta_meas", 6) + _block("nu_meas", 6))
        self.eta = _vrs(self.md, _block("eta", 6))

    def _event_iteration(self, enter=True):
        if enter:
            self.fmu.enterEventMode()
        needed, defined, next_time = True, False, None
        while needed:
            needed, terminate, _, _, defined, next_time = self.fmu.newDiscreteStates()
            if terminate:
                raise RuntimeError("the plant asked to terminate")
        self.fmu.enterContinuousTimeMode()
        return next_time if defined else None

    def event_due(self, t, dt):
        """Handles the time event if it is due at `t` (or a hair ahead); True if it was."""
        if self.next_event is not None and self.next_event <= t + 1e-3 * dt:
            self.next_event = self._event_iteration()
            return True
        return False


def _rk4(plant, t, h, dt):
    """RK4 at `dt` (the CS plant's scheme and grid) from `t` over `h`, events at each step's start."""
    f, x = plant.fmu, np.zeros(plant.nx)
    n = max(1, int(np.ceil(h / dt - 1e-9)))
    dt = h / n

    def deriv(ti, xi):
        f.setTime(ti)
        f.setContinuousStates(_ptr(xi), plant.nx)
        dx = np.zeros(plant.nx)
        f.getDerivatives(_ptr(dx), plant.nx)
        return dx

    for k in range(n):
        tk = t + k * dt
        f.setTime(tk)
        plant.event_due(tk, dt)
        f.getContinuousStates(_ptr(x), plant.nx)
        x0 = x.copy()
        k1 = np.zeros(plant.nx)
        f.getDerivatives(_ptr(k1), plant.nx)
        k2 = deriv(tk + 0.5 * dt, x0 + 0.5 * dt * k1)
        k3 = deriv(tk + 0.5 * dt, x0 + 0.5 * dt * k2)
        k4 = deriv(tk + dt, x0 + dt * k3)
        x1 = x0 + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        f.setContinuousStates(_ptr(x1), plant.nx)
        f.completedIntegratorStep()


def _ptr(a):
    import ctypes

    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def closed_loop(
    dist,
    t_end=100.0,
    h=0.01,
    solver="CVode",
    relative_tolerance=1e-8,
    plant_start=None,
    controller_start=None,
):
    """The closed loop with the ME plant integrated by `solver` ("CVode": fmpy's, restarted at
    each communication point; "RK4": at 1 ms, the CS plant's scheme; "CS": the plant as a
    Co-Simulation FMU, the reference) against the CS controller.
    Returns arrays over the communication points: t, u (N x 8), e (the controller's error),
    rho, eta (the plant's true pose)."""
    dist = Path(dist)
    tmp = Path(tempfile.mkdtemp(prefix="odin-me-"))
    try:
        plant_dir = extract(str(dist / "OdinAuv.fmu"), unzipdir=str(tmp / "plant"))
        ctrl_dir = extract(str(dist / "RegionTrackingController.fmu"), unzipdir=str(tmp / "ctrl"))
        plant = _Plant(str(dist / "OdinAuv.fmu"), plant_dir, plant_start, me=solver != "CS")
        cmd = read_model_description(str(dist / "RegionTrackingController.fmu"))
        ctrl = FMU2Slave(
            guid=cmd.guid,
            unzipDirectory=ctrl_dir,
            modelIdentifier=cmd.coSimulation.modelIdentifier,
            instanceName="controller",
        )
        ctrl.instantiate()
        ctrl.setupExperiment(startTime=0.0)
        ctrl.enterInitializationMode()
        for name, value in (controller_start or {}).items():
            (vr,) = _vrs(cmd, [name])
            ctrl.setInteger([vr], [value]) if isinstance(value, int) else ctrl.setReal([vr], [value])
        ctrl.exitInitializationMode()
        c_meas = _vrs(cmd, _block("eta_meas", 6) + _block("nu_meas", 6))
        c_u, c_e, c_rho = _vrs(cmd, _block("u", 8)), _vrs(cmd, _block("e", 6)), _vrs(cmd, ["rho"])
        cvode = None
        if solver == "CVode":
            from fmpy.sundials import CVodeSolver

            f = plant.fmu
            cvode = CVodeSolver(
                nx=plant.nx,
                nz=0,
                get_x=f.getContinuousStates,
                set_x=f.setContinuousStates,
                get_dx=f.getDerivatives,
                get_z=f.getEventIndicators,
                get_nominals=f.getNominalsOfContinuousStates,
                set_time=f.setTime,
                input=None,
                startTime=0.0,
                maxStep=h,
                relativeTolerance=relative_tolerance,
            )
        n = int(np.floor(t_end / h + 1e-9))
        out = {k: [] for k in ("t", "u", "e", "rho", "eta")}
        for k in range(n + 1):
            t = k * h
            if solver != "CS":
                plant.fmu.setTime(t)
            if plant.event_due(t, h) and cvode is not None:
                cvode.reset(t)
            ctrl.setReal(c_meas, plant.fmu.getReal(plant.meas))
            u = ctrl.getReal(c_u)
            plant.fmu.setReal(plant.u, u)
            out["t"].append(t)
            out["u"].append(u)
            out["e"].append(ctrl.getReal(c_e))
            out["rho"].append(ctrl.getReal(c_rho)[0])
            out["eta"].append(plant.fmu.getReal(plant.eta))
            if k == n:
                break
            if cvode is not None:
                # The input changed at t: restart from here, then integrate to the next point.
                cvode.reset(t)
                _, _, reached = cvode.step(t, (k + 1) * h)
                plant.fmu.setTime(reached)
                plant.fmu.completedIntegratorStep()
            elif solver == "RK4":
                _rk4(plant, t, h, 0.001)
            else:
                plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        plant.fmu.terminate()
        plant.fmu.freeInstance()
        ctrl.terminate()
        ctrl.freeInstance()
        return {k: np.asarray(v) for k, v in out.items()}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
