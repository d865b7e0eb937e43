"""rust-fmi's `fmi-sim` 0.7.0 as a further independent importer, in Model Exchange (its one
solver, forward Euler) and Co-Simulation (docs/model-exchange.md, Tools). `scripts/setup --all`
installs it (`cargo install fmi-sim --version 0.7.0 --locked`).

What it runs agrees with fmpy: the FMI 2.0 plant in CS bit for bit, in ME with Euler at 1 ms as
fmpy's Euler does (within the Euler tolerance of the CS plant); the guidance, FMI 2.0 and 3.0, in
both interfaces exactly. It stops on the FMI 3.0 plant with `Error: Error`: its recorder reads one
value per value reference, and the FMU rightly refuses `nValues = 1` for an array (`u_s` has 8
elements). The last test pins that limit of the importer, so that a fixed `fmi-sim` shows."""

import csv
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

FMI_SIM = shutil.which("fmi-sim") or str(Path.home() / ".cargo" / "bin" / "fmi-sim")
STATES = [f"{b}[{i}]" for b in ("eta", "nu") for i in range(1, 7)]


@pytest.fixture(scope="module")
def fmi_sim():
    if not Path(FMI_SIM).is_file():
        pytest.fail(
            "no fmi-sim: `scripts/setup --all` installs it (cargo install fmi-sim --version 0.7.0 --locked)",
            pytrace=False,
        )
    return FMI_SIM


def run(fmi_sim, fmu, interface, tmp_path, *args):
    out = tmp_path / f"{Path(fmu).stem}-{interface}.csv"
    r = subprocess.run(
        [fmi_sim, "--model", str(fmu), "-o", str(out), interface, "-n", "0", "-f", "100", *args],
        capture_output=True,
        text=True,
        timeout=600,
    )
    return r, out


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = [n.strip() for n in rows[0]]
    return names, np.array([[float(x) for x in r] for r in rows[1:]])


def at(names, data, times, name):
    """The column `name` at `times`: the last row at each (after an event's update)."""
    idx = np.searchsorted(data[:, 0], times, side="right") - 1
    assert np.allclose(data[idx, 0], times, rtol=0, atol=1e-9)
    return data[idx, names.index(name)]


def test_fmi_sim_runs_the_fmi2_plant_in_both_interfaces_as_fmpy(fmi_sim, dist, tmp_path):
    fmu = dist / "OdinAuv.fmu"
    r, cs_csv = run(fmi_sim, fmu, "co-simulation", tmp_path, "--step", "0.01")
    assert r.returncode == 0, r.stderr[-2000:]
    r, me_csv = run(fmi_sim, fmu, "model-exchange", tmp_path, "--step", "0.001", "--output-interval", "0.01")
    assert r.returncode == 0, r.stderr[-2000:]
    kw = dict(stop_time=100.0, output_interval=0.01, output=STATES)
    ref_cs = simulate_fmu(str(fmu), fmi_type="CoSimulation", **kw)
    ref_me = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="Euler", step_size=1e-3, **kw)
    t = ref_cs["time"]
    (cn, cs), (mn, me) = table(cs_csv), table(me_csv)
    for name in STATES:
        assert np.array_equal(at(cn, cs, t, name), ref_cs[name]), name
        euler = at(mn, me, t, name)
        idx = np.searchsorted(ref_me["time"], t, side="right") - 1
        # measured: fmi-sim's Euler is fmpy's to the CSV's 17 digits, 1.1e-2 from CS
        assert np.max(np.abs(euler - ref_me[name][idx])) < 1e-12, name
        assert np.max(np.abs(euler - ref_cs[name])) < 4e-2, name


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_fmi_sim_runs_the_guidance_in_both_interfaces_exactly(fmi_sim, dist, tmp_path, standard):
    fmu = (dist / "fmi3" if standard == "fmi3" else dist) / "OdinGuidance.fmu"
    r, cs_csv = run(fmi_sim, fmu, "co-simulation", tmp_path, "--step", "0.01")
    assert r.returncode == 0, r.stderr[-2000:]
    r, me_csv = run(fmi_sim, fmu, "model-exchange", tmp_path, "--step", "0.01", "--output-interval", "0.01")
    assert r.returncode == 0, r.stderr[-2000:]
    (cn, cs), (mn, me) = table(cs_csv), table(me_csv)
    assert cn == mn and np.array_equal(cs, me)
    names = [f"eta_d[{i}]" for i in range(1, 4)] if standard == "fmi2" else None
    if names:
        ref = simulate_fmu(str(fmu), stop_time=100.0, output_interval=0.01, output=names)
        for n in names:
            assert np.array_equal(cs[:, cn.index(n)], ref[n]), n


@pytest.mark.parametrize("interface", ["model-exchange", "co-simulation"])
def test_fmi_sim_stops_on_the_fmi3_plant_reading_an_array_by_one_value(fmi_sim, dist, tmp_path, interface):
    r, _ = run(fmi_sim, dist / "fmi3" / "OdinAuv.fmu", interface, tmp_path, "--step", "0.01")
    assert r.returncode != 0 and "Error" in r.stderr, "fmi-sim now runs the FMI 3.0 plant: update the docs"
