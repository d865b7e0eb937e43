"""The FMI 2.0 side of `odin_fmu.slave.BaseSlave`: `fmpy.fmi2.FMU2Slave` with a logger bound to
this instance, FMI 2.0's typed getters and setters, its call arguments and its order of the
initialisation calls (setupExperiment, the parameters, enterInitializationMode, those settable
only there, exitInitializationMode; as fmpy's own `simulate_fmu`).

The logger. Each Slave2 passes the FMU its own `fmi2CallbackFunctions` whose `logger` is a
ctypes callback bound to that instance (kept alive as long as it), so every message lands in
the `log` of the instance that wrote it. fmpy's `addLoggerProxy` is deliberately not used: it
keeps the Python logger in ONE static variable of fmpy's logging library, so each new proxy
replaced the previous one process-wide; with two slaves (plant, then controller) the plant's
messages went to the controller's log, and the plant's errors read "(no log messages)"; a
freed slave's callback would even stay registered. fmi2CallbackLogger is C-variadic, and
ctypes cannot read variadic arguments portably; our FMUs always call it with the format "%s"
and one string (docs/fmi.md, logging; src/fmi2/types.rs), so the callback is declared with that
string as a sixth fixed argument, which is how the x86-64 System V and AArch64 Linux ABIs pass
it (the FMUs are built for linux64 only). Another format string is recorded as it is,
unformatted, and its arguments are not read. FMI 2.0 lets an FMU log errors with logging off,
which ours do, so `logging_on=False` still captures every error's words.

The stepping loop's ports are the FMI 2.0 functions declared without argument types, with
their arguments as ctypes objects (`c_void_p`, `c_size_t`, `c_double`), which ctypes hands to
libffi as they are instead of converting every Python int through the declared type's
`from_param` (a quarter of a call's cost, measured).
"""

from __future__ import annotations

import ctypes

import numpy as np
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

from .slave import UNTYPED, BaseSlave, Block, Port, Var

_LOGGER = ctypes.CFUNCTYPE(
    None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p
)
"""fmi2CallbackLogger as our FMUs call it: (env, instance, status, category, "%s", message)."""


class Slave2(BaseSlave):
    """One FMI 2.0 Co-Simulation FMU (see `odin_fmu.slave.BaseSlave`)."""

    fmi_version = "2.0"
    prefix = "fmi2"
    bool_dtype = np.int32
    """fmi2Boolean is a C int."""
    PORTS = {"get_real": "fmi2GetReal", "set_real": "fmi2SetReal", "get_bool": "fmi2GetBoolean"}

    def __init__(self, path, instance_name: str, logging_on: bool = False):
        cb = fmi2CallbackFunctions()
        # fmi2CallbackFunctions.logger is typed as fmpy's 5-argument prototype; the field holds
        # a plain function pointer, so ours (the "%s" argument as well) is cast into it.
        self._log_cb = _LOGGER(self._logger)
        cb.logger = ctypes.cast(self._log_cb, fmi2CallbackLoggerTYPE)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks = cb  # the FMU may keep the pointer until fmi2FreeInstance
        super().__init__(path, instance_name, logging_on)

    def _logger(self, env, instance, status, category, message, arg):
        self._record(status, category, arg if message == b"%s" else message)

    def _instantiate(self):
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.instance_name,
        )
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=self.logging_on)
        dll = self.fmu.dll
        self.c = self.fmu.component
        self._untyped = {f: UNTYPED((f, dll)) for f in (*self.PORTS.values(), "fmi2DoStep")}
        self.state = "instantiated"

    def _port_args(self, block: Block, values) -> tuple:
        """(instance, vr, nvr, values): one value per value reference."""
        if block.m != block.n:
            raise ValueError("an FMI 2.0 block has one value per value reference")
        return (ctypes.c_void_p(self.c), ctypes.c_void_p(block.addr), ctypes.c_size_t(block.m), values)

    def step_port(self, h: float) -> Port:
        """`fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = fmi2True)`, t at `Port.t`."""
        t = ctypes.c_double()
        return Port(self._untyped["fmi2DoStep"], (ctypes.c_void_p(self.c), t, ctypes.c_double(h), 1), t=t)

    def _initialize(self, values: dict, start: float, stop: float) -> None:
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        self._set_in_phases(values, self.fmu.enterInitializationMode)
        self.fmu.exitInitializationMode()

    def _accessor(self, var: Var, op: str):
        kind = {"Real": "Real", "Integer": "Integer", "Enumeration": "Integer", "Boolean": "Boolean"}
        return getattr(self.fmu, op + kind.get(var.type, "String"))

    def _get_values(self, var: Var) -> list:
        return list(self._accessor(var, "get")(list(var.vrs)))

    def _set_values(self, var: Var, values: list) -> None:
        self._accessor(var, "set")(list(var.vrs), values)
