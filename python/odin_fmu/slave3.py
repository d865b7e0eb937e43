"""The FMI 3.0 side of `odin_fmu.slave.BaseSlave`: `fmpy.fmi3.FMU3Slave` with a logger bound to
this instance, FMI 3.0's typed getters and setters (an array is one variable: `u_s` is 8
values behind one value reference), its call arguments (the number of values after the values)
and its initialisation (the parameters, enterInitializationMode with the experiment's times,
those settable only there, exitInitializationMode).

    from odin_fmu.slave3 import Slave3
    s = Slave3("dist/fmi3/OdinAuv.fmu", "plant")
    s.var("u_s").vrs, s.size("u_s")     # one value reference, 8 values

The FMI 3.0 description has arrays where the elements are alike (`u`, `u_s`, `sigma_r`, with
`<Dimension>`) and scalars elsewhere (`eta[1]` keeps its unit m, `eta[4]` rad); the base joins
the scalars `eta[1]..eta[6]` into the Var `eta` and keeps each array whole, so a `Block` of
the master's Vars is one fmi3GetFloat64 of whole variables, read and written by the FMU
straight into the master's records. The Boolean records hold fmi3Boolean bytes.

Logging. FMI 3.0 (section 2.3.1) has the FMU call `logMessage` only while logging is on:
instantiated with `loggingOn = fmi3False`, a conforming FMU reports an error by its status
alone, and the error we raise would have no words of the FMU's. So Slave3 always instantiates
with `loggingOn = fmi3True`; with `logging_on=False` (the default) it then asks for the
categories of warnings and errors only (`ERROR_CATEGORIES`, those of them the model
description declares): `fmi3SetDebugLogging(fmi3False, 0, NULL)` switches every category off,
`fmi3SetDebugLogging(fmi3True, n, those)` switches those on, after instantiation and after
every `fmi3Reset` (which restores the instantiation's categories). The calls' own trace
messages (status OK) are dropped from `log`. `logging_on=True` keeps every category the FMU
turns on at instantiation. The FMI 3.0 logger is not variadic: the message is the message.
"""

from __future__ import annotations

import ctypes

import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from .slave import UNTYPED, BaseSlave, Block, CoSimError, Port, Var

ERROR_CATEGORIES = ("logStatusWarning", "logStatusError", "logStatusFatal")
"""The log categories of warnings and errors (fatal ones included) that Slave3 asks for when
`logging_on` is False."""


class Slave3(BaseSlave):
    """One FMI 3.0 Co-Simulation FMU (see `odin_fmu.slave.BaseSlave`)."""

    fmi_version = "3.0"
    prefix = "fmi3"
    bool_dtype = np.uint8
    """fmi3Boolean is a C bool, one byte."""
    PORTS = {"get_real": "fmi3GetFloat64", "set_real": "fmi3SetFloat64", "get_bool": "fmi3GetBoolean"}

    def _logger(self, env, status, category, message):
        self._record(status, category, message)

    def _instantiate(self):
        self.fmu = FMU3Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.instance_name,
        )
        # logging on always (FMI 3.0: else the FMU may never say why a call failed); the
        # categories are narrowed to warnings and errors below unless all were asked for
        self._categories = [c.name for c in self.md.logCategories if c.name in ERROR_CATEGORIES]
        self.fmu.instantiate(loggingOn=self.logging_on or bool(self._categories), logMessage=self._logger)
        self._set_categories()
        dll = self.fmu.dll
        self.c = self.fmu.component
        self._untyped = {f: UNTYPED((f, dll)) for f in (*self.PORTS.values(), "fmi3DoStep")}
        self._flags = (ctypes.c_bool * 3)()
        self._last = ctypes.c_double()
        fa = ctypes.addressof(self._flags)
        self._step_out = (fa, fa + 1, fa + 2, ctypes.addressof(self._last))
        self.state = "instantiated"

    def _port_args(self, block: Block, values) -> tuple:
        """(instance, vr, nvr, values, nValues): whole variables, an array's values in order."""
        return (
            ctypes.c_void_p(self.c),
            ctypes.c_void_p(block.addr),
            ctypes.c_size_t(block.m),
            values,
            ctypes.c_size_t(block.n),
        )

    def step_port(self, h: float) -> Port:
        """`fmi3DoStep(t, h, noSetFMUStatePriorToCurrentPoint = fmi3True, ...)`, t at `Port.t`;
        its four outputs are written to this Slave's buffers."""
        t = ctypes.c_double()
        outs = tuple(ctypes.c_void_p(a) for a in self._step_out)
        return Port(
            self._untyped["fmi3DoStep"],
            (ctypes.c_void_p(self.c), t, ctypes.c_double(h), ctypes.c_bool(True), *outs),
            t=t,
        )

    def _initialize(self, values: dict, start: float, stop: float) -> None:
        self._set_in_phases(values, lambda: self.fmu.enterInitializationMode(startTime=start, stopTime=stop))
        self.fmu.exitInitializationMode()

    def _accessor(self, var: Var, op: str):
        """fmpy's getter or setter of the Var's FMI 3.0 type (Float64, Int32, Boolean, ...)."""
        t = var.fmi[0].type
        return getattr(self.fmu, op + ("Int64" if t == "Enumeration" else t))

    def _get_values(self, var: Var) -> list:
        return list(self._accessor(var, "get")(list(var.vrs), nValues=var.size))

    def _set_values(self, var: Var, values: list) -> None:
        self._accessor(var, "set")(list(var.vrs), values)

    def _set_categories(self, since: int | None = None) -> None:
        """With `logging_on` False: only the warning and error categories the FMU declares
        (`ERROR_CATEGORIES`), the others off. The OK messages logged from `log[since]` on
        (default: from now on) are not kept."""
        if self.logging_on or not self._categories:
            return
        n = len(self.log) if since is None else since
        try:
            self.fmu.setDebugLogging(False, [])  # no categories given: all of them, off
            self.fmu.setDebugLogging(True, self._categories)
        except FMICallException as exc:
            raise CoSimError(
                f"{self.md.modelName}: {exc} asking for the log categories "
                f"{self._categories}: {self.last_messages()}"
            ) from exc
        self.log[n:] = [e for e in self.log[n:] if e[0] != "OK"]

    def _after_reset(self) -> None:
        self._set_categories(since=0)  # fmi3Reset restores the instantiation's categories
