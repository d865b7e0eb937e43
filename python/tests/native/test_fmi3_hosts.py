"""The FMI 3.0 libraries from a C host (python/tests/native/host.c built with -DFMI3) on every platform
of the .fmu: x86_64 Linux natively, aarch64 Linux cross-built and run under qemu-user
(`qemu-aarch64 -L /usr/aarch64-linux-gnu`), x86_64 Windows under wine. The 100 s closed loop of
aarch64 is bit-identical to x86_64's, and x86_64's is bit-identical to the FMI 2.0 host's.

Needs the Debian packages gcc-aarch64-linux-gnu, libc6-dev-arm64-cross, qemu-user, and the
win64 ones of test_win64 (scripts/setup installs them all); a missing one FAILS the test, naming
it."""

import os
import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest
from test_win64 import HERE, TOLERANCE, need, read_csv, wine, wine_host

FMUS = ["OdinAuv", "RegionTrackingController"]
SYSROOT = "/usr/aarch64-linux-gnu"


def unpack(dist, tmp, platform, ext, fmi3=True):
    """Both libraries of `platform` into tmp, and their instantiation tokens (GUIDs)."""
    tmp.mkdir(exist_ok=True)
    tokens = []
    for m in FMUS:
        with zipfile.ZipFile(dist / ("fmi3" if fmi3 else "") / f"{m}.fmu") as z:
            (tmp / f"{m}.{ext}").write_bytes(z.read(f"binaries/{platform}/{m}.{ext}"))
            md = ET.fromstring(z.read("modelDescription.xml"))
        tokens.append(md.get("instantiationToken") if fmi3 else md.get("guid"))
    return tokens


def build_host(gcc, out):
    subprocess.run(
        [gcc, "-DFMI3", "-O1", "-Wall", "-Werror", "-o", str(out), str(HERE / "host.c"), "-ldl"], check=True
    )
    return str(out)


def run_host(cmd, cwd, tokens, ext, prefix="./", env=None, timeout=300):
    args = [f"{prefix}{FMUS[0]}.{ext}", tokens[0], f"{prefix}{FMUS[1]}.{ext}", tokens[1], "100", "eta.csv"]
    r = subprocess.run(
        cmd + args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout, check=False
    )
    assert r.returncode == 0, r.stdout + r.stderr[-4000:]
    assert "errors logged: 0" in r.stdout
    rows = (cwd / "eta.csv").read_text()
    assert len(rows.splitlines()) == 10000
    return rows


@pytest.fixture(scope="module")
def x86_64(dist, tmp_path_factory):
    """The FMI 3.0 closed loop on x86_64 Linux: the CSV text of (t, eta)."""
    tmp = tmp_path_factory.mktemp("fmi3_x86_64")
    tokens = unpack(dist, tmp, "x86_64-linux", "so")
    return run_host([build_host("gcc", tmp / "host3")], tmp, tokens, "so")


def test_fmi3_closed_loop_from_c_equals_the_fmi2_one_bitwise(dist, x86_64, tmp_path):
    tokens = unpack(dist, tmp_path, "linux64", "so", fmi3=False)
    subprocess.run(
        ["gcc", "-O1", "-Wall", "-Werror", "-o", str(tmp_path / "host"), str(HERE / "host.c"), "-ldl"],
        check=True,
    )
    assert run_host([str(tmp_path / "host")], tmp_path, tokens, "so") == x86_64


def test_aarch64_library_is_portable_and_exports_what_x86_64_does(dist, tmp_path):
    unpack(dist, tmp_path / "a", "aarch64-linux", "so")
    unpack(dist, tmp_path / "x", "x86_64-linux", "so")

    def readelf(so, *flags):
        return subprocess.run(
            ["readelf", "-W", *flags, str(so)], capture_output=True, text=True, check=True
        ).stdout

    def exports(so):
        return sorted(
            {
                line.split()[-1]
                for line in readelf(so, "--dyn-syms").splitlines()
                if " FUNC " in line and " GLOBAL " in line and " UND " not in line
            }
        )

    so = tmp_path / "a" / f"{FMUS[0]}.so"
    assert "AArch64" in readelf(so, "-h")
    versions = {
        tuple(int(x) for x in v.split(".")) for v in re.findall(r"GLIBC_([0-9.]+)", readelf(so, "-V"))
    }
    assert versions and max(versions) <= (2, 17), f"needs glibc {max(versions)}"
    assert "NODELETE" in readelf(so, "-d"), "linked with -z nodelete (fmpy dlcloses the library)"
    assert exports(so) == exports(tmp_path / "x" / f"{FMUS[0]}.so")


def test_aarch64_closed_loop_under_qemu_is_bit_identical_to_x86_64(dist, x86_64, tmp_path):
    gcc = need("aarch64-linux-gnu-gcc", "gcc-aarch64-linux-gnu")
    qemu = need("qemu-aarch64", "qemu-user")
    if not os.path.isdir(f"{SYSROOT}/lib"):
        pytest.fail(
            f"no {SYSROOT}/lib: Debian package libc6-dev-arm64-cross (scripts/setup installs it)",
            pytrace=False,
        )
    tokens = unpack(dist, tmp_path, "aarch64-linux", "so")
    host = build_host(gcc, tmp_path / "host3")
    rows = run_host([qemu, "-L", SYSROOT, host], tmp_path, tokens, "so", timeout=600)
    assert rows == x86_64, "aarch64 and x86_64 give the same bits"


def test_x86_64_windows_closed_loop_under_wine_equals_x86_64_linux(dist, x86_64, tmp_path):
    tokens = unpack(dist, tmp_path, "x86_64-windows", "dll")
    env = wine_host(tmp_path, "host3.exe", "-DFMI3")
    run_host([wine(), "host3.exe"], tmp_path, tokens, "dll", prefix=".\\", env=env)
    (tmp_path / "lin.csv").write_text(x86_64)
    a, b = read_csv(tmp_path / "lin.csv"), read_csv(tmp_path / "eta.csv")
    assert [r[0] for r in a] == [r[0] for r in b]
    diff = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra[1:], rb[1:]))
    assert diff <= TOLERANCE, diff
