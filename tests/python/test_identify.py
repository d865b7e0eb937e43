"""The identification study (odin_fmu.identify): its space, objective, presets and a study that
survives kill -9. Short runs (a few seconds of simulated time) keep it fast; the study itself is
`odin-fmu identify` (docs/identification.md)."""
import json
import math
import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import pytest
from fmpy import read_model_description

from odin_fmu import paper, presets
from odin_fmu.identify import objective, profile, screen, space, study

ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}


def _starts(fmu) -> dict:
    return {v.name: v.start for v in read_model_description(str(fmu)).modelVariables
            if v.causality == "parameter"}


def test_the_s1_point_is_the_fmus_defaults(fmus):
    """Every factor at its S1 value sets each FMU parameter to the FMU's own start value: the
    space is centred on what the FMUs do today, not on a second copy of the numbers."""
    params = space.to_params(space.s1())
    for side, fmu in (("plant", fmus[0]), ("ctrl", fmus[1])):
        starts = _starts(fmu)
        for name, value in params[side].items():
            assert name in starts, f"{side} has no parameter {name}"
            assert float(starts[name]) == pytest.approx(float(value), rel=1e-12, abs=1e-12), name


def test_every_range_holds_its_s1_value_and_out_of_range_is_refused():
    for f in space.FACTOR_LIST:
        assert f.contains(f.default), f.name
        assert f.contains(f.from_unit(0.0)) and f.contains(f.from_unit(1.0)), f.name
        if f.kind != "choice":
            assert f.from_unit(f.to_unit(f.default)) == pytest.approx(f.default, abs=1e-12)
    with pytest.raises(ValueError, match="noise_sample_time = 0.5 lies outside"):
        space.to_params({"noise_sample_time": 0.5})
    with pytest.raises(ValueError, match="unknown factor"):
        space.to_params({"gain": 1.0})


def test_readings_map_to_the_parameters_they_name():
    p = space.to_params({"current_phase_unit": "rad", "noise_channels": "vertical",
                         "w_minus_b": 10.0, "damping_quadratic": 2.0, "observer_l": 3.0})
    assert p["plant"]["current_phase_variance"] == pytest.approx(50.0 * (180 / math.pi) ** 2)
    assert p["plant"]["noise_channels"] == 4 + 8 + 16 + 256 + 512 + 1024
    assert p["plant"]["B"] == p["ctrl"]["B"] == pytest.approx(125.0 * 9.81 - 10.0)
    assert p["plant"]["X_uu"] == p["ctrl"]["X_uu"] == -304.0  # the nominal model matches
    assert p["ctrl"]["observer_L"] == 3.0 and "observer_L" not in p["plant"]


def _rows(scale: float, margin: float = 0.5):
    r = paper.row(1, 1)
    row = {f"scis_T{i + 1}": v * scale for i, v in enumerate(r.scis)}
    row.update(scis_total=r.scis_total * scale, sscs=r.sscs * scale, funnel_margin=margin,
               funnel_margin_true=margin, error="")
    return row


def test_objective_is_zero_at_the_paper_and_the_log_of_a_uniform_factor():
    assert objective.evaluate({1: [_rows(1.0)]})["value"] == pytest.approx(0.0, abs=1e-12)
    res = objective.evaluate({1: [_rows(2.0), _rows(2.0)]})
    assert res["value"] == pytest.approx(math.log(2.0))
    assert res["violation"] == pytest.approx(-0.5)
    assert objective.evaluate({1: [_rows(1.0), _rows(1.0, margin=1.2)]})["violation"] == pytest.approx(0.2)
    failed = objective.evaluate({1: [{"error": "fmi2Error: x"}]})
    assert failed["failed"] and failed["violation"] == objective.FAILED_VIOLATION


def test_screen_outputs_are_log_ratios_to_the_paper():
    r = paper.row(1, 1)
    res = {f"ours_scis_T{i + 1}": v for i, v in enumerate(r.scis)}
    res.update(ours_scis_total=r.scis_total, ours_sscs=r.sscs, fit=0.0)
    assert all(v == pytest.approx(0.0, abs=1e-12) for v in screen.outputs(res).values())


def test_profile_interval_keeps_feasible_values_near_the_best():
    rows = [(0.5, 0.30, -0.1), (1.0, 0.21, -0.1), (2.0, 0.20, -0.2), (4.0, 0.205, 0.3)]
    assert profile.interval(rows, 0.20, 0.02) == [1.0, 2.0]


def test_preset_files_agree_and_the_ssv_passes_the_ssp_schema(tmp_path, dist):
    import importlib

    from lxml import etree
    ssp_read = importlib.import_module("odin_fmu.ssp.read")
    pts = space.to_params({"damping_linear": 1.5, "noise_channels": "pose", "observer_l": 1.0})
    files = presets.write("trial", pts["plant"], pts["ctrl"], "test preset", tmp_path, dist)
    data = json.loads((tmp_path / "trial.json").read_text())
    assert set(data) == {"OdinAuv", "RegionTrackingController"}
    assert presets.read_ssv(tmp_path / "trial_OdinAuv.ssv") == data["OdinAuv"]
    ctrl_ssv = presets.read_ssv(tmp_path / "trial_RegionTrackingController.ssv")
    assert ctrl_ssv == data["RegionTrackingController"]
    schema_dir = ssp_read.schema_dir()
    assert schema_dir is not None
    xsd = etree.XMLSchema(etree.parse(str(schema_dir / "SystemStructureParameterValues.xsd")))
    for f in files[1:]:
        assert xsd.validate(etree.parse(str(f))), xsd.error_log
        assert ET.parse(f).getroot().get("name").startswith("trial_")


