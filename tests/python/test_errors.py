"""The FMU's own error message reaches every error the master raises.

The plant rejects a negative `saturation_neg` and the controller a non-positive gain (both
at fmi2ExitInitializationMode, src/controller/params.rs for the controller). Each message
must appear in the CoSimError text with the parameter's name and value, whichever FMU wrote
it, with logging on or off, with other instances (or fmpy's own simulate_fmu) created in
between, and in a sweep's row for the run that failed.
"""
import fmpy
import pytest

from odin_fmu import sweep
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
    runs = [dict(stop=1.5), dict(stop=1.5, plant_params=PLANT_BAD), dict(stop=1.5),
            dict(stop=1.5, ctrl_params=CTRL_BAD), dict(stop=1.5)]
    rows = sweep.sweep(runs, scheduler, plant_fmu=fmus[0], ctrl_fmu=fmus[1], n_workers=1,
                       threads_per_worker=2, progress=False, frame=False)
    assert [bool(r["error"]) for r in rows] == [False, True, False, True, False]
    assert PLANT_MSG in rows[1]["error"] and "saturation_neg" not in rows[3]["error"]
    assert CTRL_MSG in rows[3]["error"] and "k1" not in rows[1]["error"]
