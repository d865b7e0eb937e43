"""Sweeps and reproductions that lose nothing: every finished run is in the store
(odin_fmu.store) at once, and a sweep or a reproduction run again with the same store
computes only the runs that are missing (docs/sweeps.md).

The kill tests SIGKILL a subprocess running `odin-fmu sweep` (the client, with its
LocalCluster) or `odin-fmu reproduce` while it is in the middle of its runs, then run the same
command again: the runs stored by the killed process are taken as they are (same session, same
bytes), only the others are computed, and the final table is that of an undisturbed run, bit
for bit (the columns that measure an execution, wall_s, cpu_s, worker and instance_runs,
aside: they differ between any two executions).
"""

import csv
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import psutil
import pytest

from odin_fmu import store, sweep
from odin_fmu.cli import reproduce as reproduce_cli
from odin_fmu.cli import sweep as sweep_cli

EXECUTION = ["wall_s", "cpu_s", "worker", "instance_runs"]
"""Columns that measure one execution of a run, not its result."""


@pytest.fixture(scope="module")
def fmu_dir(fmus, tmp_path_factory):
    """A private copy of both FMUs: the subprocesses find them through ODIN_DIST."""
    d = tmp_path_factory.mktemp("resume_fmus")
    for p in fmus:
        shutil.copy2(p, d / Path(p).name)
    return d


def stored(path) -> int:
    """Runs in the store at `path` (0 while it does not exist yet)."""
    if not Path(path).exists():
        return 0
    try:
        with sqlite3.connect(path, timeout=5) as db:
            return db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    except sqlite3.OperationalError:  # the table is not made yet
        return 0


def snapshot(path) -> dict:
    """key -> (row bytes, session) of every stored run."""
    with sqlite3.connect(path) as db:
        return {k: (bytes(r), s) for k, r, s in db.execute("SELECT key, row, session FROM runs")}


def kill_when_stored(cmd, store_path, at_least, env, timeout=120.0) -> int:
    """Start `cmd` in a session of its own, SIGKILL it as soon as `store_path` holds
    `at_least` runs, kill what it left of its process group, and return the number stored."""
    Path(store_path).parent.mkdir(parents=True, exist_ok=True)
    log = Path(store_path).with_name("killed.log").open("w+")  # a file: a pipe could fill
    p = subprocess.Popen(cmd, env=env, start_new_session=True, stdout=log, stderr=log)
    deadline = time.monotonic() + timeout
    try:
        while stored(store_path) < at_least:
            if p.poll() is not None:
                log.seek(0)
                pytest.fail(f"finished before the kill: {log.read()[-2000:]}")
            if time.monotonic() > deadline:
                pytest.fail("no run stored in time")
            time.sleep(0.01)
        p.send_signal(signal.SIGKILL)
        assert p.wait(30) == -signal.SIGKILL
    finally:
        if p.poll() is None:
            p.kill()
            p.wait(30)
        log.close()
        # the LocalCluster's worker processes exit when their parent dies; what is left of the
        # group we started (nothing, normally) is ended by its id
        deadline = time.monotonic() + 10
        while _group(p.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        for q in _group(p.pid):
            q.kill()
    return stored(store_path)


def _group(pgid) -> list:
    out = []
    for q in psutil.process_iter(["pid"]):
        try:
            if os.getpgid(q.pid) == pgid:
                out.append(q)
        except (ProcessLookupError, psutil.NoSuchProcess):
            pass
    return out


def env_for(fmu_dir) -> dict:
    return {**os.environ, "ODIN_DIST": str(fmu_dir), "PYTHONUNBUFFERED": "1"}


def same_bits(a: pd.DataFrame, b: pd.DataFrame, drop=EXECUTION):
    """Equal columns, dtypes and values, floats bit for bit (NaN == NaN, 0.0 != -0.0)."""
    a, b = a.drop(columns=drop, errors="ignore"), b.drop(columns=drop, errors="ignore")
    assert list(a.columns) == list(b.columns)
    assert list(a.dtypes) == list(b.dtypes)
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), c
        else:
            assert list(x) == list(y), c


