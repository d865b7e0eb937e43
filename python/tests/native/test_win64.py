"""The win64 binary of each .fmu (binaries/win64/<id>.dll, built by fmu-build for
x86_64-pc-windows-gnu with Debian's mingw-w64): exactly the 44 fmi2* exports, only system DLLs
imported, no link time in the header, and the 100 s closed loop run by a mingw build of host.c
under wine giving linux64's trajectory.

Needs the Rust target x86_64-pc-windows-gnu and the Debian packages gcc-mingw-w64-x86-64 and
wine64 (scripts/setup installs all three). When any is missing these tests FAIL and say what is
missing: they never skip. Wine runs in a private prefix under pytest's temporary directory,
created on its first start without the Mono and Gecko installers, with WINEDEBUG=-all: this
module took 11 s here, prefix creation included."""

import csv
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

HERE = Path(__file__).parent
FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]
LOOP = FMUS[:2]  # host.c's closed loop: plant and controller
TARGET = "x86_64-pc-windows-gnu"
MINGW_GCC = "x86_64-w64-mingw32-gcc"
MINGW_OBJDUMP = "x86_64-w64-mingw32-objdump"
# What a win64 DLL built by rustc's -gnu target may import: DLLs of every Windows 10 and 11
# (no libgcc_s, no libwinpthread: both are linked statically).
SYSTEM_DLLS = {
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
}
# The two trajectories differ only by the platforms' libm (sin, cos, ... of glibc and msvcrt).
TOLERANCE = 1e-12


def why_no_win64_build():
    """The checks of fmu-build/src/win64.rs: why fmu-build packaged linux64 only, or None."""
    sysroot = subprocess.run(
        ["rustc", "--print", "sysroot"], capture_output=True, text=True, check=False
    ).stdout.strip()
    if not (Path(sysroot) / "lib" / "rustlib" / TARGET / "lib").is_dir():
        return (
            f"the Rust target {TARGET} is not installed "
            f"(`rustup target add {TARGET}`, which scripts/setup runs)"
        )
    linker = os.environ.get("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", MINGW_GCC)
    if shutil.which(linker) is None:
        return (
            f"the mingw-w64 linker {linker} was not found "
            "(Debian package gcc-mingw-w64-x86-64, which scripts/setup installs)"
        )
    return None


def win64_dll(dist, model, tmp):
    """The archive's win64 DLL written to tmp, and its model description; fails, saying why,
    if absent."""
    with zipfile.ZipFile(dist / f"{model}.fmu") as z:
        name = f"binaries/win64/{model}.dll"
        if name not in z.namelist():
            why = (
                why_no_win64_build()
                or "dist/ was built before fmu-build made win64 binaries (rebuild: cargo run -p fmu-build)"
            )
            pytest.fail(f"{model}.fmu has no {name}: fmu-build builds linux64 only when {why}", pytrace=False)
        dll = tmp / f"{model}.dll"
        dll.write_bytes(z.read(name))
        so = tmp / f"{model}.so"
        so.write_bytes(z.read(f"binaries/linux64/{model}.so"))
        md = ET.fromstring(z.read("modelDescription.xml"))
    return dll, so, md


def need(program, package):
    path = shutil.which(program)
    if path is None:
        pytest.fail(
            f"{program} not found: Debian package {package} (scripts/setup installs it)", pytrace=False
        )
    return path


def wine():
    # Debian's wine64 package puts the loader in /usr/lib/wine only; the `wine` package adds /usr/bin/wine.
    for candidate in ("wine64", "/usr/lib/wine/wine64", "wine"):
        path = shutil.which(candidate)
        if path:
            return path
    pytest.fail("wine not found: Debian package wine64 (scripts/setup installs it)", pytrace=False)


def pe_dump(dll):
    return subprocess.run(
        [need(MINGW_OBJDUMP, "binutils-mingw-w64-x86-64"), "-p", str(dll)],
        capture_output=True,
        text=True,
        check=True,
    ).stdout


def pe_exports(dump):
    lines = dump.split("[Ordinal/Name Pointer] Table", 1)[1].splitlines()[1:]
    names = []
    for line in lines:
        if not line.strip():
            break
        names.append(line.split()[-1])
    return sorted(names)


