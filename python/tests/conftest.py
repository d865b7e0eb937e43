"""Fixtures shared by all Python tests, and the tiers the tests fall into.

The FMUs: ONE fixture, `dist`, names the directory of the built FMUs (`odin_fmu.paths.dist_dir()`:
the checkout's dist/, or `ODIN_DIST=/dir`). The tests never build them: scripts/test builds
first (`cargo run --locked -p fmu-build`), then runs pytest. When an FMU is missing, or older than
the Rust sources in the checkout's dist/, every test that needs one fails saying so and naming
the command. `ODIN_NO_BUILD=1` is set for the whole session, so that the package's own
`build_fmus` (the CLI commands the tests run, in this process or as subprocesses) refuses to
run cargo too.

The tiers: each test gets markers for what it needs, here by path and name (RULES), not in the
test files. `scripts/test --quick` deselects `slow`, `rebuild` and `toolchain` (any test that
needs a tool only `scripts/setup --all` installs); `scripts/test` runs everything.
"""

import os
from fnmatch import fnmatch
from pathlib import Path

import pytest

from odin_fmu import paths

ROOT = Path(__file__).resolve().parents[2]

# Set before any test runs; pytest-xdist workers import this file too.
os.environ["ODIN_NO_BUILD"] = "1"

# The markers are declared in pyproject.toml ([tool.pytest.ini_options] markers). Those in
# TOOLCHAIN need something `scripts/setup --all` installs, and carry `toolchain` as well.
TOOLCHAIN = ("cross", "wine", "qemu", "valgrind", "xmllint", "libclang", "libtbb", "chromium", "fmisim")

# (file glob relative to the checkout, substring of the test name or None for all, markers).
# "slow" is from `--durations` of a full run on the 2-core machine.
RULES = [
    ("python/tests/fmu/test_reproducible.py", None, ["rebuild", "slow"]),
    ("python/tests/fmu/test_package.py", "_xsd", ["xmllint"]),
    ("python/tests/fmu/test_package.py", "test_archive_layout", ["cross"]),
    ("python/tests/fmu/test_fmi3_package.py", "_xsd", ["xmllint"]),
    ("python/tests/fmu/test_fmi3_package.py", "three_platforms", ["cross"]),
    ("python/tests/native/test_hostile_valgrind.py", None, ["valgrind", "slow"]),
    ("python/tests/native/test_native_host.py", "valgrind", ["valgrind", "slow"]),
    ("python/tests/native/test_win64.py", None, ["wine", "cross"]),
    ("python/tests/native/test_fmi3_hosts.py", "aarch64", ["cross"]),
    ("python/tests/native/test_fmi3_hosts.py", "qemu", ["qemu", "slow"]),
    ("python/tests/native/test_fmi3_hosts.py", "windows", ["wine", "cross"]),
    ("python/tests/package/test_importers_agree.py", None, ["libclang"]),
    ("python/tests/package/test_outside_importers.py", "ecos", ["libtbb"]),
    ("python/tests/package/test_report.py", "chromium", ["chromium"]),
    ("python/tests/fmu/test_fmi_sim.py", None, ["fmisim"]),
    ("python/tests/scripts/test_setup.py", "_all", ["toolchain"]),
    # 15 s or more in the full run (pytest --durations, 2 cores shared with other work)
    ("python/tests/package/test_identify.py", "killed_study_resumes", ["slow"]),
    ("python/tests/package/test_cosim.py", "test_reproduce_cli_quick", ["slow"]),
    ("python/tests/package/test_resume.py", "killed_then_resumed", ["slow"]),
    ("python/tests/package/test_gain_study.py", "test_tiny_grid", ["slow"]),
    ("python/tests/package/test_sweep.py", "worker_killed", ["slow"]),
    # the six 100 s closed loops of the Model Exchange tests (one module fixture, 23 s)
    ("python/tests/fmu/test_model_exchange.py", "loop", ["slow"]),
]


def markers_for(rel: str, name: str) -> set[str]:
    """The tier markers RULES gives the test `name` in the file `rel` (relative to the checkout)."""
    out = {
        m
        for pattern, part, marks in RULES
        if fnmatch(rel, pattern) and (part is None or part in name)
        for m in marks
    }
    if out & set(TOOLCHAIN):
        out.add("toolchain")
    return out


def pytest_collection_modifyitems(config, items):
    for item in items:
        try:
            rel = item.path.resolve().relative_to(ROOT).as_posix()
        except ValueError:
            continue
        for m in sorted(markers_for(rel, item.name)):
            item.add_marker(getattr(pytest.mark, m))


@pytest.fixture(scope="session")
def dist() -> Path:
    d = paths.dist_dir()
    build = " ".join(paths.BUILD_COMMAND)
    try:
        paths.require_fmus(d)
        paths.guidance_path(d)
    except FileNotFoundError as e:
        pytest.fail(
            f"{e}. The tests use the FMUs that are built and never build them: "
            f"run scripts/test (it builds first) or `{build}`",
            pytrace=False,
        )
    if paths.fmus_stale(d):
        pytest.fail(
            f"the FMUs in {d} are older than the Rust sources: rebuild them with "
            f"`{build}` (scripts/test does) before pytest",
            pytrace=False,
        )
    return d