# ---------------------------------------------------------------------------- the store
def test_key_is_everything_that_decides_a_run():
    run = sweep._normalize(dict(case=2, method=1, seed=3, stop=5.0, ctrl_params={"r5": 3.0}), 0)
    fmus = {"plant": "a" * 64, "ctrl": "b" * 64}
    key, spec = store.run_key(run, fmus, digest=False)
    assert store.run_key({**run, "run_index": 7, "keep": True}, fmus, False)[0] == key
    assert json.loads(spec)["ctrl_params"] == {"r5": 3.0} and json.loads(spec)["_fmus"] == fmus
    changed = [
        dict(run, seed=4),
        dict(run, stop=5.000000000000001),
        dict(run, step=0.02),
        dict(run, ctrl_params={"r5": 3.5}),
        dict(run, plant_params={"current_enabled": False}),
        dict(run, method=4),
        dict(run, case=1),
        dict(run, label="x"),
    ]
    keys = {store.run_key(r, fmus, False)[0] for r in changed}
    keys |= {
        store.run_key(run, {**fmus, "ctrl": "c" * 64}, False)[0],
        store.run_key(run, fmus, True)[0],
        store.run_key(run, fmus, False, {"preset": "printed"})[0],
    }
    assert key not in keys and len(keys) == len(changed) + 3


def test_inline_resume_takes_stored_runs_and_records(fmus, tmp_path):
    """A second sweep with the same store computes nothing and returns the same rows (and the
    kept record); one more seed computes one run; resume=False computes all again."""
    path = tmp_path / "s.sqlite"
    runs = sweep.make_runs(seeds=[1, 2], methods=[1], cases=[2], stop=1.0)
    runs[0]["keep"] = True
    kw = dict(plant_fmu=fmus[0], ctrl_fmu=fmus[1], digest=True, progress=False, frame=False, store=path)
    info1, info2, info3, info4 = {}, {}, {}, {}
    first = sweep.sweep(runs, "inline", info=info1, **kw)
    assert (info1["n_computed"], info1["n_reused"]) == (2, 0) and stored(path) == 2
    again = sweep.sweep(runs, "inline", info=info2, **kw)
    assert (info2["n_computed"], info2["n_reused"]) == (0, 2)
    for a, b in zip(first, again):
        ra, rb = a.pop("result", None), b.pop("result", None)
        assert a.keys() == b.keys() and all(
            (float(a[k]).hex() == float(b[k]).hex()) if isinstance(a[k], float) else a[k] == b[k] for k in a
        )
        if ra is not None:
            assert sweep.record_digest(ra) == sweep.record_digest(rb) == a["record_sha256"]
    more = sweep.make_runs(seeds=[1, 2, 3], methods=[1], cases=[2], stop=1.0)
    sweep.sweep(more, "inline", info=info3, **kw)
    assert (info3["n_computed"], info3["n_reused"]) == (1, 2) and stored(path) == 3
    sweep.sweep(more, "inline", info=info4, resume=False, **kw)
    assert (info4["n_computed"], info4["n_reused"]) == (3, 0) and stored(path) == 3
    with store.Store(path) as st:
        assert list(st.sessions().values()) == [3]  # every row replaced by the last session


# ---------------------------------------------------------------------------- kill -9
SWEEP_ARGS = [
    "--seeds",
    "4",
    "--cases",
    "1",
    "2",
    "--methods",
    "1",
    "--stop",
    "60",
    "--digest",
    "--no-build",
    "--no-progress",
]
N_SWEEP = 8


