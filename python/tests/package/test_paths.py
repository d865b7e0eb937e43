"""Where the package finds the FMUs (odin_fmu.paths): explicit directory, ODIN_DIST, the
checkout's dist/; a clear error when they are not there."""

from pathlib import Path

import pytest

from odin_fmu import master, paths


def test_the_checkout_is_found_and_its_dist(monkeypatch, dist):
    monkeypatch.delenv("ODIN_DIST", raising=False)
    root = paths.repo_root()
    assert root is not None and (root / "fmu-build").is_dir()  # an editable install
    assert paths.dist_dir() == root / "dist"
    assert paths.results_dir() == root / "results"


def test_explicit_beats_env(monkeypatch, tmp_path):
    monkeypatch.setenv("ODIN_DIST", str(tmp_path / "env"))
    assert paths.dist_dir() == tmp_path / "env"
    assert paths.dist_dir(tmp_path / "given") == tmp_path / "given"
    assert paths.fmu_paths(tmp_path)[1] == tmp_path / "RegionTrackingController.fmu"


def test_missing_fmus_say_where_they_were_looked_for(monkeypatch, tmp_path):
    monkeypatch.setenv("ODIN_DIST", str(tmp_path))
    with pytest.raises(FileNotFoundError, match="ODIN_DIST") as exc:
        master.CoSim()
    assert str(tmp_path) in str(exc.value) and "OdinAuv.fmu" in str(exc.value)
    assert paths.fmus_stale(tmp_path / "nowhere")  # missing counts as stale
    with pytest.raises(FileNotFoundError, match="--dist"):
        paths.build_fmus(dist=tmp_path)  # never built outside the checkout's dist/
    with pytest.raises(FileNotFoundError, match="OdinGuidance.fmu"):
        paths.guidance_path(tmp_path)


def test_the_guidance_fmu_sits_beside_the_other_two(dist):
    assert paths.guidance_path(dist) == dist / "OdinGuidance.fmu"
    assert not paths.fmus_stale(dist), "fmu-build wrote all three"


def test_cosim_takes_a_dist_directory(fmus):
    with master.CoSim(dist=Path(fmus[0]).parent) as cs:
        assert cs.plant.path == Path(fmus[0]).resolve()
