"""odin_fmu.sweep: a Dask sweep equals the same runs made one by one on fresh instances,
bitwise (every metric and a SHA-256 of every recorded array), and leaves no cluster behind.

The FMUs are copied to a private directory first, so a rebuild of dist/ during the test
cannot give the sweep and the reference runs different FMUs.
"""

import json
import math
import shutil
import time
from pathlib import Path

import psutil
import pytest

from odin_fmu import master, metrics, sweep
from odin_fmu.cli import sweep as sweep_cli

STOP = 10.0


@pytest.fixture(scope="module")
def fmu_copy(fmus, tmp_path_factory):
    d = tmp_path_factory.mktemp("sweep_fmus")
    return tuple(Path(shutil.copy2(p, d / Path(p).name)) for p in fmus)


def bits(x):
    """Exact identity of a metric value (NaN equals NaN, 0.0 differs from -0.0)."""
    return float(x).hex() if isinstance(x, float) else x


def reference(run, plant, ctrl):
    """One run on a brand-new CoSim: (metrics, record digest)."""
    with master.CoSim(plant, ctrl) as cs:
        res = cs.run(
            case=run["case"],
            method=run["method"],
            seed=run["seed"],
            stop=run["stop"],
            ctrl_params=run.get("ctrl_params") or None,
            plant_params=run.get("plant_params") or None,
        )
        return metrics.summarize(res), sweep.record_digest(res)


def assert_same(row, ref_metrics, ref_digest):
    assert row["error"] == ""
    assert row["record_sha256"] == ref_digest, f"record differs: {row['case']}, seed {row['seed']}"
    for k, v in ref_metrics.items():
        assert bits(row[k]) == bits(v), f"{k}: {row[k]!r} != {v!r} (case {row['case']}, seed {row['seed']})"


def children():
    """Our child processes, less multiprocessing's resource tracker (one per parent process,
    started with the first spawned child and kept until the parent exits)."""
    out = set()
    for p in psutil.Process().children(recursive=True):
        try:
            if "resource_tracker" not in " ".join(p.cmdline()):
                out.add(p.pid)
        except psutil.NoSuchProcess:
            pass
    return out


def test_make_runs_grid():
    runs = sweep.make_runs(
        seeds=[1, 2],
        methods=[1, 4],
        cases=[1, 2],
        grid={"r5": [1, 3, 10]},
        plant_grid={"current_enabled": [True, False]},
        stop=5.0,
    )
    assert len(runs) == 2 * 2 * 3 * 2 * 2
    assert runs[0] == dict(
        case=1,
        method=1,
        seed=1,
        start=0.0,
        stop=5.0,
        step=0.01,
        ctrl_params={"r5": 1},
        plant_params={"current_enabled": True},
    )
    assert [r["seed"] for r in runs[:4]] == [1, 2, 1, 2]  # seeds innermost
    assert {(r["ctrl_params"]["r5"], r["plant_params"]["current_enabled"]) for r in runs} == {
        (a, b) for a in (1, 3, 10) for b in (True, False)
    }


def test_dask_sweep_equals_fresh_runs_bitwise(fmu_copy, tmp_path):
    plant, ctrl = fmu_copy
    runs = sweep.make_runs(seeds=[1, 2], methods=[1], cases=[1, 2], stop=STOP)
    before = children()
    info = {}
    out = tmp_path / "sweep.parquet"
    df = sweep.sweep(
        runs, plant_fmu=plant, ctrl_fmu=ctrl, n_workers=2, digest=True, progress=False, out=out, info=info
    )

    # the LocalCluster and its worker processes are gone
    deadline = time.monotonic() + 10
    while children() - before and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not children() - before, "LocalCluster worker processes still alive"

    assert info["n_workers"] == 2 and info["threads_per_worker"] == 1
    assert info["n_runs"] == len(df) == 4 and info["n_failed"] == 0 and info["runs_per_s"] > 0
    assert list(df["run_index"]) == [0, 1, 2, 3]
    assert [(r.case, r.seed) for r in df.itertuples()] == [(1, 1), (1, 2), (2, 1), (2, 2)]
    # 4 runs on 2 single-thread workers: some worker reused its CoSim through fmi2Reset
    assert df["instance_runs"].max() >= 1 and df["worker"].nunique() <= 2

    # the file round trip: the same values, and the throughput stored beside them
    import pandas as pd
    import pyarrow.parquet as pq

    back = pd.read_parquet(out)
    assert list(back.columns) == list(df.columns)
    stored = json.loads(pq.read_schema(out).metadata[b"odin_sweep"])
    assert stored["runs_per_s"] == info["runs_per_s"]
    assert json.loads(out.with_suffix(".json").read_text())["n_runs"] == 4

    for run, row, row_back in zip(runs, df.to_dict("records"), back.to_dict("records")):
        ref_m, ref_d = reference(run, plant, ctrl)
        assert set(ref_m) <= set(row)
        assert_same(row, ref_m, ref_d)
        assert_same(row_back, ref_m, ref_d)


def test_inline_reused_instance_in_any_order_equals_fresh(fmu_copy):
    """One CoSim for all runs (reversed order, a parameter override): still bitwise equal."""
    plant, ctrl = fmu_copy
    runs = sweep.make_runs(seeds=[3], methods=[1], cases=[2, 1], grid={"r5": [3.0]}, stop=STOP)
    runs += sweep.make_runs(seeds=[1], methods=[1], cases=[1], stop=STOP)
    rows = sweep.sweep(
        runs, "inline", plant_fmu=plant, ctrl_fmu=ctrl, digest=True, progress=False, frame=False
    )
    assert [r["instance_runs"] for r in rows] == [0, 1, 2]
    assert rows[0]["r5"] == 3.0 and math.isnan(rows[2].get("r5", math.nan))
    for run, row in zip(runs, rows):
        assert_same(row, *reference(run, plant, ctrl))


