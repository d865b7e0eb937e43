"""The base slave (odin_fmu.slave.BaseSlave) and its two sides, Slave2 (FMI 2.0) and Slave3
(FMI 3.0): one interface by name, FMI 3.0 arrays kept as arrays, start values through fmpy's
apply_start_values, and sides that know nothing of each other."""

import ast
from pathlib import Path

import numpy as np
import pytest

import odin_fmu
from odin_fmu import paths
from odin_fmu.master import CoSim
from odin_fmu.slave import BaseSlave, open_slave
from odin_fmu.slave2 import Slave2
from odin_fmu.slave3 import Slave3

PACKAGE = Path(odin_fmu.__file__).resolve().parent


def _fmus(dist, fmi):
    return paths.require_fmus(dist / "fmi3" if fmi == 3 else dist)


def _imports(module: str) -> set[str]:
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            out.add(("." * node.level) + (node.module or ""))
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_the_sides_are_siblings_and_the_master_speaks_through_the_base():
    assert ".slave2" not in _imports("slave3") and ".slave3" not in _imports("slave2")
    assert {".slave"} <= _imports("slave2") and {".slave"} <= _imports("slave3")
    assert not {".slave2", ".slave3", "fmpy.fmi2", "fmpy.fmi3"} & _imports("master")
    assert issubclass(Slave2, BaseSlave) and issubclass(Slave3, BaseSlave)
    assert Slave2.__mro__[1] is BaseSlave and Slave3.__mro__[1] is BaseSlave


@pytest.mark.parametrize("fmi, side", [(2, Slave2), (3, Slave3)])
def test_open_slave_picks_the_side_and_a_side_refuses_the_other_standard(dist, fmi, side):
    plant, _ = _fmus(dist, fmi)
    s = open_slave(plant, "plant")
    try:
        assert type(s) is side
    finally:
        s.free()
    other = Slave3 if side is Slave2 else Slave2
    with pytest.raises(ValueError, match=f"FMI {side.fmi_version}, not {other.fmi_version}"):
        other(plant, "plant")


def test_fmi3_arrays_stay_arrays_in_the_masters_blocks(dist):
    with CoSim(dist=dist, fmi=3) as c3, CoSim(dist=dist, fmi=2) as c2:
        u_s3, u_s2 = c3.plant.var("u_s"), c2.plant.var("u_s")
        assert (u_s3.size, len(u_s3.vrs)) == (8, 1) and (u_s2.size, len(u_s2.vrs)) == (8, 8)
        assert len(c3.ctrl.var("sigma_r").vrs) == 1 and c3.ctrl.size("sigma_r") == 6
        # one value reference per array in FMI 3.0, one per value in FMI 2.0; the same values
        assert c3.p_rest.m < c3.p_rest.n == c2.p_rest.n == c2.p_rest.m
        assert c3.c_real.m < c3.c_real.n == c2.c_real.n
        assert c3.p_u.m == 1 and c2.p_u.m == 8
        assert c3.p_rest.element_names() == c2.p_rest.element_names()
        r3, r2 = c3.run(case=1, stop=0.5), c2.run(case=1, stop=0.5)
        assert r3.u_s.shape == (51, 8) and np.array_equal(r3.u_s, r2.u_s)
        assert np.array_equal(c3.plant.get("u_s"), r3.u_s[-1]) and c3.plant.get("u_s").shape == (8,)


@pytest.mark.parametrize("fmi", [2, 3])
def test_get_and_set_by_name_take_a_scalar_or_an_array(dist, fmi):
    with CoSim(dist=dist, fmi=fmi) as cs:
        cs.run(case=1, stop=0.02)
        p, c = cs.plant, cs.ctrl
        assert isinstance(c.get("k1"), float) and isinstance(c.get("method"), int)
        assert isinstance(p.get("noise_enabled"), bool)
        u = np.arange(1.0, 9.0)
        p.set("u", u)
        assert np.array_equal(p.get("u"), u)
        with pytest.raises(ValueError, match="7 values for 8"):
            p.set("u", u[:7])
        with pytest.raises(KeyError, match="no variable 'nope'"):
            p.get("nope")


def test_both_sides_read_the_same_start_values(dist):
    for f2, f3 in zip(_fmus(dist, 2), _fmus(dist, 3)):
        s2, s3 = Slave2(f2, "a"), Slave3(f3, "b")
        try:
            for causality in ("parameter", "input"):
                assert s2.start_values(causality) == s3.start_values(causality)
            if "eta0" in s2.variables:
                assert (
                    s2.start_values()["eta0"] == list(s2.var("eta0").start) and len(s2.var("eta0").start) == 6
                )
        finally:
            s2.free()
            s3.free()


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("text, want", [("false", False), ("0", False), ("true", True), ("1", True)])
def test_boolean_text_is_read_as_its_value(dist, fmi, text, want):
    """`odin-fmu simulate --plant noise_enabled=false` passes the text; the FMI 2.0 slave once
    set bool("false"), that is true, so noise stayed on."""
    with CoSim(dist=dist, fmi=fmi) as cs:
        cs.run(case=1, stop=0.02, plant_params={"noise_enabled": text})
        assert cs.plant.get("noise_enabled") is want


@pytest.mark.parametrize("fmi", [2, 3])
def test_an_element_is_set_alone_the_rest_keep_their_start(dist, fmi):
    """`u[3]`: in FMI 2.0 a variable of its own; in FMI 3.0 an element of the array `u`, which
    apply_start_values can only set whole (the base merges it into the start values)."""
    plant, _ = _fmus(dist, fmi)
    s = open_slave(plant, "plant")
    try:
        s.initialize({"u[3]": 5.0, "eta0": [0.5, 0, 0, 0, 0, 0.25]}, 0.0, 1.0)
        want = list(s.var("u").start)
        want[2] = 5.0
        assert list(s.get("u")) == want
        assert list(s.get("eta0")) == [0.5, 0, 0, 0, 0, 0.25]
    finally:
        s.free()


@pytest.mark.parametrize("fmi", [2, 3])
def test_bad_parameters_are_refused_by_name(dist, fmi):
    plant, ctrl = _fmus(dist, fmi)
    c = open_slave(ctrl, "controller")
    try:
        with pytest.raises(ValueError, match="k1 = 'abc'"):
            c.initialize({"k1": "abc"}, 0.0, 1.0)
        with pytest.raises(ValueError, match="rho has causality output: not settable"):
            c.initialize({"rho": 1.0}, 0.0, 1.0)
        with pytest.raises(KeyError, match="no variable 'u\\[9\\]'"):
            c.initialize({"u[9]": 1.0}, 0.0, 1.0)
        c.initialize({"k1": 2.0}, 0.0, 1.0)  # still usable after the refusals
        assert c.get("k1") == 2.0
    finally:
        c.free()
    p = open_slave(plant, "plant")
    try:
        with pytest.raises(ValueError, match="eta0 = .*2 values for 6"):
            p.initialize({"eta0": [1.0, 2.0]}, 0.0, 1.0)
    finally:
        p.free()
