"""Two builds of one commit give byte-identical .fmu files (so an FMU can be audited against
its commit): the committed HEAD is cloned into a different directory and its FMUs are built
there, into a target directory of their own.

What is rebuilt, and why: this checks that OUR crate's output is reproducible. The clone's
target directory starts as a copy of the release build directories of this checkout
(`target/release`, `target/<triple>/release`), so cargo finds every dependency fresh (Cargo.lock
pins them; their fingerprints do not depend on the checkout's path) and recompiles only
`odin-fmu` itself, from the clone's sources, for each platform, then links and packages. The
packager is this checkout's `target/debug/fmu-build`, run with `--root <clone>`. That costs one
release build of the crate per platform instead of every dependency from nothing, plus
fmu-build's own dev build (about 170 s before, on the 2-core machine).
"""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]
# Both standards: dist/<id>.fmu (FMI 2.0) and dist/fmi3/<id>.fmu (FMI 3.0, aarch64 binary included).
FILES = [f"{m}.fmu" for m in FMUS] + [f"fmi3/{m}.fmu" for m in FMUS]
# What the FMUs are built from (odin_fmu.paths.fmu_sources, as git pathspecs).
SOURCES = ["Cargo.toml", "Cargo.lock", "build.rs", "src", "fmu-build", "modelDescription"]
# The release build directories whose dependencies the clone reuses (those that exist).
RELEASE_DIRS = [
    "release",
    *(
        f"{t}/release"
        for t in ("x86_64-unknown-linux-gnu", "x86_64-pc-windows-gnu", "aarch64-unknown-linux-gnu")
    ),
]
# What the release directories hold that the FMU build does not need.
SKIP = shutil.ignore_patterns("examples", "incremental")


def seeded_target(tmp: Path) -> Path:
    """A target directory holding copies of this checkout's release build directories."""
    target = tmp / "target"
    for d in RELEASE_DIRS:
        src = ROOT / "target" / d
        if src.is_dir():
            shutil.copytree(src, target / d, symlinks=True, ignore=SKIP)
    return target


def test_a_second_build_in_another_directory_is_byte_identical(dist, tmp_path):
    fmu_build = ROOT / "target" / "debug" / "fmu-build"
    if not fmu_build.is_file():
        pytest.fail(
            f"no {fmu_build}: scripts/test builds it before pytest (cargo build --locked -p fmu-build)",
            pytrace=False,
        )
    # Uncommitted changes to what the FMUs are built from (other files do not matter here).
    dirty = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no", "--", *SOURCES],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    # cargo-zigbuild and zig are in this checkout's .venv (the clone has none).
    env = dict(
        os.environ,
        CARGO_TARGET_DIR=str(seeded_target(tmp_path)),
        PATH=os.pathsep.join([str(ROOT / ".venv" / "bin"), os.environ.get("PATH", "")]),
    )
    build = [str(fmu_build), "--root", str(clone)]
    r = subprocess.run(build, cwd=clone, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    for m in FILES:
        a = (dist / m).read_bytes()
        b = (clone / "dist" / m).read_bytes()
        if dirty:
            # A work tree with uncommitted changes to the sources cannot be compared with its HEAD.
            continue
        assert a == b, f"{m} differs between two builds of one commit"
    # Always: two packagings in the clone are identical (fixed order, times, permissions).
    first = {m: (clone / "dist" / m).read_bytes() for m in FILES}
    subprocess.run(build, cwd=clone, env=env, check=True, capture_output=True)
    for m in FILES:
        assert (clone / "dist" / m).read_bytes() == first[m]
