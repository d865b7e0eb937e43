"""Each script of examples/ runs (quick settings), imported from its file as a user runs it."""

import importlib.util
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def load(name):
    spec = importlib.util.spec_from_file_location(f"example_{name}", EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_example_is_short_and_tested():
    scripts = sorted(p.stem for p in EXAMPLES.glob("*.py"))
    assert scripts == ["run_case", "run_sweep", "ssp_package"]
    for p in EXAMPLES.glob("*.py"):
        assert len(p.read_text().splitlines()) < 60, p.name


def test_run_case(fmus, monkeypatch, tmp_path, capsys):
    monkeypatch.setenv("ODIN_DIST", str(Path(fmus[0]).parent))
    m = load("run_case").main(["--case", "1", "--stop", "5", "--plot", str(tmp_path / "e.png")])
    assert m["funnel_margin"] < 1.0 and (tmp_path / "e.png").stat().st_size > 0
    assert "SCIS total" in capsys.readouterr().out


@pytest.mark.parametrize("inline", [True, False])
def test_run_sweep(fmus, monkeypatch, tmp_path, inline):
    monkeypatch.setenv("ODIN_DIST", str(Path(fmus[0]).parent))
    args = ["--seeds", "2", "--stop", "2", "--out", str(tmp_path / "s.csv")]
    df = load("run_sweep").main(args + (["--inline"] if inline else ["--workers", "1"]))
    assert len(df) == 4 and not df["error"].any() and (tmp_path / "s.csv").exists()


@pytest.mark.parametrize("fmi", [2, 3])
def test_ssp_package(fmus, monkeypatch, tmp_path, capsys, fmi):
    monkeypatch.setenv("ODIN_DIST", str(Path(fmus[0]).parent))
    res, diff = load("ssp_package").main(["--out", str(tmp_path / "p.ssp"), "--stop", "1", "--fmi", str(fmi)])
    out = capsys.readouterr().out
    assert diff == [] and res.t[-1] == 1.0 and "valid" in out and f"(SSP {fmi - 1}.0)" in out
