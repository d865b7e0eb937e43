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
from odin_fmu.identify import objective, profile, screen, settings, space, study

ENV = {**os.environ, "PYTHONUNBUFFERED": "1"}


def _starts(fmu) -> dict:
    return {
        v.name: v.start for v in read_model_description(str(fmu)).modelVariables if v.causality == "parameter"
    }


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
    p = space.to_params(
        {
            "current_phase_unit": "rad",
            "noise_channels": "xyz+velocity",
            "w_minus_b": 10.0,
            "damping_quadratic": 2.0,
            "observer_l": 3.0,
        }
    )
    assert p["plant"]["current_phase_variance"] == pytest.approx(50.0 * (180 / math.pi) ** 2)
    assert p["plant"]["noise_channels"] == 4039  # x, y, z (bits 0-2) and all of nu (bits 6-11)
    assert p["plant"]["B"] == p["ctrl"]["B"] == pytest.approx(125.0 * 9.81 - 10.0)
    assert p["plant"]["X_uu"] == p["ctrl"]["X_uu"] == -304.0  # the nominal model matches
    assert p["ctrl"]["observer_L"] == 3.0 and "observer_L" not in p["plant"]


def _rows(scale: float, margin: float = 0.5):
    r = paper.row(1, 1)
    row = {f"scis_T{i + 1}": v * scale for i, v in enumerate(r.scis)}
    row.update(
        scis_total=r.scis_total * scale,
        sscs=r.sscs * scale,
        funnel_margin=margin,
        funnel_margin_true=margin,
        error="",
    )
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
    pts = space.to_params({"damping_linear": 1.5, "noise_channels": "pose+uvw", "observer_l": 1.0})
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
    from odin_fmu.cli import reproduce

    monkeypatch.setattr(presets, "preset_dir", lambda: tmp_path / "presets")
    presets.write(
        "probe",
        {"noise_enabled": False, "current_psi0": 0.5},
        {"observer_L": 1.5},
        "probe",
        tmp_path / "presets",
        dist,
    )
    out = tmp_path / "out"
    assert (
        reproduce.main(
            [
                "--preset",
                "probe",
                "--seeds",
                "1",
                "--stop",
                "1",
                "--methods",
                "1",
                "--no-build",
                "--no-figures",
                "--scheduler",
                "inline",
                "--out",
                str(out),
            ]
        )
        == 0
    )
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
    return [
        (t.number, tuple(sorted(t.params.items())), t.value)
        for t in st.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    ]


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
    cmd = [
        sys.executable,
        "-m",
        "odin_fmu",
        "identify",
        "--stages",
        "refine",
        "--no-build",
        "--factors",
        "current_psi0",
        "observer_l",
        "--trials",
        "12",
        "--batch",
        "2",
        "--seeds",
        "1",
        "--stop",
        "10",
        "--scheduler",
        "inline",
        "--quiet",
        "--storage",
        db,
        "--study",
        "t",
        "--out",
        str(tmp_path),
    ]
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


# ---------------------------------------------------------------- the settings table
def test_the_four_noise_readings_are_the_masks_of_the_plants_bit_layout():
    """bit i-1 for eta[i] (x, y, z, phi, theta, psi), bit i+5 for nu[i] (docs/model.md)."""
    assert settings.NOISE_READINGS == {
        "pose+velocity": 4095,
        "xyz+velocity": 4039,
        "pose+uvw": 511,
        "xyz+uvw": 455,
    }
    assert space.FACTORS["noise_channels"].choices == tuple(settings.NOISE_READINGS)
    for mask in settings.NOISE_READINGS.values():  # noise on both the position and the velocity
        assert mask & 0b111 == 0b111 and mask & (0b111 << 6) == 0b111 << 6


@pytest.mark.parametrize(
    "argv, where",
    [
        (["--factors", "k1", "current_mu"], "Section 4.2 (1), (2)"),
        (["--factors", "r5"], "Section 4.2 (1): r5 = 1"),
        (["--fix", "noise_eta_variance=0.1"], "Section 4.1 (4)"),
        (["--factors", "fault_k_final"], "Section 4.1 (5)"),
    ],
)
def test_identify_refuses_a_stated_factor_naming_the_papers_place(argv, where, tmp_path):
    from odin_fmu.cli import identify as cli

    with pytest.raises(SystemExit, match="is stated by the paper") as e:
        cli.main(["--stages", "refine", "--out", str(tmp_path), *argv])
    assert where in str(e.value)
    assert not (tmp_path / "study.db").exists()  # refused before anything ran


def test_identify_refuses_a_free_noise_mask():
    with pytest.raises(ValueError, match="noise_channels"):
        space.to_params({"noise_channels": "velocity"})
    assert settings.preset_violations({"noise_channels": 4032}, {})
    assert "Section 4.1 (4)" in settings.preset_violations({"noise_channels": 4032}, {})[0]
    assert not settings.preset_violations({"noise_channels": 4039}, {})


