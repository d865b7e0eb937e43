"""Fixtures shared by all Python tests. ONE fixture builds the FMUs: `dist`.

`dist` is the directory of both FMUs (`odin_fmu.paths.dist_dir()`): the checkout's dist/,
built once per run (under a lock: each pytest-xdist worker is a session) by
`cargo run --locked -p fmu-build --release` when an FMU is missing or older than the Rust
sources (CI builds them first, so this is then a no-op); `ODIN_DIST=/dir` points every test at
FMUs elsewhere (never rebuilt). Other fixtures derive from it.
"""
import fcntl
from pathlib import Path

import pytest

from odin_fmu import paths


@pytest.fixture(scope="session")
def dist() -> Path:
    # Under pytest-xdist (scripts/test) each worker is a session of its own: one builds while
    # the others wait on the lock, then find the FMUs fresh.
    lock = Path(__file__).resolve().parents[1] / "target" / "dist-fixture.lock"
    lock.parent.mkdir(exist_ok=True)
    with open(lock, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        plant, _ = paths.build_fmus(quiet=True)
    return plant.parent
