"""One Co-Simulation FMU for a fast master, whichever standard: `BaseSlave` is what the master
(`odin_fmu.master.CoSim`) talks to; `odin_fmu.slave2.Slave2` (FMI 2.0) and
`odin_fmu.slave3.Slave3` (FMI 3.0) are its two equal sides, as fmpy has `_FMU` with `_FMU2`
and `_FMU3` beside each other.

    from odin_fmu.slave import open_slave
    s = open_slave("dist/OdinAuv.fmu", "plant")      # Slave2 or Slave3, from the model description
    s.size("u_s")                                    # 8, in either standard
    s.initialize({"noise_seed": 3, "eta0": [0, 0, 0, 0, 0, 0.1]}, start=0.0, stop=100.0)
    s.get("u_s")                                     # an array of 8; s.get("rho") a float
    block = s.block([s.var("eta_meas"), s.var("nu_meas")])
    q = s.port("get_real", block)                    # one foreign call, bound once
    q.values.value = row_address; status = q.fn(*q.args)

What the base holds, for both standards: the model description (read with fmpy), the
variables by name (`Var`), typed get and set by name (a scalar, or an array), the start
values, the initialisation with fmpy's `apply_start_values`, the stepping loop's bound calls
(`Port`, `Block`), reset and free, and the FMU's own words (`log`, `last_messages`) for every
error it raises. What each standard adds: its fmpy class and instantiation with a logger bound
to this instance, its typed getters and setters, the arguments of its get/set/step functions,
and its order of the initialisation calls.

Names. A `Var` is what the master and the records call one variable: `u`, `u_s`, `eta`, `rho`.
In FMI 2.0 `u` is the eight scalars `u[1]`..`u[8]` (structured names, 1-based); in FMI 3.0 `u`
is one array variable with 8 elements, while `eta` is six scalars `eta[1]`..`eta[6]` (each with
its unit). A Var knows its value references (FMI 2.0: one per element; FMI 3.0: one per FMI
variable) and its number of values, so a `Block` of Vars is the value-reference array of one
get/set call and the values' layout in the record: FMI 3.0 arrays stay arrays.

Start values: `apply_start_values` (fmpy.simulation, 0.3.32) sets them where it does the job
(the setter per type, an FMI 3.0 array whole, units, the settable filter of each phase). Where
it falls short, measured on our FMUs, `BaseSlave._fmi_values` works first: it knows only the
FMI variables' own names and hands any other back unset, without a word (FMI 2.0's `u` as one
name, or a typo); it hands an FMI 3.0 array's element back unset too (`u[3]` of the array `u`:
here merged into the array's start values, which is then set whole); it reads Boolean text
only as "true"/"false" ("1" raises a bare `Exception`; here "1"/"0" as well, as the command
line passes them); and a wrong count or Boolean raises a bare `Exception` (here a `ValueError`
naming the variable, before any call).
"""

from __future__ import annotations

import atexit
import ctypes
import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.simulation import apply_start_values, settable_in_initialization_mode, settable_in_instantiated

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]

KINDS = {
    "Real": "Real",
    "Float64": "Real",
    "Float32": "Real",
    "Integer": "Integer",
    "Int8": "Integer",
    "UInt8": "Integer",
    "Int16": "Integer",
    "UInt16": "Integer",
    "Int32": "Integer",
    "UInt32": "Integer",
    "Int64": "Integer",
    "UInt64": "Integer",
    "Boolean": "Boolean",
    "String": "String",
    "Enumeration": "Enumeration",
}
"""FMI type -> the kind of value a `Var` holds (Real, Integer, Boolean, String, Enumeration),
the same words for both standards."""


class CoSimError(RuntimeError):
    """An FMU returned Discard, Error or Fatal. Raised during a run, it carries `t` (the time of
    the failing call) and `result`: the record up to that point."""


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


_ARRAY = re.compile(r"^(.*)\[(\d+)\]$")
UNTYPED = ctypes.CFUNCTYPE(ctypes.c_int)
"""An FMI function returning its status whose arguments are passed as the ctypes objects given."""


def split_name(name: str) -> tuple[str, int]:
    """`'u[3]'` -> `('u', 3)`; a scalar `'rho'` -> `('rho', 0)`."""
    m = _ARRAY.match(name)
    return (m.group(1), int(m.group(2))) if m else (name, 0)