def test_sweep_client_killed_then_resumed(fmu_dir, tmp_path, monkeypatch):
    """SIGKILL the `odin-fmu sweep` process (client, scheduler and the LocalCluster's parent)
    after its third stored run; the same command again computes only the missing runs, keeps
    the stored ones untouched, and writes the undisturbed table."""
    out = tmp_path / "killed" / "sweep.parquet"
    cmd = [sys.executable, "-m", "odin_fmu", "sweep", *SWEEP_ARGS, "--workers", "2", "--out", str(out)]
    k = kill_when_stored(cmd, out.with_suffix(".sqlite"), 3, env_for(fmu_dir))
    assert 3 <= k < N_SWEEP and not out.exists()
    before = snapshot(out.with_suffix(".sqlite"))
    assert len(set(s for _, s in before.values())) == 1

    # the same command again (in this process): the missing runs only
    monkeypatch.setenv("ODIN_DIST", str(fmu_dir))
    assert sweep_cli.main(SWEEP_ARGS + ["--workers", "2", "--out", str(out)]) == 0
    ref_out = tmp_path / "undisturbed" / "sweep.parquet"
    assert sweep_cli.main(SWEEP_ARGS + ["--scheduler", "inline", "--out", str(ref_out)]) == 0
    info = json.loads(out.with_suffix(".json").read_text())
    assert (info["n_reused"], info["n_computed"]) == (k, N_SWEEP - k)
    after = snapshot(out.with_suffix(".sqlite"))
    assert len(after) == N_SWEEP
    assert {key: after[key] for key in before} == before  # the killed run's rows, as they were
    sessions = [s for _, s in after.values()]
    assert sorted(sessions.count(s) for s in set(sessions)) == sorted([k, N_SWEEP - k])

    got, ref = pd.read_parquet(out), pd.read_parquet(ref_out)
    assert list(got["run_index"]) == list(range(N_SWEEP)) and got["error"].eq("").all()
    assert got["record_sha256"].nunique() == N_SWEEP  # each run once, each its own record
    same_bits(got, ref)


REPRO_ARGS = [
    "--seeds",
    "2",
    "--cases",
    "1",
    "--methods",
    "1",
    "2",
    "--stop",
    "60",
    "--no-figures",
    "--no-build",
    "--scheduler",
    "inline",
]
N_REPRO = 4


def test_reproduce_killed_then_resumed(fmu_dir, tmp_path, monkeypatch):
    out, ref = tmp_path / "killed", tmp_path / "undisturbed"
    cmd = [sys.executable, "-m", "odin_fmu", "reproduce", *REPRO_ARGS, "--out", str(out)]
    k = kill_when_stored(cmd, out / "runs.sqlite", 1, env_for(fmu_dir))
    assert 1 <= k < N_REPRO and not (out / "tables.md").exists()
    before = snapshot(out / "runs.sqlite")

    monkeypatch.setenv("ODIN_DIST", str(fmu_dir))
    assert reproduce_cli.main(REPRO_ARGS + ["--out", str(out)]) == 0
    assert reproduce_cli.main(REPRO_ARGS + ["--out", str(ref)]) == 0
    info = json.loads((out / "run_info.json").read_text())["sweep"]
    assert (info["n_reused"], info["n_computed"]) == (k, N_REPRO - k)
    after = snapshot(out / "runs.sqlite")
    assert len(after) == N_REPRO and {key: after[key] for key in before} == before

    assert (out / "tables.md").read_bytes() == (ref / "tables.md").read_bytes()
    # the CSVs as text, less what measures the execution (a run's wall_s, and its statistics)
    for name in ("runs.csv", "summary.csv", "ratios.csv"):
        got, want = read_csv(out / name), read_csv(ref / name)
        assert got == want and got, name
    assert len(read_csv(out / "runs.csv")) == N_REPRO


def read_csv(path) -> list[dict]:
    with path.open(newline="") as f:
        return [
            {k: v for k, v in r.items() if k != "wall_s"}
            for r in csv.DictReader(f)
            if r.get("metric") != "wall_s"
        ]


def test_cli_resumes_by_default_and_no_resume_recomputes(fmu_dir, tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("ODIN_DIST", str(fmu_dir))
    out, st = tmp_path / "s.csv", tmp_path / "elsewhere" / "store.sqlite"
    args = [
        "--seeds",
        "2",
        "--cases",
        "1",
        "--methods",
        "1",
        "--stop",
        "1",
        "--scheduler",
        "inline",
        "--out",
        str(out),
        "--store",
        str(st),
        "--no-build",
        "--no-progress",
    ]
    counts = []
    for extra in ([], [], ["--no-resume"]):
        assert sweep_cli.main(args + extra) == 0
        info = json.loads(out.with_suffix(".json").read_text())
        counts.append((info["n_computed"], info["n_reused"]))
        assert info["store"] == str(st) and len(pd.read_csv(out)) == 2
    assert counts == [(2, 0), (0, 2), (2, 0)]
    assert stored(st) == 2 and not out.with_suffix(".sqlite").exists()
    assert "2 from " in capsys.readouterr().out
