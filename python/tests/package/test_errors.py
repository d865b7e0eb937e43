"""The FMU's own error message reaches every error the master raises.

The plant rejects a negative `saturation_neg` and the controller a non-positive gain (both
at fmi2ExitInitializationMode, src/controller/params.rs for the controller). Each message
must appear in the CoSimError text with the parameter's name and value, whichever FMU wrote
it, with logging on or off, with other instances (or fmpy's own simulate_fmu) created in
between, and in a sweep's row for the run that failed.

FMI 3.0 likewise, by the standard's rule that an FMU calls logMessage only while logging is
on: the FMI 3.0 slave instantiates with logging on and asks for the warning and error
categories only (odin_fmu.slave3), after instantiation and after every reset; what the FMU
logs then is its warnings and errors, and a failing call raises with the FMU's own words.
"""

import fmpy
import fmpy.fmi3
import pytest

from odin_fmu import slave3, sweep
from odin_fmu.master import CoSim, CoSimError

PLANT_BAD = {"saturation_neg": -1e4}
PLANT_MSG = "saturation_neg = -10000 must be finite and >= 0"
CTRL_BAD = {"k1": -1.5}
CTRL_MSG = "k1 = -1.5 must be a positive finite number"


@pytest.mark.parametrize("logging_on", [False, True])
def test_plant_message_in_the_exception(fmus, logging_on):
    with CoSim(*fmus, logging_on=logging_on) as cs:
        with pytest.raises(CoSimError) as exc:
            cs.run(stop=0.1, plant_params=PLANT_BAD)
    text = str(exc.value)
    assert text.startswith("OdinAuv: fmi2ExitInitializationMode failed")
    assert PLANT_MSG in text and "(no log messages)" not in text


@pytest.mark.parametrize("logging_on", [False, True])
def test_controller_message_in_the_exception(fmus, logging_on):
    with CoSim(*fmus, logging_on=logging_on) as cs:
        with pytest.raises(CoSimError) as exc:
            cs.run(stop=0.1, ctrl_params=CTRL_BAD)
    text = str(exc.value)
    assert text.startswith("RegionTrackingController: fmi2ExitInitializationMode failed")
    assert CTRL_MSG in text


def test_messages_stay_with_their_instance(fmus):
    """Several instances in one process, and fmpy's simulate_fmu (which registers its own
    logger through fmpy's logging library) in between: each error still names its cause."""
    first = CoSim(*fmus)
    second = CoSim(*fmus)  # created later: used to receive every message of `first`
    try:
        fmpy.simulate_fmu(str(fmus[0]), stop_time=0.1)
        for cs in (first, second, first):
            with pytest.raises(CoSimError, match=PLANT_MSG):
                cs.run(stop=0.1, plant_params=PLANT_BAD)
            with pytest.raises(CoSimError, match=CTRL_MSG):
                cs.run(stop=0.1, ctrl_params=CTRL_BAD)
            assert cs.run(stop=0.1).t[-1] == pytest.approx(0.1)  # recovered through fmi2Reset
            assert cs.plant.log == [] and cs.ctrl.log == []  # nothing of the others' runs
    finally:
        first.close()
        second.close()


@pytest.mark.parametrize("scheduler", ["inline", None])
def test_sweep_row_carries_its_runs_message(fmus, scheduler):
    runs = [
        dict(stop=1.5),
        dict(stop=1.5, plant_params=PLANT_BAD),
        dict(stop=1.5),
        dict(stop=1.5, ctrl_params=CTRL_BAD),
        dict(stop=1.5),
    ]
    rows = sweep.sweep(
        runs,
        scheduler,
        plant_fmu=fmus[0],
        ctrl_fmu=fmus[1],
        n_workers=1,
        threads_per_worker=2,
        progress=False,
        frame=False,
    )
    assert [bool(r["error"]) for r in rows] == [False, True, False, True, False]
    assert PLANT_MSG in rows[1]["error"] and "saturation_neg" not in rows[3]["error"]
    assert CTRL_MSG in rows[3]["error"] and "k1" not in rows[1]["error"]


