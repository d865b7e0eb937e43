"""The closed loops and FMU states of `scripts/refs`, through the C API of the built FMUs.

Loads each `.fmu`'s Linux binary with ctypes (no Rust path and no Python master of the project
is involved, so the same script measures the tree before and after a refactoring) and prints one
line per measurement: `name sha256`.

- `traj/fmi{2,3}/case{1,2}/method{1..4}`: plant and controller coupled as in docs/interface.md,
  the models' default experiment (0 to 100 s at 0.01 s), every Real (Float64) the two FMUs
  have, at every communication point, hashed as little-endian doubles;
- `traj/fmi{2,3}/guided`: the same with the guidance FMU feeding the controller (`reference = 2`);
- `state/fmi{2,3}/<model>`: the serialized FMU state of each instance of the method-1, Case-1
  loop (the guidance's of the guided loop) after 50 steps.

Usage: python scripts/refs_run.py DIST (DIST/<id>.fmu is FMI 2.0, DIST/fmi3/<id>.fmu FMI 3.0).
"""

import ctypes as C
import hashlib
import struct
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

MODELS = ("OdinAuv", "RegionTrackingController", "OdinGuidance")
# Case 2's controller parameters (doi 10.3390/jmse11112119, Section 4.1), as the Python master
# sets them over the FMU's start values.
CASE2 = dict(rho_final=0.2, rho_init=1.2, theta_t=0.1, epsilon=0.4, k1=1.5, k2=5.0)
WIRING = (("eta_meas", "eta_meas"), ("nu_meas", "nu_meas"))
REFERENCE = (("eta_d", "eta_d_in"), ("eta_d_dot", "eta_d_dot_in"), ("eta_d_ddot", "eta_d_ddot_in"))
STATE_AFTER = 50


class Callbacks(C.Structure):
    """`fmi2CallbackFunctions` with no logger (the FMUs then log nothing)."""

    _fields_ = [(n, C.c_void_p) for n in ("logger", "alloc", "free", "step_finished", "env")]


class Fmu:
    """One model of one standard: its library, its variables by base name, its experiment."""

    def __init__(self, path: Path, std: int, tmp: Path):
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
            so = next(
                n
                for n in z.namelist()
                if n.startswith("binaries/") and n.endswith(".so") and ("linux64" in n or "x86_64-linux" in n)
            )
            target = tmp / f"fmi{std}-{path.stem}.so"
            target.write_bytes(z.read(so))
        self.std, self.id = std, path.stem
        self.lib = C.CDLL(str(target))
        self.token = root.get("guid") if std == 2 else root.get("instantiationToken")
        exp = root.find("DefaultExperiment")
        self.stop, self.step = float(exp.get("stopTime")), float(exp.get("stepSize"))
        # base name -> blocks (value reference, number of values): an FMI 2.0 vector and an FMI
        # 3.0 vector of mixed units are scalars `x[i]`, an FMI 3.0 array one block.
        self.vars: dict[str, list[tuple[int, int]]] = {}
        self.types: dict[str, str] = {}
        self.reals: list[tuple[int, int]] = []  # the blocks of every Real
        variables = root.iter("ScalarVariable") if std == 2 else root.find("ModelVariables")
        for v in variables:
            vr, name = int(v.get("valueReference")), v.get("name")
            if v.get("causality") == "independent":
                continue
            ty = next(iter(v)).tag if std == 2 else v.tag
            dim = v.find("Dimension")
            n = int(dim.get("start")) if dim is not None else 1
            base = name.split("[")[0]
            self.vars.setdefault(base, []).append((vr, n))
            self.types[base] = ty
            if ty in ("Real", "Float64"):
                self.reals.append((vr, n))

    def fn(self, name: str):
        return getattr(self.lib, f"fmi{self.std}{name}")


def check(status: int, what: str):
    if status > 1:
        raise SystemExit(f"refs_run: {what} returned status {status}")