def test_cli_inline_csv(fmu_copy, tmp_path, monkeypatch, capsys):
    plant, ctrl = fmu_copy
    monkeypatch.setenv("ODIN_DIST", str(plant.parent))  # the CLI finds the FMUs there
    out = tmp_path / "s.csv"
    assert (
        sweep_cli.main(
            [
                "--seeds",
                "1",
                "--cases",
                "1",
                "--methods",
                "1",
                "--stop",
                "1",
                "--grid",
                "theta_t=0.2,0.3",
                "--grid",
                "current_enabled=true,false",
                "--scheduler",
                "inline",
                "--out",
                str(out),
                "--no-build",
                "--no-progress",
            ]
        )
        == 0
    )
    import pandas as pd

    df = pd.read_csv(out)
    assert len(df) == 4 and set(df["theta_t"]) == {0.2, 0.3}
    assert set(df["plant.current_enabled"]) == {True, False}
    assert "runs/s" in capsys.readouterr().out


def test_fmu_error_is_a_row_and_the_instance_recovers(fmu_copy):
    plant, ctrl = fmu_copy
    runs = [dict(method=99, stop=1.0), dict(method=1, stop=1.0)]
    rows = sweep.sweep(runs, "inline", plant_fmu=plant, ctrl_fmu=ctrl, progress=False, frame=False)
    assert "method = 99" in rows[0]["error"] and "scis_total" not in rows[0]
    assert rows[1]["error"] == "" and rows[1]["instance_runs"] == 1
    assert bits(rows[1]["scis_total"]) == bits(
        reference(runs[1] | {"seed": 1, "case": 1}, plant, ctrl)[0]["scis_total"]
    )


def test_task_exception_stops_the_sweep_and_closes_the_cluster(fmu_copy):
    plant, ctrl = fmu_copy
    runs = [dict(stop=1.0), dict(stop=1.0, ctrl_params={"no_such_parameter": 1.0})]
    before = children()
    with pytest.raises(KeyError, match="no_such_parameter"):
        sweep.sweep(runs, plant_fmu=plant, ctrl_fmu=ctrl, n_workers=1, progress=False)
    deadline = time.monotonic() + 10
    while children() - before and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not children() - before, "LocalCluster worker processes still alive"


def test_worker_killed_mid_sweep_loses_nothing(fmu_copy, tmp_path):
    """A LocalCluster of two worker processes; as soon as the store holds two runs, the worker
    that is running one is SIGKILLed. The sweep still completes: Dask runs the lost run again
    (on the other worker, or on the one its nanny restarts), every run is in the store
    exactly once, and each is bitwise the run of an undisturbed sweep."""
    import os
    import signal
    import sqlite3
    import threading

    from distributed import Client

    plant, ctrl = fmu_copy
    runs = sweep.make_runs(seeds=[1, 2, 3, 4, 5], methods=[1], cases=[1, 2], stop=60.0)
    path = tmp_path / "sweep.sqlite"
    killed: dict = {}

    def n_stored():
        try:
            with sqlite3.connect(path, timeout=5) as db:
                return db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        except sqlite3.OperationalError:
            return 0

    with sweep.client(None, n_workers=2) as dask:
        pids = dask.run(os.getpid)  # worker address -> pid

        def killer():
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline and not killed:
                if path.exists() and n_stored() >= 2:
                    busy = [w for w, keys in dask.processing().items() if keys]
                    if busy:
                        killed.update(
                            worker=busy[0],
                            pid=pids[busy[0]],
                            stored=n_stored(),
                            running=list(dask.processing()[busy[0]]),
                        )
                        os.kill(pids[busy[0]], signal.SIGKILL)
                        return
                time.sleep(0.01)

        t = threading.Thread(target=killer, daemon=True)
        t.start()
        info = {}
        rows = sweep.sweep(
            runs,
            dask,
            plant_fmu=plant,
            ctrl_fmu=ctrl,
            digest=True,
            progress=False,
            frame=False,
            store=path,
            info=info,
        )
        t.join(5)
        assert isinstance(dask, Client) and killed, "no worker was killed"
        assert killed["running"] and killed["stored"] < len(runs)  # in the middle of the sweep
        assert (
            not psutil.pid_exists(killed["pid"])
            or psutil.Process(killed["pid"]).status() == psutil.STATUS_ZOMBIE
        )

    assert info["n_computed"] == len(runs) and len(rows) == len(runs)
    assert [r["error"] for r in rows] == [""] * len(runs)
    with sqlite3.connect(path) as db:
        keys = [k for (k,) in db.execute("SELECT key FROM runs")]
    assert len(keys) == len(set(keys)) == len(runs)  # every run once
    # an undisturbed sweep of the same runs (inline: bitwise the Dask one, see above)
    ref = sweep.sweep(
        runs, "inline", plant_fmu=plant, ctrl_fmu=ctrl, digest=True, progress=False, frame=False
    )
    for row, r in zip(rows, ref):
        assert row["record_sha256"] == r["record_sha256"]
        for k in metrics_keys(r):
            assert bits(row[k]) == bits(r[k]), k


def metrics_keys(row):
    return [k for k in row if k not in sweep.RESERVED and k != "method_name" and not isinstance(row[k], str)]
