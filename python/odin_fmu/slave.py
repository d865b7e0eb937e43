"""One FMI 2.0 Co-Simulation FMU for a fast master: extracted once, instantiated once,
reset between runs, with raw ctypes entry points for the stepping loop.

    from odin_fmu.slave import Slave
    s = Slave("dist/OdinAuv.fmu", "plant")
    s.names("u")                       # ['u[1]', ..., 'u[8]'] (structured names, 1-based)
    s.initialize({"noise_seed": 3}, start=0.0, stop=100.0)
    q = s.port("get_real", vrs, n)     # fmi2GetReal bound once: q.values.value = row address
    status = q.fn(*q.args)

`Slave` wraps `fmpy.fmi2.FMU2Slave` for the life cycle (instantiate, setupExperiment,
parameters, initialisation, reset, terminate, free) and collects the FMU's log messages in
`Slave.log` instead of printing them. For the stepping loop, without fmpy's per-call
argument conversion and status check (the caller checks the returned status),
`Slave.port(...)` and `Slave.step_port(h)` bind one exchange once per run (`Port`): the entry
point declared without argument types and its arguments as ctypes objects (`c_void_p`,
`c_size_t`, `c_double`), which ctypes hands to libffi as they are instead of converting every
Python int through the declared type's `from_param` (a quarter of a call's cost, measured). A
loop step then sets two or three `.value`s and makes
its calls; `odin_fmu.slave3.Slave3` binds the same ports to the FMI 3.0 functions.

The logger. Each Slave passes the FMU its own `fmi2CallbackFunctions` whose `logger` is a
ctypes callback bound to that Slave (kept alive as long as the Slave), so every message lands
in the `log` of the instance that wrote it. fmpy's `addLoggerProxy` is deliberately not used:
it keeps the Python logger in ONE static variable of fmpy's logging library, so each new
proxy replaced the previous one process-wide; with two Slaves (plant, then controller) the
plant's messages went to the controller's log, and the plant's errors read "(no log
messages)"; a freed Slave's callback would even stay registered. fmi2CallbackLogger is
C-variadic, and ctypes cannot read variadic arguments portably; our FMUs always call it with
the format "%s" and one string (docs/fmi.md, logging; src/fmi/types.rs), so the callback is
declared with that string as a sixth fixed argument, which is how the x86-64 System V and
AArch64 Linux ABIs pass it (the FMUs are built for linux64 only). Another format string is
recorded as it is, unformatted, and its arguments are not read.
"""

from __future__ import annotations

import atexit
import ctypes
import re
import shutil
import tempfile
from pathlib import Path

import numpy as np
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.simulation import settable_in_initialization_mode, settable_in_instantiated

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

_LOGGER = ctypes.CFUNCTYPE(
    None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p
)
"""fmi2CallbackLogger as our FMUs call it: (env, instance, status, category, "%s", message)."""


class CoSimError(RuntimeError):
    """An FMU returned fmi2Discard, fmi2Error or fmi2Fatal. Raised during a run, it carries
    `t` (the time of the failing call) and `result`: the record up to that point."""


_EXTRACTED: dict[tuple, str] = {}


def _extract(path: Path) -> str:
    """Unzip an FMU once per process (per file version) into a temporary directory."""
    st = path.stat()
    key = (str(path), st.st_mtime_ns, st.st_size)
    if key not in _EXTRACTED:
        d = extract(str(path), unzipdir=tempfile.mkdtemp(prefix=f"{path.stem}_"))
        atexit.register(shutil.rmtree, d, True)
        _EXTRACTED[key] = str(d)
    return _EXTRACTED[key]


# ---------------------------------------------------------------------------- one FMU
_ARRAY = re.compile(r"^(.*)\[(\d+)\]$")
_UNTYPED = ctypes.CFUNCTYPE(ctypes.c_int)
"""An FMI function returning its status whose arguments are passed as the ctypes objects given."""
_PORTS = {"get_real": "fmi2GetReal", "set_real": "fmi2SetReal", "get_bool": "fmi2GetBoolean"}


class Port:
    """One call of the stepping loop with its arguments made once: `fn(*args)` returns the
    status. `values` (a `c_void_p`, one of `args`) is where the values are read from or
    written to: the caller sets `values.value` to a record row's address before each call.
    `t` (a `c_double` in a step's `args`) is the communication point, set likewise."""

    __slots__ = ("fn", "args", "values", "t")

    def __init__(self, fn, args: tuple, values=None, t=None):
        self.fn, self.args, self.values, self.t = fn, args, values, t


