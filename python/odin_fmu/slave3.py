"""The FMI 3.0 Co-Simulation FMU (dist/fmi3/*.fmu) behind the interface of `odin_fmu.slave.Slave`,
so that `odin_fmu.master.CoSim(fmi=3)` runs the same master algorithm through fmpy's FMI 3.0
path (`fmpy.fmi3.FMU3Slave`) with no change to the stepping loop.

    from odin_fmu.slave3 import Slave3
    s = Slave3("dist/fmi3/OdinAuv.fmu", "plant")
    s.names("u")              # ['u[1]', ..., 'u[8]']: the FMI 2.0 names, element by element

The FMI 3.0 description has arrays where the elements are alike (`u`, `u_s`, `sigma_r`, with
`<Dimension>`) and scalars elsewhere (`eta[1]` keeps its unit m, `eta[4]` rad). Slave3 shows
every array element as a variable of its own, named and typed as in FMI 2.0 (`u[3]`, `Real`),
with a value reference of its own (its index in `self.elements`); the raw entry points
`get_real`, `set_real` and `get_bool` take the addresses the master passes and translate each
call into one `fmi3GetFloat64` / `fmi3SetFloat64` / `fmi3GetBoolean` of the FMU (a plan per
value-reference array, made once). The stepping loop's ports (`Slave3.port`) skip that
translation where a value-reference array covers whole FMI 3.0 variables in order, as the
master's do: the FMU then reads and writes the master's records itself, and the Boolean records
hold fmi3Boolean bytes. The FMI 3.0 logger is not variadic: the message is the message.

Logging. FMI 3.0 (section 2.3.1) has the FMU call `logMessage` only while logging is on:
instantiated with `loggingOn = fmi3False`, a conforming FMU reports an error by its status
alone, and the error we raise would have no words of the FMU's. So Slave3 always instantiates
with `loggingOn = fmi3True`; with `logging_on=False` (the default) it then asks for the
categories of warnings and errors only (`ERROR_CATEGORIES`, those of them the model
description declares): `fmi3SetDebugLogging(fmi3False, 0, NULL)` switches every category off,
`fmi3SetDebugLogging(fmi3True, n, those)` switches those on, after instantiation and after
every `fmi3Reset` (which restores the instantiation's categories). The calls' own trace
messages (status OK) are dropped from `log`. `logging_on=True` keeps every category the FMU
turns on at instantiation. The FMI 2.0 `Slave` is unchanged: FMI 2.0 lets an FMU log errors
with logging off, which ours do.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave

from .slave import _UNTYPED, STATUS, CoSimError, Port, Slave, _extract, _typed, split_name

_TYPES = {"Float64": "Real", "Int32": "Integer", "Boolean": "Boolean", "String": "String"}
_C = {"Float64": ctypes.c_double, "Int32": ctypes.c_int32, "Boolean": ctypes.c_bool}
_PORTS = {"get_real": "fmi3GetFloat64", "set_real": "fmi3SetFloat64", "get_bool": "fmi3GetBoolean"}
ERROR_CATEGORIES = ("logStatusWarning", "logStatusError", "logStatusFatal")
"""The log categories of warnings and errors (fatal ones included) that Slave3 asks for when
`logging_on` is False."""


@dataclass
class Element:
    """One scalar of an FMI 3.0 variable, as `Slave` shows it (FMI 2.0 name and type)."""

    name: str
    valueReference: int
    type: str
    causality: str
    variability: str
    initial: str | None
    start: object
    declaredType: object = None
    min: object = None
    max: object = None
    var: object = field(default=None, repr=False)  # the FMI 3.0 variable
    index: int = 0  # 0-based in the variable


def _starts(v) -> list:
    if v.start is None:
        return [None] * max(int(np.prod(v.shape or (1,))), 1)
    return str(v.start).split() if v.type != "String" else [v.start]


class Slave3(Slave):
    """One FMI 3.0 FMU with the interface of `Slave` (extracted once, instantiated once,
    reset between runs)."""

    def __init__(self, path: Path, instance_name: str, logging_on: bool = False):
        self.path = Path(path).resolve()
        self.unzipdir = _extract(self.path)
        self.md = read_model_description(self.unzipdir, validate=False)
        if self.md.fmiVersion != "3.0":
            raise ValueError(
                f"{self.path.name}: FMI {self.md.fmiVersion}, not 3.0 (odin_fmu.slave.Slave drives FMI 2.0)"
            )
        self.elements: list[Element] = []
        for v in self.md.modelVariables:
            if v.causality == "independent":
                continue
            n = int(np.prod(v.shape)) if v.shape else 1
            for i, s in enumerate(_starts(v)[:n] if v.start is not None else [None] * n):
                self.elements.append(
                    Element(
                        name=f"{v.name}[{i + 1}]" if v.shape else v.name,
                        valueReference=len(self.elements),
                        type=_TYPES[v.type],
                        causality=v.causality,
                        variability=v.variability,
                        initial=v.initial,
                        start=s,
                        declaredType=v.declaredType if v.type != "Float64" else None,
                        min=v.min,
                        max=v.max,
                        var=v,
                        index=i,
                    )
                )
        self.vars = {e.name: e for e in self.elements}
        self.instance_name, self.logging_on = instance_name, logging_on
        self.log: list[tuple[str, str, str]] = []
        self._plans: dict = {}
        self.fmu = None
        self._instantiate()

    def _logger(self, env, status, category, message):
        s = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        self.log.append(
            (s, (category or b"").decode(errors="replace"), (message or b"").decode(errors="replace"))
        )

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
        proto = ctypes.CFUNCTYPE(
            ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_size_t
        )
        self._get = {t: proto((f"fmi3Get{t}", dll)) for t in ("Float64", "Boolean")}
        self._setf = proto(("fmi3SetFloat64", dll))
        self._untyped = {f: _UNTYPED((f, dll)) for f in (*_PORTS.values(), "fmi3DoStep")}
        self._flags = (ctypes.c_bool * 3)()
        self._last = ctypes.c_double()
        fa = ctypes.addressof(self._flags)
        self._step_out = (fa, fa + 1, fa + 2, ctypes.addressof(self._last))
        self.state = "instantiated"

    # -- the stepping loop's calls
    prefix = "fmi3"
    bool_dtype = np.uint8
    """The record type of a Boolean output (fmi3Boolean is a C bool, one byte)."""

    def port(self, kind: str, vrs: ctypes.Array, n: int) -> Port:
        """As `Slave.port`. Where the elements are whole FMI 3.0 variables in their order (the
        master's value-reference arrays are), the port is the FMI 3.0 function itself on the
        caller's values; otherwise each call is translated (`get_real`, ...)."""
        ty = "Boolean" if kind == "get_bool" else "Float64"
        vr3, m, _, total, where = self._plan(ctypes.addressof(vrs), n, ty)
        values = ctypes.c_void_p()
        if total == n and np.array_equal(where, np.arange(n)):
            fn = self._untyped[_PORTS[kind]]
            return Port(
                fn, (ctypes.c_void_p(self.c), vr3, ctypes.c_size_t(m), values, ctypes.c_size_t(n)), values
            )
        translated, c, addr = getattr(self, kind), self.c, ctypes.addressof(vrs)
        return Port(lambda: translated(c, addr, n, values.value), (), values)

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

    # -- the raw entry points of Slave, translated
    def _plan(self, vr_addr: int, n: int, ty: str):
        """For the elements at vr_addr[0..n): the FMI 3.0 value references to move (each array
        whole), a buffer for their values, and where each element sits in it."""
        key = (vr_addr, n, ty)
        if key not in self._plans:
            vrs = (ctypes.c_uint * n).from_address(vr_addr) if n else []
            order, offset, where = [], {}, []
            for vr in vrs:
                e = self.elements[vr]
                v = e.var
                if v.valueReference not in offset:
                    offset[v.valueReference] = sum(self._len(w) for w in order)
                    order.append(v)
                where.append(offset[v.valueReference] + e.index)
            total = sum(self._len(v) for v in order)
            buf = (_C[ty] * max(total, 1))()
            vr3 = (ctypes.c_uint * max(len(order), 1))(*[v.valueReference for v in order])
            self._plans[key] = (vr3, len(order), buf, total, np.array(where, dtype=np.intp))
        return self._plans[key]

    @staticmethod
    def _len(v) -> int:
        return int(np.prod(v.shape)) if v.shape else 1

    def get_real(self, c, vr_addr, n, values_addr):
        vr3, m, buf, total, where = self._plan(vr_addr, n, "Float64")
        s = self._get["Float64"](c, vr3, m, buf, total)
        out = np.ctypeslib.as_array((ctypes.c_double * n).from_address(values_addr)) if n else None
        if n:
            out[:] = np.ctypeslib.as_array(buf)[where]
        return s

    def get_bool(self, c, vr_addr, n, values_addr):
        vr3, m, buf, total, where = self._plan(vr_addr, n, "Boolean")
        s = self._get["Boolean"](c, vr3, m, buf, total)
        if n:
            out = np.ctypeslib.as_array((ctypes.c_uint8 * n).from_address(values_addr))
            out[:] = np.ctypeslib.as_array(buf).astype(np.uint8)[where]
        return s

    def set_real(self, c, vr_addr, n, values_addr):
        vr3, m, buf, total, where = self._plan(vr_addr, n, "Float64")
        if len(where) != total or len(set(where.tolist())) != total:
            raise ValueError("an FMI 3.0 array is set whole: every element, once")
        if n:
            np.ctypeslib.as_array(buf)[where] = np.ctypeslib.as_array(
                (ctypes.c_double * n).from_address(values_addr)
            )
        return self._setf(c, vr3, m, buf, total)

    # -- life cycle
    def _set(self, items):
        """Sets (element, value) pairs: each FMI 3.0 variable once, an array whole (the
        elements not given keep their start values)."""
        whole: dict = {}
        for e, x in items:
            v = e.var
            if v.valueReference not in whole:
                whole[v.valueReference] = (v, [self._typed(v, s) for s in _starts(v)])
            whole[v.valueReference][1][e.index] = self._typed(v, x)
        for v, values in whole.values():
            vr = [v.valueReference]
            if v.type == "Float64":
                self.fmu.setFloat64(vr, values)
            elif v.type == "Int32":
                self.fmu.setInt32(vr, values)
            elif v.type == "Boolean":
                self.fmu.setBoolean(vr, values)
            else:
                self.fmu.setString(vr, values)

    @staticmethod
    def _typed(v, x):
        if x is None:
            return x
        if v.type == "Float64":
            return float(x)
        if v.type == "Int32":
            return int(x)
        if v.type == "Boolean":
            return x in (True, 1, "true", "1") if isinstance(x, str) else bool(x)
        return x

    def initialize(self, params: dict, start: float, stop: float) -> None:
        """(Reset,) set the parameters, initialise with the experiment's times."""
        if self.state != "instantiated":
            self.reset()
        items = self.expand(params)
        self.state = "error"
        try:
            self._set(items)
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
            self.fmu.exitInitializationMode()
        except FMICallException as exc:
            raise CoSimError(f"{self.md.modelName}: {exc} with {params}: {self.last_messages()}") from exc
        self.state = "initialized"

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

    def reset(self) -> None:
        self._plans.clear()
        super().reset()  # clears the log, then fmi3Reset (or a new instance)
        self._set_categories(since=0)  # fmi3Reset restores the instantiation's categories

    def get(self, name: str):
        """As `Slave.get`: an FMI 3.0 array read whole."""
        names = self.names(name)
        vs = list(dict.fromkeys(self.vars[n].var for n in names))
        get = {"Float64": self.fmu.getFloat64, "Int32": self.fmu.getInt32, "Boolean": self.fmu.getBoolean}
        out = [
            x
            for v in vs
            for x in get.get(v.type, self.fmu.getString)([v.valueReference], nValues=self._len(v))
        ]
        return out[0] if names == [name] else np.array(out)

    def outputs(self, types: tuple[str, ...]) -> list:
        return [e for e in self.elements if e.causality == "output" and e.type in types]

    def start_values(self, causality: str = "parameter") -> dict:
        """As `Slave.start_values`, over the elements."""
        out: dict = {}
        for e in self.elements:
            if e.causality != causality or e.start is None:
                continue
            b, i = split_name(e.name)
            if i:
                out.setdefault(b, {})[i] = _typed(e, e.start)
            else:
                out[e.name] = _typed(e, e.start)
        return {k: ([v[i] for i in sorted(v)] if isinstance(v, dict) else v) for k, v in out.items()}