def test_committed_presets_name_only_fmu_parameters(fmus):
    starts = [_starts(f) for f in fmus]
    for name in presets.names():
        p = presets.load(name)
        for values, st in ((p.plant, starts[0]), (p.ctrl, starts[1])):
            unknown = set(values) - set(st)
            assert not unknown, f"preset {name}: {unknown}"


def test_reproduce_with_a_preset_sets_both_fmus(tmp_path, dist, monkeypatch):
    from odin_fmu import reproduce
    monkeypatch.setattr(presets, "preset_dir", lambda: tmp_path / "presets")
    presets.write("probe", {"noise_enabled": False, "current_psi0": 0.5}, {"observer_L": 1.5},
                  "probe", tmp_path / "presets", dist)
    out = tmp_path / "out"
    assert reproduce.main(["--preset", "probe", "--seeds", "1", "--stop", "1", "--methods", "1",
                           "--no-build", "--no-figures", "--scheduler", "inline", "--out", str(out)]) == 0
    text = (out / "tables.md").read_text()
    assert "Preset `probe`" in text and "observer_L = 1.5" in text and "noise_enabled = False" in text
    # the preset reached the runs: without noise, the measured error is the true error
    runs = (out / "runs.csv").read_text().splitlines()
    head = runs[0].split(",")
    for line in runs[1:]:
        row = dict(zip(head, line.split(",")))
        assert float(row["funnel_margin"]) == pytest.approx(float(row["funnel_margin_true"]), abs=1e-12)


def test_a_file_preset_may_not_set_the_cases_gains(tmp_path, monkeypatch):
    from odin_fmu import reproduce
    monkeypatch.setattr(presets, "preset_dir", lambda: tmp_path)
    (tmp_path / "bad.json").write_text(json.dumps({"OdinAuv": {}, "RegionTrackingController": {"k1": 2.0}}))
    with pytest.raises(SystemExit, match="k1"):
        reproduce.file_preset("bad")


def _complete(db: str) -> list[tuple]:
    import optuna
    from optuna.trial import TrialState
    st = optuna.load_study(study_name="t", storage=db)
    return [(t.number, tuple(sorted(t.params.items())), t.value) for t in st.get_trials(
        deepcopy=False, states=(TrialState.COMPLETE,))]


def _count_complete(path) -> int:
    """COMPLETE trials in an Optuna SQLite file, read-only (0 while it has no schema yet)."""
    import sqlite3
    if not path.exists():
        return 0
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=1.0)
        try:
            return con.execute("select count(*) from trials where state = 'COMPLETE'").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:
        return 0


def test_a_killed_study_resumes_and_loses_no_finished_trial(tmp_path, dist):
    """kill -9 in the middle of a study: every trial told before the kill is kept as it was,
    trials left RUNNING are evaluated again, and the study ends with exactly --trials complete."""
    import optuna
    from optuna.trial import TrialState
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    db = f"sqlite:///{tmp_path / 'study.db'}"
    cmd = [sys.executable, "-m", "odin_fmu", "identify", "--stages", "refine", "--no-build",
           "--factors", "current_psi0", "observer_l", "--trials", "12", "--batch", "2",
           "--seeds", "1", "--stop", "10", "--scheduler", "inline", "--quiet",
           "--storage", db, "--study", "t", "--out", str(tmp_path)]
    proc = subprocess.Popen(cmd, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    deadline = time.time() + 120
    # Poll with read-only SQL, not Optuna: Optuna would create the schema itself, racing the
    # study's own creation of it.
    while time.time() < deadline and proc.poll() is None:
        time.sleep(0.2)
        if _count_complete(tmp_path / "study.db") >= 3:
            break
    assert proc.poll() is None, "the study finished before it could be killed; " + proc.stdout.read().decode()
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    before = _complete(db)
    assert 3 <= len(before) < 12
    done = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    after = _complete(db)
    assert len(after) == 12
    assert set(before) <= set(after), "a finished trial changed or was lost"
    st = optuna.load_study(study_name="t", storage=db)
    # Left RUNNING by the kill: marked FAIL, and those that had drawn parameters enqueued again
    # and evaluated, as many as the budget of 12 had room for.
    drawn = [t for t in st.get_trials(deepcopy=False, states=(TrialState.FAIL,)) if t.params]
    # a trial killed between its two draws is enqueued with the one it drew: match on that
    complete_params = [dict(p) for _, p, _ in after]
    redone = [t for t in drawn if any(t.params.items() <= c.items() for c in complete_params)]
    assert len(redone) == min(len(drawn), 12 - len(before))
    assert not st.get_trials(deepcopy=False, states=(TrialState.RUNNING, TrialState.WAITING))
    best = json.loads((tmp_path / "best.json").read_text())
    assert best["trials"] == 12 and set(best["params"]) == {"current_psi0", "observer_l"}


def test_a_study_refuses_another_set_of_factors(tmp_path):
    db = f"sqlite:///{tmp_path / 's.db'}"
    study.open_study(db, "x", ["current_psi0"])
    with pytest.raises(ValueError, match="searches"):
        study.open_study(db, "x", ["observer_l"])