@pytest.mark.parametrize("model", FMUS)
def test_win64_dll_exports_the_fmi2_and_fmi3_functions_and_imports_only_system_dlls(dist, model, tmp_path):
    dll, so, _ = win64_dll(dist, model, tmp_path)
    dump = pe_dump(dll)
    assert (
        "file format pei-x86-64"
        in subprocess.run([MINGW_OBJDUMP, "-f", str(dll)], capture_output=True, text=True, check=True).stdout
    )
    exports = pe_exports(dump)
    linux = sorted(
        line.split()[-1]
        for line in subprocess.run(
            ["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True
        ).stdout.splitlines()
        if line.strip()
    )
    assert len(exports) == 44 + 75, exports[:40]  # fmi2: 34 and the 10 of Model Exchange
    assert all(e.startswith(("fmi2", "fmi3")) for e in exports), exports[:40]
    assert exports == linux, "the same 44 + 75 functions as linux64"
    imports = {
        line.split("DLL Name:")[1].strip().lower() for line in dump.splitlines() if "DLL Name:" in line
    }
    assert imports <= SYSTEM_DLLS, f"imports beyond Windows' own DLLs: {sorted(imports - SYSTEM_DLLS)}"
    # build.rs links with --no-insert-timestamp: a link time in the header would make every build differ.
    header_time = next(line for line in dump.splitlines() if line.startswith("Time/Date"))
    assert "1970" in header_time, header_time


def test_one_dll_serves_all_three_fmus(dist, tmp_path):
    """The guidance FMU's DLL is the very DLL the wine closed loop below runs."""
    dlls = [win64_dll(dist, m, tmp_path)[0].read_bytes() for m in FMUS]
    assert dlls[0] == dlls[1] == dlls[2]


def wine_host(win, exe, *defines):
    """host.c built with mingw as win/exe (with `defines`, e.g. -DFMI3), the bcryptprimitives.dll
    stand-in beside it, and the environment of a private wine prefix to run it in."""
    gcc = need(MINGW_GCC, "gcc-mingw-w64-x86-64")
    # Mingw's own printf, not msvcrt's: %.17g then prints the shortest exact digits, as glibc does.
    subprocess.run(
        [
            gcc,
            *defines,
            "-O1",
            "-Wall",
            "-Werror",
            "-D__USE_MINGW_ANSI_STDIO=1",
            "-o",
            str(win / exe),
            str(HERE / "host.c"),
        ],
        check=True,
    )
    # The stand-in for bcryptprimitives.dll that wine 8.0 lacks (python/tests/native/wine/): for this
    # test host only, beside its .exe, never in a .fmu.
    subprocess.run(
        [
            gcc,
            "-O2",
            "-Wall",
            "-Werror",
            "-shared",
            "-o",
            str(win / "bcryptprimitives.dll"),
            str(HERE / "wine" / "bcryptprimitives.c"),
            "-ladvapi32",
        ],
        check=True,
    )
    return dict(
        os.environ,
        WINEPREFIX=str(win / "wineprefix"),
        WINEARCH="win64",
        WINEDEBUG="-all",
        WINEDLLOVERRIDES="mscoree,mshtml=",
    )


def read_csv(path):
    return [[float(x) for x in row] for row in csv.reader(path.open())]


def test_win64_closed_loop_under_wine_equals_linux64(dist, tmp_path):
    """host.c built with mingw loads both DLLs under wine and runs the 100 s closed loop; the
    trajectory (t, eta) equals that of host.c built with gcc on the linux64 libraries."""
    (tmp_path / "win").mkdir()
    (tmp_path / "lin").mkdir()
    args = {}
    for m in LOOP:
        _, so, md = win64_dll(dist, m, tmp_path / "win")
        so.replace(tmp_path / "lin" / so.name)
        args[m] = md.get("guid")
    env = wine_host(tmp_path / "win", "host.exe")
    lin_exe = tmp_path / "lin" / "host"
    subprocess.run(
        ["gcc", "-O1", "-Wall", "-Werror", "-o", str(lin_exe), str(HERE / "host.c"), "-ldl"], check=True
    )

    def host_args(prefix, ext):
        return [
            f"{prefix}{LOOP[0]}.{ext}",
            args[LOOP[0]],
            f"{prefix}{LOOP[1]}.{ext}",
            args[LOOP[1]],
            "100",
            "eta.csv",
        ]

    lin = subprocess.run(
        [str(lin_exe)] + host_args("./", "so"),
        cwd=tmp_path / "lin",
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert lin.returncode == 0, lin.stdout + lin.stderr

    win = subprocess.run(
        [wine(), "host.exe"] + host_args(".\\", "dll"),
        cwd=tmp_path / "win",
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert win.returncode == 0, win.stdout + win.stderr[-4000:]
    assert "errors logged: 0" in win.stdout and "errors logged: 0" in lin.stdout

    a, b = read_csv(tmp_path / "lin" / "eta.csv"), read_csv(tmp_path / "win" / "eta.csv")
    assert len(a) == len(b) == 10000
    assert [r[0] for r in a] == [r[0] for r in b], "the same time grid"
    diff = max(abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra[1:], rb[1:]))
    print(f"win64 under wine vs linux64, 100 s closed loop: max |eta difference| = {diff:.3g}")
    assert diff <= TOLERANCE, f"max |eta_win64 - eta_linux64| = {diff:.3g}"
