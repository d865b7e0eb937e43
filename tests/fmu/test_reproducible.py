"""Two builds of one commit give byte-identical .fmu files (so an FMU can be audited against
its commit): the committed HEAD
is cloned into a different directory and built with its own target directory."""

import os
import subprocess
from pathlib import Path

from odin_fmu import paths

ROOT = Path(__file__).resolve().parents[2]
FMUS = ["OdinAuv", "RegionTrackingController", "OdinGuidance"]
# Both standards: dist/<id>.fmu (FMI 2.0) and dist/fmi3/<id>.fmu (FMI 3.0, aarch64 binary included).
FILES = [f"{m}.fmu" for m in FMUS] + [f"fmi3/{m}.fmu" for m in FMUS]


def test_a_second_build_in_another_directory_is_byte_identical(dist, tmp_path):
    dirty = subprocess.run(
        ["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True, text=True
    ).stdout
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    env = dict(os.environ, CARGO_TARGET_DIR=str(tmp_path / "target"))
    subprocess.run(
        [*paths.BUILD_COMMAND, "-q"], cwd=clone, env=env, check=True
    )
    for m in FILES:
        a = (dist / m).read_bytes()
        b = (clone / "dist" / m).read_bytes()
        if dirty:
            # A work tree with uncommitted changes cannot be compared with its HEAD.
            continue
        assert a == b, f"{m} differs between two builds of one commit"
    # Always: two packagings in the clone are identical (fixed order, times, permissions).
    first = {m: (clone / "dist" / m).read_bytes() for m in FILES}
    subprocess.run(
        [*paths.BUILD_COMMAND, "-q"], cwd=clone, env=env, check=True
    )
    for m in FILES:
        assert (clone / "dist" / m).read_bytes() == first[m]
