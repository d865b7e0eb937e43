"""Fixtures shared by all Python tests. ONE fixture builds the FMUs: `dist`.

`dist` is the directory of both FMUs (`odin_fmu.paths.dist_dir()`): the checkout's dist/,
built once per run (`build_fmus` builds under a lock: each pytest-xdist worker is a session) by
`cargo run --locked -p fmu-build` when an FMU is missing or older than the Rust
sources (CI builds them first, so this is then a no-op); `ODIN_DIST=/dir` points every test at
FMUs elsewhere (never rebuilt). Other fixtures derive from it.
"""
from pathlib import Path

import pytest

from odin_fmu import paths


@pytest.fixture(scope="session")
def dist() -> Path:
    plant, _ = paths.build_fmus(quiet=True)
    return plant.parent