def split_name(name: str) -> tuple[str, int]:
    """`'u[3]'` -> `('u', 3)`; a scalar `'rho'` -> `('rho', 0)`."""
    m = _ARRAY.match(name)
    return (m.group(1), int(m.group(2))) if m else (name, 0)


class OutputBlock:
    """Outputs of one type read by one call: value references grouped by base name, the
    1-based arrays in index order, so that each base name is a contiguous column slice."""

    def __init__(self, variables, first=()):
        groups: dict[str, list] = {}
        for v in variables:
            groups.setdefault(split_name(v.name)[0], []).append(v)
        order = list(first) + [b for b in groups if b not in first]
        self.vars, self.slices = [], {}
        for b in order:
            vs = sorted(groups[b], key=lambda v: split_name(v.name)[1])
            self.slices[b] = (slice(len(self.vars), len(self.vars) + len(vs)), split_name(vs[0].name)[1] == 0)
            self.vars += vs
        self.n = len(self.vars)
        self.vr = (ctypes.c_uint * max(self.n, 1))(*[v.valueReference for v in self.vars])
        self.addr = ctypes.addressof(self.vr)

    def split(self, rec: np.ndarray) -> dict[str, np.ndarray]:
        out = {}
        for b, (s, scalar) in self.slices.items():
            out[b] = rec[:, s.start] if scalar else rec[:, s]
        return out