def typed(kind: str, x):
    """`x` (a number, a bool or text) as the Python value of a `Var` of this kind."""
    if kind == "Real":
        return float(x)
    if kind in ("Integer", "Enumeration"):
        return int(x)
    if kind == "Boolean":
        if isinstance(x, str):
            if x.strip().lower() not in ("true", "false", "1", "0"):
                raise ValueError(f"{x!r} is not a Boolean (true, false, 1, 0)")
            return x.strip().lower() in ("true", "1")
        return bool(x)
    return x


def _count(v) -> int:
    return int(np.prod(v.shape)) if getattr(v, "shape", None) else 1


def _starts(v, kind: str) -> list | None:
    if v.start is None:
        return None
    texts = str(v.start).split() if v.shape and kind != "String" else [v.start]
    return [typed(kind, s) for s in texts]


@dataclass(frozen=True)
class Var:
    """One variable as the master names it (see the module doc): `size` values behind the
    value references `vrs`, from the FMI variables `fmi` (in element order)."""

    name: str
    type: str  # a KINDS value
    causality: str
    variability: str
    initial: str | None
    size: int
    vrs: tuple[int, ...]
    scalar: bool  # one scalar FMI variable of this very name (no index, no dimensions)
    start: tuple | None = None  # typed, one per value
    declaredType: object = None
    min: object = None
    max: object = None
    fmi: tuple = field(default=(), repr=False)

    def element_names(self) -> list[str]:
        """`['rho']`, or `['u[1]', ..., 'u[8]']`: the names of the values, 1-based."""
        return [self.name] if self.scalar else [f"{self.name}[{i}]" for i in range(1, self.size + 1)]


def variables_of(model_variables) -> dict[str, Var]:
    """The model description's variables (the independent time left out) as `Var`s by name:
    FMI 2.0's structured `x[1]..x[n]` and FMI 3.0's scalars `x[1]..x[n]` joined as `x`, an FMI
    3.0 array as itself."""
    groups: dict[str, list] = {}
    for v in model_variables:
        if v.causality == "independent":
            continue
        base, i = split_name(v.name)
        if v.shape or i == 0:
            base, i = v.name, 0
        groups.setdefault(base, []).append((i, v))
    out = {}
    for base, members in groups.items():
        members.sort(key=lambda m: m[0])
        fvs = tuple(v for _, v in members)
        first = fvs[0]
        kinds = {KINDS.get(v.type, v.type) for v in fvs}
        if len(kinds) != 1 or len({(v.causality, v.variability) for v in fvs}) != 1:
            raise ValueError(f"{base}: its elements differ in type or causality")
        kind = kinds.pop()
        starts = [_starts(v, kind) for v in fvs]
        out[base] = Var(
            name=base,
            type=kind,
            causality=first.causality,
            variability=first.variability,
            initial=first.initial,
            size=sum(_count(v) for v in fvs),
            vrs=tuple(v.valueReference for v in fvs),
            scalar=len(fvs) == 1 and not first.shape and members[0][0] == 0,
            start=None if any(s is None for s in starts) else tuple(x for s in starts for x in s),
            declaredType=first.declaredType,
            min=first.min,
            max=first.max,
            fmi=fvs,
        )
    return out


class Port:
    """One call of the stepping loop with its arguments made once: `fn(*args)` returns the
    status. `values` (a `c_void_p`, one of `args`) is where the values are read from or
    written to: the caller sets `values.value` to a record row's address before each call.
    `t` (a `c_double` in a step's `args`) is the communication point, set likewise."""

    __slots__ = ("fn", "args", "values", "t")

    def __init__(self, fn, args: tuple, values=None, t=None):
        self.fn, self.args, self.values, self.t = fn, args, values, t


class Block:
    """The Vars of one get or set call, `first` ones first: their value references in one
    array (`vr`, `m` of them) and their `n` values, each Var a contiguous slice of them."""

    def __init__(self, variables, first=()):
        by = {v.name: v for v in variables}
        order = [by[b] for b in first if b in by] + [v for v in variables if v.name not in first]
        self.vars, self.slices, n = order, {}, 0
        for v in order:
            self.slices[v.name] = (slice(n, n + v.size), v.scalar)
            n += v.size
        vrs = [r for v in order for r in v.vrs]
        self.n, self.m = n, len(vrs)
        self.vr = (ctypes.c_uint * max(self.m, 1))(*vrs)
        self.addr = ctypes.addressof(self.vr)

    def element_names(self) -> list[str]:
        return [e for v in self.vars for e in v.element_names()]

    def split(self, rec: np.ndarray) -> dict[str, np.ndarray]:
        """Record columns by Var: (rows,) for a scalar, (rows, size) otherwise."""
        return {b: (rec[:, s.start] if scalar else rec[:, s]) for b, (s, scalar) in self.slices.items()}


