"""The cases' controller parameters (odin_fmu.master.CASES) as the FMU takes them, and what a
file preset may set among them (odin_fmu.reproduce.file_preset)."""

import json

import pytest

from odin_fmu import master, presets, reproduce
from odin_fmu.master import CoSim


@pytest.mark.parametrize("fmi", [2, 3])
def test_s1_case2_r28_runs_with_adapt_omega_k2_over_2(dist, fmi):
    """Under S1, Case 2's R28 run takes adapt_omega = k2/2 = 2.5 (docs/controller.md, the
    controller's own Case 2), read back from the initialised FMU; Case 1 keeps 1.5."""
    plant, ctrl, _ = reproduce.file_preset("s1")
    with CoSim(dist=dist, fmi=fmi) as cs:
        got = {}
        for case in (1, 2):
            cs.run(case=case, method=2, stop=0.02, plant_params=plant, ctrl_params=ctrl)
            got[case] = (cs.ctrl.get("adapt_omega"), cs.ctrl.get("k2"))
    assert got == {1: (1.5, 3.0), 2: (2.5, 5.0)}


@pytest.mark.parametrize("key", ["k1", "k2", "rho_init", "theta_t"])
def test_a_preset_setting_a_stated_case_key_is_refused(tmp_path, monkeypatch, key):
    monkeypatch.setattr(presets, "preset_dir", lambda: tmp_path)
    (tmp_path / "bad.json").write_text(json.dumps({"OdinAuv": {}, "RegionTrackingController": {key: 2.0}}))
    with pytest.raises(SystemExit, match=f"'{key}'.*states"):
        reproduce.file_preset("bad")


def test_a_preset_setting_adapt_omega_is_accepted_for_both_cases(tmp_path, monkeypatch, dist):
    """adapt_omega is a case key that is ours (R28's constant): a preset may set it, and its
    value wins over the case's in both cases, as reproduce applies it (after the case)."""
    assert "adapt_omega" in master.CASES[2] and "adapt_omega" not in reproduce.stated_case_keys()
    monkeypatch.setattr(presets, "preset_dir", lambda: tmp_path)
    (tmp_path / "ok.json").write_text(
        json.dumps({"OdinAuv": {}, "RegionTrackingController": {"adapt_omega": 4.0}})
    )
    _, ctrl, entry = reproduce.file_preset("ok")
    assert ctrl == {"adapt_omega": 4.0} and "adapt_omega = 4" in entry["note"]
    with CoSim(dist=dist) as cs:
        for case in (1, 2):
            cs.run(case=case, method=2, stop=0.02, ctrl_params=ctrl)
            assert cs.ctrl.get("adapt_omega") == 4.0
