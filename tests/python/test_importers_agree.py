"""Three importers agree: the closed loop run from Rust through the `fmi`
crate and through `fmi-rs` (importers/tests/closed_loop.rs, all four plant/controller
combinations) gives bitwise the trajectory of the fmpy master for the same seed and step."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from odin_fmu import master

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def rust_runs(fmus, tmp_path_factory):
    out = tmp_path_factory.mktemp("importers")
    env = dict(os.environ, ODIN_TRAJECTORY_DIR=str(out), ODIN_REQUIRE_CONTROLLER="1")
    env["ODIN_DIST"] = str(Path(fmus[0]).parent)
    r = subprocess.run(
        # --workspace, as in scripts/test's nextest run: the same features, so its build is
        # reused (`-p importers` alone resolves other features and rebuilt for 92 s in CI).
        ["cargo", "test", "-q", "--locked", "--workspace", "--test", "closed_loop"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return out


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