def test_every_factor_is_an_open_setting_or_ours_and_no_stated_parameter_is_a_factor():
    by_factor = {s.factor: s for s in settings.SETTINGS_LIST if s.factor}
    for f in space.FACTOR_LIST:
        s = by_factor.get(f.name) or next(
            (
                s
                for s in settings.SETTINGS_LIST
                if {k for side in space.to_params({f.name: f.default}).values() for k in side}
                & set(s.parameters)
            ),
            None,
        )
        assert s is not None, f"factor {f.name} has no row in the settings table"
        assert s.status in ("open", "ours"), (f.name, s.name)
        assert settings.stated_setting(f.name) is None
    # every value of every factor keeps the stated settings
    for f in space.FACTOR_LIST:
        for x in (0.0, 0.5, 1.0):
            params = space.to_params({f.name: f.from_unit(x)})
            assert not settings.preset_violations(params["plant"], params["ctrl"]), f.name


def test_every_shipped_preset_keeps_every_stated_setting():
    names = presets.names()
    assert "identified" in names
    for name in names:
        p = presets.load(name)
        assert settings.preset_violations(p.plant, p.ctrl) == [], name
        mask = p.plant.get("noise_channels", 4095)
        assert mask in settings.NOISE_READINGS.values(), (name, mask)
        assert p.plant.get("noise_enabled", True) and p.plant.get("current_enabled", True)
        assert p.plant.get("fault_enabled", True), name


def test_the_fmus_defaults_are_the_stated_values(fmus):
    """The FMUs' start values of every stated parameter are the paper's (Case 1; r5 its
    documented departure), so a preset that leaves them alone keeps them."""
    starts = {}
    for f in fmus:
        starts.update(_starts(f))
    for name, (value, where) in settings.STATED_PARAMETERS.items():
        assert name in starts, name
        got = starts[name]
        if isinstance(value, bool):
            assert str(got).lower() == str(value).lower(), (name, where)
        else:
            assert float(got) == pytest.approx(float(value), rel=1e-9), (name, where)


def test_docs_carry_the_settings_table_verbatim():
    from odin_fmu import paths

    doc = (paths.repo_root() / "docs" / "identification.md").read_text()
    assert settings.markdown() in doc, "docs/identification.md: regenerate the settings table"
    assert space.markdown_table() in doc, "docs/identification.md: regenerate the factor table"


def test_the_shipped_identified_preset_and_its_ssv_files_agree():
    p = presets.load("identified")
    d = presets.preset_dir()
    assert presets.read_ssv(d / "identified_OdinAuv.ssv") == p.plant
    assert presets.read_ssv(d / "identified_RegionTrackingController.ssv") == p.ctrl
    # the chosen reading of Section 4.1 (4): position = x, y, z, velocity = all six components
    assert p.plant["noise_channels"] == settings.NOISE_READINGS["xyz+velocity"]
    assert p.plant["B"] == p.ctrl["B"]  # the nominal model matches the plant


def test_pareto_front_and_score_of_synthetic_runs():
    from odin_fmu.identify import pareto

    assert pareto.pareto_front([(1, 3), (2, 2), (3, 1), (2.5, 2.5), (1, 3.5)]) == [0, 1, 2]

    def run(method, seed, scale, sscs_scale=1.0):
        r = paper.row(1, method)
        row = {f"scis_T{i + 1}": v * scale for i, v in enumerate(r.scis)}
        row.update(
            case=1,
            method=method,
            seed=seed,
            error="",
            scis_total=r.scis_total * scale,
            sscs=r.sscs * scale * sscs_scale,
            funnel_margin=0.5,
            funnel_margin_true=0.5,
        )
        return row

    exact = pareto.score([run(m, s, 1.0) for m in (1, 2, 3) for s in (1, 2)])
    assert exact["proposed"] == pytest.approx(0.0, abs=1e-12)
    assert exact["joint"] == pytest.approx(0.0, abs=1e-12)
    assert exact["ordering"]
    # R28 with a quarter of its SSCS: below the proposed method's, an ordering claim fails
    off = pareto.score([run(m, s, 1.0, 0.25 if m == 2 else 1.0) for m in (1, 2, 3) for s in (1, 2)])
    assert not off["ordering"] and off["proposed"] == pytest.approx(0.0, abs=1e-12)
    assert off["joint"] == pytest.approx(math.sqrt((math.log(0.25) ** 2 / 9) / 3))


def test_sources_table_reads_reproduce_outputs(tmp_path):
    from odin_fmu import tables
    from odin_fmu.identify import sources

    for name, scale in (("noise", 2.0), ("none", 0.5)):
        rows = []
        for m in (1, 2, 3):
            r = paper.row(1, m)
            for seed in (1, 2):
                row = dict(
                    case=1,
                    method=m,
                    seed=seed,
                    wall_s=1.0,
                    error="",
                    **{f"scis_T{i + 1}": v * scale for i, v in enumerate(r.scis)},
                )
                row.update(scis_total=r.scis_total * scale, sscs=r.sscs)
                rows.append(row)
        (tmp_path / name).mkdir()
        tables.write_csv(tmp_path / name / "runs.csv", rows)
    md = sources.table({"noise": tmp_path / "noise", "none": tmp_path / "none"})
    assert "| proposed | noise | 5,092 | 2,488 |" in md and "| proposed | none | 1,273 |" in md
    assert "| R31 | paper, Table 1 | 6,737 |" in md and "| 29,242 | 1.93 |" in md