class Instance:
    def __init__(self, fmu: Fmu, params: dict):
        self.f = fmu
        name = f"{fmu.id}-refs".encode()
        if fmu.std == 2:
            self.cb = Callbacks()
            inst = fmu.fn("Instantiate")
            inst.restype = C.c_void_p
            inst.argtypes = [C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, C.c_void_p, C.c_int, C.c_int]
            self.c = inst(name, 1, fmu.token.encode(), None, C.addressof(self.cb), 0, 0)
        else:
            inst = fmu.fn("InstantiateCoSimulation")
            inst.restype = C.c_void_p
            inst.argtypes = [
                C.c_char_p,
                C.c_char_p,
                C.c_char_p,
                C.c_uint8,
                C.c_uint8,
                C.c_uint8,
                C.c_uint8,
                C.c_void_p,
                C.c_size_t,
                C.c_void_p,
                C.c_void_p,
                C.c_void_p,
            ]
            self.c = inst(name, fmu.token.encode(), None, 0, 0, 0, 0, None, 0, None, None, None)
        if not self.c:
            raise SystemExit(f"refs_run: cannot instantiate {fmu.id} (FMI {fmu.std})")
        self.c = C.c_void_p(self.c)
        d = C.c_double
        if fmu.std == 2:
            check(fmu.fn("SetupExperiment")(self.c, 0, d(0.0), d(0.0), 0, d(0.0)), "setup")
            check(fmu.fn("EnterInitializationMode")(self.c), "enter")
        else:
            check(fmu.fn("EnterInitializationMode")(self.c, 0, d(0.0), d(0.0), 0, d(0.0)), "enter")
        for k, v in params.items():
            self.set(k, v)
        check(fmu.fn("ExitInitializationMode")(self.c), "exit")

    def set(self, base: str, value):
        blocks = self.f.vars[base]
        vals = value if isinstance(value, (list, tuple)) else [value]
        vr, n = [b[0] for b in blocks], sum(b[1] for b in blocks)
        assert len(vals) == n, (base, n)
        if self.f.types[base] in ("Real", "Float64"):
            arr, fn = (C.c_double * n)(*vals), "SetReal" if self.f.std == 2 else "SetFloat64"
        else:
            arr = (C.c_int32 * n)(*vals)
            fn = "SetInteger" if self.f.std == 2 else "SetInt32"
        vra = (C.c_uint32 * len(vr))(*vr)
        args = (self.c, vra, C.c_size_t(len(vr)), arr) + (() if self.f.std == 2 else (C.c_size_t(n),))
        check(self.f.fn(fn)(*args), f"set {base}")

    def get_reals(self, blocks) -> list[float]:
        vr, n = [b[0] for b in blocks], sum(b[1] for b in blocks)
        out, vra = (C.c_double * n)(), (C.c_uint32 * len(vr))(*vr)
        if self.f.std == 2:
            check(self.f.fn("GetReal")(self.c, vra, C.c_size_t(len(vr)), out), "get")
        else:
            check(self.f.fn("GetFloat64")(self.c, vra, C.c_size_t(len(vr)), out, C.c_size_t(n)), "get")
        return list(out)

    def get(self, base: str) -> list[float]:
        return self.get_reals(self.f.vars[base])

    def all_reals(self) -> list[float]:
        return self.get_reals(self.f.reals)

    def do_step(self, t: float, h: float):
        d = C.c_double
        if self.f.std == 2:
            check(self.f.fn("DoStep")(self.c, d(t), d(h), 1), f"{self.f.id} step at {t}")
        else:
            b, t_last = (C.c_uint8 * 3)(), C.c_double()
            s = self.f.fn("DoStep")(
                self.c, d(t), d(h), 1, C.byref(b, 0), C.byref(b, 1), C.byref(b, 2), C.byref(t_last)
            )
            check(s, f"{self.f.id} step at {t}")

    def state(self) -> str:
        s, size = C.c_void_p(), C.c_size_t()
        u = "state" if self.f.std == 2 else "State"
        names = [f"GetFMU{u}", f"SerializedFMU{u}Size", f"SerializeFMU{u}", f"FreeFMU{u}"]
        get, size_of, ser, free = (self.f.fn(n) for n in names)
        check(get(self.c, C.byref(s)), "get state")
        check(size_of(self.c, s, C.byref(size)), "state size")
        buf = (C.c_uint8 * size.value)()
        check(ser(self.c, s, buf, size), "serialize")
        check(free(self.c, C.byref(s)), "free state")
        return hashlib.sha256(bytes(buf)).hexdigest()

    def free(self):
        self.f.fn("FreeInstance")(self.c)


def closed_loop(fmus: dict, ctrl_params: dict, guided: bool, states: dict | None) -> str:
    plant = Instance(fmus["OdinAuv"], {})
    ctrl = Instance(fmus["RegionTrackingController"], ctrl_params)
    guide = Instance(fmus["OdinGuidance"], {}) if guided else None
    h, stop = plant.f.step, plant.f.stop
    n = int(stop / h + 1e-9)
    digest = hashlib.sha256()
    for k in range(n + 1):
        t = k * h
        if guide:
            for out, into in REFERENCE:
                ctrl.set(into, guide.get(out))
        for out, into in WIRING:
            ctrl.set(into, plant.get(out))
        plant.set("u", ctrl.get("u"))
        row = plant.all_reals() + ctrl.all_reals() + (guide.all_reals() if guide else [])
        digest.update(struct.pack(f"<{len(row)}d", *row))
        if k == STATE_AFTER and states is not None:
            for inst in (plant, ctrl, guide):
                if inst:
                    states[inst.f.id] = inst.state()
        if k == n:
            break
        for inst in (plant, ctrl, guide):
            if inst:
                inst.do_step(t, h)
    for inst in (plant, ctrl, guide):
        if inst:
            inst.free()
    return digest.hexdigest()


def main():
    dist = Path(sys.argv[1])
    with tempfile.TemporaryDirectory() as tmp:
        for std in (2, 3):
            sub = dist if std == 2 else dist / "fmi3"
            fmus = {m: Fmu(sub / f"{m}.fmu", std, Path(tmp)) for m in MODELS}
            states: dict = {}
            for case in (1, 2):
                for method in (1, 2, 3, 4):
                    params = dict(method=method, **(CASE2 if case == 2 else {}))
                    keep = states if (case, method) == (1, 1) else None
                    print(
                        f"traj/fmi{std}/case{case}/method{method} {closed_loop(fmus, params, False, keep)}",
                        flush=True,
                    )
            guided_states: dict = {}
            guided = closed_loop(fmus, dict(reference=2), True, guided_states)
            print(f"traj/fmi{std}/guided {guided}", flush=True)
            states["OdinGuidance"] = guided_states["OdinGuidance"]
            for m in MODELS:
                print(f"state/fmi{std}/{m} {states[m]}")


if __name__ == "__main__":
    main()
