"""The hostile-host campaign (tests/hostile.rs: 10,000 random call sequences per FMU) under
valgrind memcheck: no invalid access, no use of uninitialised memory, nothing lost."""

import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
# scripts/test builds the three release test binaries before pytest (pytest never calls cargo) and
# writes their paths here: {"hostile": "/.../hostile-<hash>", "fmi3_c_api": ..., "me_c_api": ...}.
BINARIES = ROOT / "target" / "test-artifacts" / "valgrind-binaries.json"
BUILD = "cargo test --locked --release --no-run --test hostile --test fmi3_c_api --test me_c_api"


# (test binary, test filter, sequences per FMU): FMI 2.0's campaigns (Co-Simulation and Model
# Exchange), then FMI 3.0's (tests/fmi3_c_api.rs, hostile_host) and FMI 3.0 Model Exchange's
# (tests/me_c_api.rs), 10,000 sequences per FMU each.
CAMPAIGNS = [
    ("hostile", None, 10000),
    ("fmi3_c_api", "hostile_host", 10000),
    ("me_c_api", "hostile_host_fmi3_model_exchange", 10000),
]


def release_test_binary(name):
    """The path scripts/test recorded for the release test binary `name`; fails, saying how to
    make it, when it is not there."""
    try:
        exe = json.loads(BINARIES.read_text())[name]
    except (OSError, ValueError, KeyError):
        pytest.fail(
            f"no release test binary {name!r} recorded in {BINARIES}: scripts/test builds "
            f"it before pytest ({BUILD})",
            pytrace=False,
        )
    if not Path(exe).is_file():
        pytest.fail(f"{exe} (from {BINARIES}) is gone: rerun scripts/test", pytrace=False)
    return exe


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is installed by scripts/setup --all")
@pytest.mark.parametrize("binary,only,sequences", CAMPAIGNS)
def test_hostile_host_under_valgrind(binary, only, sequences):
    exe = release_test_binary(binary)
    env = dict(os.environ, HOSTILE_SEQUENCES=str(sequences))
    # "possibly lost" is not counted here: libtest's own main-thread channel context (48 bytes)
    # shows up as possibly lost; the C-host test (test_native_host.py) counts all three kinds.
    cmd = [
        "valgrind",
        "--tool=memcheck",
        "--leak-check=full",
        "--show-leak-kinds=definite,indirect",
        "--errors-for-leak-kinds=definite,indirect",
        "--error-exitcode=9",
        exe,
        *([only, "--exact"] if only else []),
        "--test-threads=1",
        "--nocapture",
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1500)
    assert r.returncode == 0, r.stderr[-4000:]
    assert only or f"{sequences} sequences" in r.stderr
    assert only is None or "1 passed" in r.stdout + r.stderr
    assert re.search(r"ERROR SUMMARY: 0 errors", r.stderr), r.stderr[-2000:]
