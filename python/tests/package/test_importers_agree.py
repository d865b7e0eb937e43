"""Three importers agree: the closed loop run from Rust through the `fmi`
crate and through `fmi-rs` (importers/tests/closed_loop.rs, all four plant/controller
combinations) gives bitwise the trajectory of the fmpy master for the same seed and step."""

from pathlib import Path

import numpy as np
import pytest

from odin_fmu import master

ROOT = Path(__file__).resolve().parents[3]
# scripts/test runs importers/tests/closed_loop.rs with ODIN_TRAJECTORY_DIR set to this directory
# (its Rust test phase, before pytest: pytest never calls cargo).
TRAJECTORIES = ROOT / "target" / "test-artifacts" / "importer-trajectories"
RUN = (
    "ODIN_TRAJECTORY_DIR=target/test-artifacts/importer-trajectories ODIN_REQUIRE_CONTROLLER=1 "
    "cargo test --locked --workspace --test closed_loop"
)


@pytest.fixture(scope="module")
def rust_runs(fmus):
    files = sorted(TRAJECTORIES.glob("closed_loop*_fmi*.csv"))
    if not files:
        pytest.fail(
            f"no trajectories of the Rust importers in {TRAJECTORIES}: scripts/test writes "
            f"them before pytest (or: {RUN})",
            pytrace=False,
        )
    built = min(Path(f).stat().st_mtime for f in fmus)
    old = [f.name for f in files if f.stat().st_mtime < built]
    if old:
        pytest.fail(
            f"{', '.join(old)} in {TRAJECTORIES} are older than the FMUs: rerun scripts/test (or: {RUN})",
            pytrace=False,
        )
    return TRAJECTORIES


def load(path):
    """eta at t_0..t_N and u at t_0..t_N-1 (the Rust master sets no u after the last step)."""
    data = np.genfromtxt(path, delimiter=",", skip_header=1, filling_values=np.nan)
    return data[:, 1:7], data[:-1, 7:15]


@pytest.mark.parametrize("tag,method", [("closed_loop", 1), ("closed_loop_m4", 4)])
def test_rust_importers_equal_the_fmpy_master_bitwise(rust_runs, fmus, tag, method):
    res = master.run(*fmus, case=1, method=method, seed=1, stop=100.0, step=0.01)
    files = sorted(rust_runs.glob(f"{tag}_fmi*.csv"))
    files = [f for f in files if f.stem.count("_m4") == (tag.count("_m4"))]
    assert len(files) == 4, files
    for f in files:
        eta, u = load(f)
        assert eta.shape == res.eta.shape, f.name
        assert np.array_equal(eta, res.eta), (
            f"{f.name}: eta differs first at row {np.argwhere(eta != res.eta)[0]}"
        )
        assert np.array_equal(u, res.u[:-1]), f"{f.name}: u differs"