class Slave:
    """One FMU: extracted once, instantiated once, reset between runs, with raw ctypes
    entry points (address arguments) for the stepping loop."""

    def __init__(self, path: Path, instance_name: str, logging_on: bool = False):
        self.path = Path(path).resolve()
        self.unzipdir = _extract(self.path)
        self.md = read_model_description(self.unzipdir, validate=False)
        if self.md.fmiVersion != "2.0":
            raise ValueError(
                f"{self.path.name}: FMI {self.md.fmiVersion}, not 2.0 (odin_fmu.slave3.Slave3 drives FMI 3.0)"
            )
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.instance_name, self.logging_on = instance_name, logging_on
        self.log: list[tuple[str, str, str]] = []  # (status, category, message)
        self._start_values: dict[str, dict] = {}
        cb = fmi2CallbackFunctions()
        # fmi2CallbackFunctions.logger is typed as fmpy's 5-argument prototype; the field holds
        # a plain function pointer, so ours (the "%s" argument as well) is cast into it.
        self._log_cb = _LOGGER(self._logger)
        cb.logger = ctypes.cast(self._log_cb, fmi2CallbackLoggerTYPE)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks = cb  # the FMU may keep the pointer until fmi2FreeInstance
        self.fmu = None
        self._instantiate()

    def _logger(self, env, instance, status, category, message, arg):
        s = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        text = arg if message == b"%s" else message
        self.log.append(
            (s, (category or b"").decode(errors="replace"), (text or b"").decode(errors="replace"))
        )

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
        self._untyped = {f: _UNTYPED((f, dll)) for f in (*_PORTS.values(), "fmi2DoStep")}
        self.state = "instantiated"

    # -- the stepping loop's calls
    prefix = "fmi2"
    """The standard's prefix of the FMU's function names."""
    bool_dtype = np.int32
    """The record type of a Boolean output (fmi2Boolean is a C int)."""

    def port(self, kind: str, vrs: ctypes.Array, n: int) -> Port:
        """`kind` ("get_real", "set_real" or "get_bool") of the `n` value references `vrs`,
        with the values at `Port.values`. Valid until the next reset or free."""
        values = ctypes.c_void_p()
        args = (ctypes.c_void_p(self.c), ctypes.c_void_p(ctypes.addressof(vrs)), ctypes.c_size_t(n), values)
        return Port(self._untyped[_PORTS[kind]], args, values)

    def step_port(self, h: float) -> Port:
        """`fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = fmi2True)`, t at `Port.t`."""
        t = ctypes.c_double()
        return Port(self._untyped["fmi2DoStep"], (ctypes.c_void_p(self.c), t, ctypes.c_double(h), 1), t=t)

    # -- variables
    def names(self, base: str) -> list[str]:
        """`'u'` -> `['u[1]', ..., 'u[n]']` as the FMU declares them; a scalar -> `[base]`."""
        if base in self.vars:
            return [base]
        out = sorted((n for n in self.vars if split_name(n)[0] == base), key=lambda n: split_name(n)[1])
        if not out:
            raise KeyError(f"{self.md.modelName} has no variable {base!r}")
        return out

    def get(self, name: str):
        """The value of the variable `name` now: a scalar, or an array of a structured name's
        elements (`'u'` -> 8 values)."""
        names = self.names(name)
        get = {"Real": self.fmu.getReal, "Boolean": self.fmu.getBoolean, "String": self.fmu.getString}
        out = [
            get.get(self.vars[n].type, self.fmu.getInteger)([self.vars[n].valueReference])[0] for n in names
        ]
        return out[0] if names == [name] else np.array(out)

    def vr_array(self, names: list[str]) -> ctypes.Array:
        return (ctypes.c_uint * len(names))(*[self.vars[n].valueReference for n in names])

    def outputs(self, types: tuple[str, ...]) -> list:
        return [v for v in self.md.modelVariables if v.causality == "output" and v.type in types]

    def start_values(self, causality: str = "parameter") -> dict:
        """Start values of the variables of this causality, typed, arrays joined by base name
        (a new dict each call; the model description's values are read once)."""
        if causality not in self._start_values:
            self._start_values[causality] = self._read_start_values(causality)
        return {k: (list(v) if isinstance(v, list) else v) for k, v in self._start_values[causality].items()}

    def _read_start_values(self, causality: str) -> dict:
        out: dict = {}
        for v in self.md.modelVariables:
            if v.causality != causality or v.start is None:
                continue
            val = _typed(v, v.start)
            b, i = split_name(v.name)
            if i:
                out.setdefault(b, {})[i] = val
            else:
                out[v.name] = val
        return {k: ([v[i] for i in sorted(v)] if isinstance(v, dict) else v) for k, v in out.items()}

    def expand(self, params: dict) -> list[tuple]:
        """`{'eta0': [..], 'k1': 1.5}` -> `[(variable, value), ...]` for the structured names."""
        out = []
        for name, value in params.items():
            names = self.names(name)
            values = [value] if names == [name] else list(np.ravel(value))
            if len(values) != len(names):
                raise ValueError(f"{name}: {len(values)} values for {len(names)} variables")
            for n, x in zip(names, values):
                v = self.vars[n]
                if v.causality not in ("parameter", "input"):
                    raise ValueError(f"{n} has causality {v.causality}: not settable")
                out.append((v, x))
        return out

    def _set(self, items):
        for v, x in items:
            vr = [v.valueReference]
            if v.type == "Real":
                self.fmu.setReal(vr, [float(x)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger(vr, [int(x)])
            elif v.type == "Boolean":
                self.fmu.setBoolean(vr, [bool(x)])
            else:
                self.fmu.setString(vr, [str(x)])

    # -- life cycle
    def initialize(self, params: dict, start: float, stop: float) -> None:
        """(Reset,) set up the experiment, set the parameters, initialise."""
        if self.state != "instantiated":
            self.reset()
        items = self.expand(params)
        self.state = "error"  # until exitInitializationMode returns
        try:
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self._set([(v, x) for v, x in items if settable_in_instantiated(v)])
            self.fmu.enterInitializationMode()
            self._set(
                [
                    (v, x)
                    for v, x in items
                    if not settable_in_instantiated(v) and settable_in_initialization_mode(v)
                ]
            )
            self.fmu.exitInitializationMode()
        except FMICallException as exc:
            raise CoSimError(f"{self.md.modelName}: {exc} with {params}: {self.last_messages()}") from exc
        self.state = "initialized"

    def reset(self) -> None:
        """fmi2Reset; after a fatal error (reset refused) free and instantiate again."""
        self.log.clear()
        try:
            self.fmu.reset()
        except FMICallException:
            self.free()
            self._instantiate()
        self.state = "instantiated"

    def free(self) -> None:
        if self.fmu is None:
            return
        try:
            if self.state == "initialized":
                self.fmu.terminate()
        except FMICallException:
            pass
        self.fmu.freeInstance()
        self.fmu, self.state = None, "freed"

    def last_messages(self, n: int = 5, width: int = 300) -> str:
        """The FMU's last n messages of status Warning or worse (all statuses if it logged none
        of those), each cut to `width` characters; the full text is in `log`."""
        cut = lambda m: m if len(m) <= width else m[:width] + " ..."  # noqa: E731
        bad = [e for e in self.log if e[0] not in ("OK", "Pending")] or self.log
        return "; ".join(f"[{s}] {cut(m)}" for s, _, m in bad[-n:]) or "(no log messages)"


def _typed(v, x):
    if v.type == "Real":
        return float(x)
    if v.type in ("Integer", "Enumeration"):
        return int(x)
    if v.type == "Boolean":
        return x in (True, 1, "true", "1") if isinstance(x, str) else bool(x)
    return x
