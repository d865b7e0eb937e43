"""A native C master runs the closed loop through dlopen'ed FMU binaries: the C ABI as a C host
sees it (variadic logger included), and under valgrind memcheck with no error and no byte lost."""

import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]

HERE = Path(__file__).parent


def unpack(dist, tmp, model):
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        so = tmp / f"{model}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model}.so"))
        md = ET.fromstring(z.read("modelDescription.xml"))
    return so, md


def vr(md, name):
    return int(next(v for v in md.iter("ScalarVariable") if v.get("name") == name).get("valueReference"))


@pytest.fixture(scope="module")
def host(dist, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("native")
    exe = tmp / "host"
    subprocess.run(
        ["gcc", "-O1", "-g", "-Wall", "-Werror", "-o", str(exe), str(HERE / "host.c"), "-ldl"], check=True
    )
    plant, pmd = unpack(dist, tmp, "OdinAuv")
    ctrl, cmd = unpack(dist, tmp, "RegionTrackingController")
    # host.c hard-codes the value references of docs/interface.md's variables; they must match.
    assert [vr(pmd, f"u[{i}]") for i in (1, 8)] == [0, 7]
    assert [vr(pmd, n) for n in ("eta[1]", "eta_meas[1]", "nu_meas[6]")] == [8, 20, 31]
    assert [vr(cmd, n) for n in ("eta_meas[1]", "nu_meas[6]", "u[1]", "u[8]")] == [0, 11, 12, 19]
    return [str(exe), str(plant), pmd.get("guid"), str(ctrl), cmd.get("guid")]


def test_closed_loop_from_a_c_host(host, tmp_path):
    r = subprocess.run(host + ["20", str(tmp_path / "eta.csv")], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "errors logged: 0" in r.stdout
    rows = (tmp_path / "eta.csv").read_text().splitlines()
    assert len(rows) == 2000


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is installed by scripts/setup")
def test_valgrind_memcheck_full_closed_loop_no_errors_no_leaks(host):
    cmd = (
        [
            "valgrind",
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect,possible",
            "--errors-for-leak-kinds=definite,indirect,possible",
            "--error-exitcode=9",
        ]
        + host
        + ["100"]
    )
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    log = r.stderr
    assert r.returncode == 0, log[-4000:]
    assert re.search(r"ERROR SUMMARY: 0 errors", log), log[-2000:]
    for kind in ("definitely", "indirectly", "possibly"):
        m = re.search(rf"{kind} lost: ([\d,]+) bytes", log)
        assert m is None or m.group(1) == "0", log[-2000:]