class BaseSlave:
    """One FMU: extracted once, instantiated once, reset between runs, with the stepping loop's
    calls bound once (`port`, `step_port`). A standard's side sets the class attributes and
    the methods marked "each standard"."""

    fmi_version = ""
    """"2.0" or "3.0": the model description's fmiVersion this side drives."""
    prefix = ""
    """The standard's prefix of the FMU's function names."""
    bool_dtype = np.int32
    """The record type of a Boolean output."""
    PORTS: dict[str, str] = {}
    """Port kind (get_real, set_real, get_bool) -> the FMU function."""

    def __init__(self, path: Path, instance_name: str, logging_on: bool = False):
        self.path = Path(path).resolve()
        self.unzipdir = _extract(self.path)
        self.md = read_model_description(self.unzipdir, validate=False)
        if self.md.fmiVersion != self.fmi_version:
            raise ValueError(
                f"{self.path.name}: FMI {self.md.fmiVersion}, not {self.fmi_version} "
                "(odin_fmu.slave.open_slave picks the side)"
            )
        self.variables = variables_of(self.md.modelVariables)
        self.fmi_variables = {v.name: v for v in self.md.modelVariables}
        """The model description's own variables by name (FMI 2.0 `u[3]`, FMI 3.0 `u`)."""
        self.instance_name, self.logging_on = instance_name, logging_on
        self.log: list[tuple[str, str, str]] = []  # (status, category, message)
        self.fmu = None
        self.state = "freed"
        self._instantiate()

    def _record(self, status: int, category: bytes | None, message: bytes | None) -> None:
        """One message of the FMU into `log` (each standard's logger calls this)."""
        s = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        self.log.append(
            (s, (category or b"").decode(errors="replace"), (message or b"").decode(errors="replace"))
        )

    # -- each standard
    def _instantiate(self) -> None:
        """Make `self.fmu` (the fmpy instance), `self.c` (the component pointer) and
        `self._untyped` (port function name -> UNTYPED), and set state "instantiated"."""
        raise NotImplementedError

    def _port_args(self, block: Block, values) -> tuple:
        """The get/set function's arguments for `block`, with the values at `values`."""
        raise NotImplementedError

    def step_port(self, h: float) -> Port:
        raise NotImplementedError

    def _initialize(self, values: dict, start: float, stop: float) -> None:
        """Set up the experiment, set `values` (FMI variable name -> value), initialise."""
        raise NotImplementedError

    def _get_values(self, var: Var) -> list:
        raise NotImplementedError

    def _set_values(self, var: Var, values: list) -> None:
        raise NotImplementedError

    def _after_reset(self) -> None:
        pass

    # -- variables
    def var(self, name: str) -> Var:
        try:
            return self.variables[name]
        except KeyError:
            raise KeyError(f"{self.md.modelName} has no variable {name!r}") from None

    def lookup(self, name: str) -> tuple[Var, int | None]:
        """(Var, None) for a Var's name; (Var, i) for its element `name[i]` (1-based)."""
        if name in self.variables:
            return self.variables[name], None
        base, i = split_name(name)
        v = self.variables.get(base)
        if v is None or not i or v.scalar or i > v.size:
            raise KeyError(f"{self.md.modelName} has no variable {name!r}")
        return v, i

    def size(self, name: str) -> int:
        return self.var(name).size

    def names(self, name: str) -> list[str]:
        """The element names of a Var: `['rho']`, `['u[1]', ..., 'u[8]']`."""
        return self.var(name).element_names()

    def outputs(self, types: tuple[str, ...]) -> list[Var]:
        return [v for v in self.variables.values() if v.causality == "output" and v.type in types]

    def block(self, variables, first=()) -> Block:
        """A `Block` of Vars (or their names)."""
        return Block([v if isinstance(v, Var) else self.var(v) for v in variables], first)

    def start_values(self, causality: str = "parameter") -> dict:
        """Start values of the Vars of this causality, typed: a scalar, or a list (a new dict)."""
        return {
            v.name: (v.start[0] if v.scalar else list(v.start))
            for v in self.variables.values()
            if v.causality == causality and v.start is not None
        }

    def get(self, name: str):
        """The value now: a scalar, or an array of the Var's values."""
        v = self.var(name)
        out = [typed(v.type, x) for x in self._get_values(v)]
        return out[0] if v.scalar else np.array(out)

    def set(self, name: str, value) -> None:
        """Set a Var (a scalar, or all its values) now, typed."""
        v = self.var(name)
        values = [value] if v.scalar else list(np.ravel(value))
        if len(values) != v.size:
            raise ValueError(f"{name}: {len(values)} values for {v.size}")
        self._set_values(v, [typed(v.type, x) for x in values])

    def _fmi_values(self, params: dict) -> dict:
        """`{'eta0': [..6], 'k1': 1.5, 'u_s[2]': 3}` -> FMI variable name -> typed value (a list
        for an FMI 3.0 array), for `apply_start_values` (see the module doc)."""
        out: dict = {}
        for name, value in params.items():
            v, i = self.lookup(name)
            if v.causality not in ("parameter", "input"):
                raise ValueError(f"{name} has causality {v.causality}: not settable")
            try:
                if i is None:
                    values = [value] if v.scalar else list(np.ravel(value))
                    if len(values) != v.size:
                        raise ValueError(f"{name}: {len(values)} values for {v.size} variables")
                    values = [typed(v.type, x) for x in values]
                else:
                    values = None
                    x = typed(v.type, value)
            except (TypeError, ValueError) as exc:
                raise ValueError(f"{name} = {value!r}: {exc}") from None
            pos = 0
            for fv in v.fmi:
                k = _count(fv)
                if i is None:
                    out[fv.name] = values[pos : pos + k] if fv.shape else values[pos]
                elif pos < i <= pos + k:
                    if fv.shape:  # an element of an FMI 3.0 array: the array whole
                        have = out.get(fv.name) or list(v.start[pos : pos + k])
                        have[i - 1 - pos] = x
                        out[fv.name] = have
                    else:
                        out[fv.name] = x
                pos += k
        return out

    def _apply(self, values: dict, settable) -> dict:
        """fmpy's apply_start_values on the FMU: the values not settable now are returned."""
        try:
            return apply_start_values(self.fmu, self.md, values, settable=settable)
        except FMICallException:
            raise
        except Exception as exc:  # fmpy raises Exception for a value it cannot convert
            raise ValueError(f"{self.md.modelName}: {exc}") from exc

    # -- the stepping loop's calls
    def port(self, kind: str, block: Block) -> Port:
        """`kind` ("get_real", "set_real" or "get_bool") of `block`, with the values at
        `Port.values`. Valid until the next reset or free."""
        values = ctypes.c_void_p()
        return Port(self._untyped[self.PORTS[kind]], self._port_args(block, values), values)

    # -- life cycle
    def initialize(self, params: dict, start: float, stop: float) -> None:
        """(Reset,) set up the experiment, set the parameters, initialise."""
        if self.state != "instantiated":
            self.reset()
        values = self._fmi_values(params)
        self.state = "error"  # until exitInitializationMode returns
        try:
            self._initialize(values, start, stop)
        except FMICallException as exc:
            raise CoSimError(f"{self.md.modelName}: {exc} with {params}: {self.last_messages()}") from exc
        self.state = "initialized"

    def _set_in_phases(self, values: dict, enter) -> None:
        """The values settable when instantiated, `enter()` (enterInitializationMode), the
        values settable only in initialisation mode; a value settable in neither is an error."""
        rest = self._apply(values, settable_in_instantiated)
        enter()
        left = self._apply(rest, settable_in_initialization_mode)
        if left:
            raise ValueError(f"{self.md.modelName}: {sorted(left)} cannot be set before initialisation")

    def reset(self) -> None:
        """Reset; after a fatal error (reset refused) free and instantiate again."""
        self.log.clear()
        try:
            self.fmu.reset()
        except FMICallException:
            self.free()
            self._instantiate()
        self.state = "instantiated"
        self._after_reset()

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


def slave_class(fmi: int | str):
    """The side of standard `fmi` (2 or 3)."""
    from .slave2 import Slave2
    from .slave3 import Slave3

    sides = {2: Slave2, 3: Slave3, "2.0": Slave2, "3.0": Slave3}
    if fmi not in sides:
        raise ValueError(f"fmi={fmi!r}: 2 or 3")
    return sides[fmi]


def open_slave(path, instance_name: str, logging_on: bool = False) -> BaseSlave:
    """The FMU at `path` on the side its model description's fmiVersion names."""
    version = read_model_description(_extract(Path(path).resolve()), validate=False).fmiVersion
    return slave_class(version)(path, instance_name, logging_on)