# ---------------------------------------------------------------------------- FMI 3.0
@pytest.mark.parametrize("logging_on", [False, True])
@pytest.mark.parametrize("which", ["plant", "controller"])
def test_fmi3_message_in_the_exception(dist, which, logging_on):
    bad, msg, model = (
        (dict(plant_params=PLANT_BAD), PLANT_MSG, "OdinAuv")
        if which == "plant"
        else (dict(ctrl_params=CTRL_BAD), CTRL_MSG, "RegionTrackingController")
    )
    with CoSim(dist=dist, fmi=3, logging_on=logging_on) as cs:
        with pytest.raises(CoSimError) as exc:
            cs.run(stop=0.1, **bad)
        text = str(exc.value)
        assert text.startswith(f"{model}: fmi3ExitInitializationMode failed"), text
        assert msg in text and "(no log messages)" not in text
        # the instance recovers through fmi3Reset, and the next failure is worded again
        assert cs.run(stop=0.1).t[-1] == pytest.approx(0.1)
        with pytest.raises(CoSimError, match=msg):
            cs.run(stop=0.1, **bad)


@pytest.mark.parametrize("logging_on", [False, True])
@pytest.mark.parametrize("fmi", [2, 3])
def test_step_failure_quotes_the_fmu(dist, fmi, logging_on):
    """A DoStep the plant refuses (too many solver steps in one call) raises with the plant's
    own sentence, in either standard, logging on or off."""
    with CoSim(dist=dist, fmi=fmi, logging_on=logging_on) as cs:
        with pytest.raises(CoSimError) as exc:
            cs.run(stop=0.1, plant_params={"solver_step": 1e-9})
    text = str(exc.value)
    assert text.startswith(f"OdinAuv: fmi{fmi}DoStep returned Error at t = 0"), text
    assert f"[Error] fmi{fmi}DoStep: a communication step of" in text
    assert "solver_step" in text and exc.value.t == 0.0


def test_fmi3_asks_for_warnings_and_errors_only(dist, monkeypatch):
    """Logging off: instantiated with loggingOn = true, then every category off and exactly
    the declared warning and error categories on, again after each reset; the log then holds
    no OK message (no call trace, no event), though a failure's message is there. Logging on:
    no narrowing, and the trace of the calls is logged."""
    calls = []
    inst, dbg = fmpy.fmi3.FMU3Slave.instantiate, fmpy.fmi3.FMU3Slave.setDebugLogging

    def instantiate(self, *a, **kw):
        calls.append(("instantiate", kw.get("loggingOn")))
        return inst(self, *a, **kw)

    def set_debug_logging(self, on, categories):
        calls.append(("setDebugLogging", on, list(categories)))
        return dbg(self, on, categories)

    monkeypatch.setattr(fmpy.fmi3.FMU3Slave, "instantiate", instantiate)
    monkeypatch.setattr(fmpy.fmi3.FMU3Slave, "setDebugLogging", set_debug_logging)
    narrowed = [
        ("setDebugLogging", False, []),
        ("setDebugLogging", True, ["logStatusWarning", "logStatusError", "logStatusFatal"]),
    ]
    with CoSim(dist=dist, fmi=3) as cs:
        assert calls == [("instantiate", True), *narrowed] * 2  # plant, controller
        for s in (cs.plant, cs.ctrl):
            declared = [c.name for c in s.md.logCategories]
            assert "logCalls" in declared and "logEvents" in declared
            assert s._categories == [c for c in declared if c in slave3.ERROR_CATEGORIES]
        cs.run(stop=0.05)  # the first run: no reset
        calls.clear()
        cs.run(case=2, stop=0.5)
        assert calls == narrowed * 2  # each reset restores the categories: asked again
        assert all(e[0] != "OK" for s in (cs.plant, cs.ctrl) for e in s.log)
        with pytest.raises(CoSimError, match=PLANT_MSG):
            cs.run(stop=0.1, plant_params=PLANT_BAD)
        assert cs.plant.log and all(e[1] in slave3.ERROR_CATEGORIES for e in cs.plant.log)
    calls.clear()
    with CoSim(dist=dist, fmi=3, logging_on=True) as cs:
        assert calls == [("instantiate", True)] * 2
        cs.run(stop=0.05)
        assert any(e[0] == "OK" for e in cs.plant.log)  # the FMU's trace: every category on
