"""Monte Carlo sweeps of seeds x methods x cases (x controller/plant parameter grids) on Dask.

    odin-fmu sweep --seeds 100                      # every method the FMU has, cases 1 2
    odin-fmu sweep --seeds 20 --cases 2 --methods 1 4 --grid r5=1,3,10 --grid r6=10,100
    odin-fmu sweep --seeds 1-50 --stop 40 --out results/sweep.csv
    odin-fmu sweep --seeds 100 --scheduler tcp://10.0.0.5:8786   # an existing cluster

By default the runs go to a `dask.distributed.LocalCluster` of worker processes (as many as
CPUs, one thread each) that lives for the sweep; `--scheduler ADDRESS` uses a running
cluster instead (its workers need the FMU paths, e.g. a shared file system, and this package
installed: the tasks are `odin_fmu.sweep` functions, which a worker imports like any other
installed package; nothing is uploaded), `--scheduler inline` runs in this process without
Dask. Each worker thread keeps ONE `odin_fmu.master.CoSim` (one instance of each
FMU), made lazily on its first run and reused through fmi2Reset for every later run; a
different FMU file (path, mtime or size) replaces it.

Output (`--out`, default `results/sweep.parquet`; `.csv` writes CSV): one row per run with
`run_index`, `case`, `method`, `method_name`, `seed`, `start`, `stop`, `step`, every
controller parameter the run overrides (a grid's or `--set`'s; column = the parameter's
name, `ctrl.NAME` if that name is also a result column) and every plant one (`plant.NAME`),
then `error` ('' or the CoSimError's message, which quotes the FMU's own log messages),
`failed_at` (NaN or the failure time), every
metric of `metrics.summarize`, `wall_s` and `cpu_s` (the run's wall and thread CPU time on
its worker), `worker` (host:pid), `instance_runs` (runs that worker's CoSim had made before
this one: > 0 means reused through fmi2Reset) and, with `--digest`, `record_sha256` (SHA-256
of every recorded array, for bitwise comparisons). A run whose FMU returns an error (a
CoSimError) is a row with `error` set and no metrics; any other exception is retried once
on a fresh CoSim, then stops the sweep.
Throughput (runs per second of wall time from the first submission to the last result) is
printed and stored in `<out stem>.json` beside the table and, for Parquet, in the file's
schema metadata (key `odin_sweep`). The FMUs are copied to a private directory for the
sweep (LocalCluster or inline), so a rebuild of dist/ meanwhile does not mix FMU versions;
their SHA-256 are in the JSON.

The store (`odin_fmu.store`; `--store`, default the output with suffix `.sqlite`, e.g.
`results/sweep.sqlite`): each run is written there, in one committed transaction, as soon as
its row reaches the client, keyed by everything that decides it (run keys, overrides, labels,
`--digest`, both FMUs' SHA-256, the code). The sweep resumes by default: a run whose key is
stored is taken from the store and not computed, so a sweep killed at any point (client or
worker, Ctrl-C or SIGKILL) and started again with the same command computes only the runs it
had not finished, and a sweep with more seeds only the new seeds; `--no-resume` computes
every run again and replaces their stored rows. The JSON's `n_reused` and `n_computed` say
which were which; the throughput figures are those of the computed runs (docs/sweeps.md).

Python API (what `odin_fmu.reproduce` calls):

    from odin_fmu import sweep
    runs = sweep.make_runs(seeds=range(1, 21), methods=[1, 4], cases=[1, 2],
                           grid={"r5": [1, 3, 10]}, stop=100.0)
    df = sweep.sweep(runs)            # LocalCluster; or scheduler="tcp://...", a Client, "inline"
    df.attrs["sweep"]["runs_per_s"]
    rows = sweep.sweep(runs, frame=False)      # list of dicts instead of a DataFrame
    df = sweep.sweep(runs, store="results/my.sqlite")   # stored as they finish; resumes

A run is a dict: `case` (1, 2 or None), `method`, `seed`, `stop`, `step`, `start` (defaults
1, 1, 1, 100.0, 0.01, 0.0), `ctrl_params` / `plant_params` (overrides), `keep` (True: the row
also holds the `odin_fmu.master.Result` under "result"; shipped back whole, so keep few), and any
other scalar keys (labels), copied into its row unchanged.
"""

from __future__ import annotations

import contextlib
import hashlib
import itertools
import json
import math
import os
import platform
import shutil
import socket
import sys
import tempfile
import threading
import time
import uuid
from pathlib import Path

import numpy as np

from . import metrics, paths
from .master import METHODS, CoSim, CoSimError

RUN_KEYS = ("case", "method", "seed", "start", "stop", "step")
DEFAULTS = dict(case=1, method=1, seed=1, start=0.0, stop=100.0, step=0.01)
RESERVED = {
    "run_index",
    *RUN_KEYS,
    "method_name",
    "error",
    "failed_at",
    "wall_s",
    "cpu_s",
    "worker",
    "instance_runs",
    "record_sha256",
    "result",
}


# ---------------------------------------------------------------------------- runs
def make_runs(
    seeds=range(1, 11),
    methods=(1,),
    cases=(1, 2),
    grid: dict | None = None,
    plant_grid: dict | None = None,
    ctrl_params: dict | None = None,
    plant_params: dict | None = None,
    stop: float = 100.0,
    step: float = 0.01,
    start: float = 0.0,
    **extra,
) -> list[dict]:
    """The runs of cases x methods x grid points x seeds (seeds innermost). `grid`:
    controller parameter -> values, `plant_grid` likewise for the plant (full product);
    `ctrl_params` / `plant_params`: fixed overrides in every run (the grid's win)."""
    grid, plant_grid = dict(grid or {}), dict(plant_grid or {})
    keys = [("c", k) for k in grid] + [("p", k) for k in plant_grid]
    values = [list(grid[k]) for k in grid] + [list(plant_grid[k]) for k in plant_grid]
    out = []
    for case in cases:
        for method in methods:
            for point in itertools.product(*values):
                cp, pp = dict(ctrl_params or {}), dict(plant_params or {})
                for (kind, name), v in zip(keys, point):
                    (cp if kind == "c" else pp)[name] = v
                for seed in seeds:
                    out.append(
                        dict(
                            case=case,
                            method=int(method),
                            seed=int(seed),
                            start=start,
                            stop=stop,
                            step=step,
                            ctrl_params=dict(cp),
                            plant_params=dict(pp),
                            **extra,
                        )
                    )
    return out


def _normalize(run: dict, index: int) -> dict:
    r = {**DEFAULTS, **run}
    r["ctrl_params"] = dict(r.get("ctrl_params") or {})
    r["plant_params"] = dict(r.get("plant_params") or {})
    if "method" in r["ctrl_params"] or "noise_seed" in r["plant_params"]:
        raise ValueError(f"run {index}: give `method` and `seed` as run keys, not as parameters")
    r["run_index"] = index
    return r


def _param_columns(runs: list[dict], taken: set) -> dict:
    """(kind, name) -> column name for every parameter some run overrides: the controller's
    by name (`ctrl.NAME` if a result column or run key has that name), the plant's `plant.NAME`."""
    cols = {}
    for r in runs:
        for name in r["ctrl_params"]:
            cols[("c", name)] = f"ctrl.{name}" if name in taken else name
        for name in r["plant_params"]:
            cols[("p", name)] = f"plant.{name}"
    return cols


# ---------------------------------------------------------------------------- worker side
_COSIMS: dict = {}
"""Worker-local cache: (thread id, plant file key, controller file key) -> [CoSim, runs made]."""


def _file_key(path) -> tuple:
    p = Path(path).resolve()
    st = p.stat()
    return str(p), st.st_mtime_ns, st.st_size


def worker_cosim(plant_fmu, ctrl_fmu) -> list:
    """This thread's [CoSim, number of runs it has made] for these FMU files, created on
    first use; a CoSim of other files (or older versions) of this thread is closed."""
    tid = threading.get_ident()
    key = (tid, _file_key(plant_fmu), _file_key(ctrl_fmu))
    entry = _COSIMS.get(key)
    if entry is None:
        for k in [k for k in _COSIMS if k[0] == tid]:
            _drop(k)
        entry = _COSIMS[key] = [CoSim(plant_fmu, ctrl_fmu), 0]
    return entry


def _drop(key) -> None:
    entry = _COSIMS.pop(key, None)
    if entry is not None:
        try:
            entry[0].close()
        except Exception:  # noqa: BLE001 - a broken instance: nothing left to free
            pass


def close_worker_cosims() -> int:
    """Free every cached CoSim of this process (returns how many)."""
    keys = list(_COSIMS)
    for k in keys:
        _drop(k)
    return len(keys)


def record_digest(res) -> str:
    """SHA-256 over t and every recorded array (name, dtype, shape, bytes), sorted by name."""
    h = hashlib.sha256()
    for prefix, d in (("t", {"t": res.t}), ("plant.", res.plant), ("ctrl.", res.ctrl)):
        for name in sorted(d):
            a = np.ascontiguousarray(d[name])
            h.update(f"{prefix}{name}:{a.dtype.str}:{a.shape};".encode())
            h.update(a.data)
    return h.hexdigest()


def run_one(run: dict, plant_fmu, ctrl_fmu, digest: bool = False, cosim=None) -> dict:
    """Execute one run (a normalized run dict) and return its row. `cosim`: use this CoSim
    instead of the worker-local one (the reference runs of the tests)."""
    t0, c0 = time.perf_counter(), time.thread_time()
    if cosim is None:
        entry = worker_cosim(plant_fmu, ctrl_fmu)
        cs, n_before = entry
    else:
        entry, cs, n_before = None, cosim, 0
    args = dict(
        case=run["case"],
        method=run["method"],
        seed=run["seed"],
        start=run["start"],
        stop=run["stop"],
        step=run["step"],
        ctrl_params=run["ctrl_params"] or None,
        plant_params=run["plant_params"] or None,
    )
    row: dict = {"error": "", "failed_at": math.nan}
    try:
        try:
            res = cs.run(**args)
        finally:
            if entry is not None:
                entry[1] += 1
        row.update(metrics.summarize(res))
    except CoSimError as exc:
        res = getattr(exc, "result", None)
        row.update(error=str(exc), failed_at=float(getattr(exc, "t", math.nan)))
    except Exception:
        if entry is not None:  # an instance in an unknown state: never reuse it
            for k in [k for k, v in _COSIMS.items() if v is entry]:
                _drop(k)
        raise
    if digest:
        row["record_sha256"] = record_digest(res) if res is not None else ""
    row.update(
        wall_s=time.perf_counter() - t0,
        cpu_s=time.thread_time() - c0,
        worker=f"{socket.gethostname()}:{os.getpid()}",
        instance_runs=n_before,
    )
    if run.get("keep"):
        row["result"] = res
    return row


def _task(run, plant_fmu, ctrl_fmu, digest):
    """The Dask task: one run, retried once on a fresh CoSim if it fails other than by an
    FMU error (e.g. an FMU file replaced while it was being read)."""
    try:
        return run_one(run, plant_fmu, ctrl_fmu, digest)
    except Exception:  # noqa: BLE001
        time.sleep(0.5)
        return run_one(run, plant_fmu, ctrl_fmu, digest)


# ---------------------------------------------------------------------------- client side
def _sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def copy_fmus(plant_fmu, ctrl_fmu) -> tuple[Path, Path, Path]:
    """Copy both FMUs into a private directory (one consistent version for a sweep or a
    study): (the directory, to remove when done; the plant's copy; the controller's)."""
    for attempt in range(3):
        d = Path(tempfile.mkdtemp(prefix="odin_sweep_fmus_"))
        try:
            p, c = d / Path(plant_fmu).name, d / Path(ctrl_fmu).name
            shutil.copy2(plant_fmu, p)
            shutil.copy2(ctrl_fmu, c)
            import zipfile

            for f in (p, c):  # a copy taken while fmu-build was writing is not a valid zip
                with zipfile.ZipFile(f) as z:
                    if z.testzip() is not None:
                        raise zipfile.BadZipFile(f"{f}: corrupt member")
            return d, p, c
        except Exception:  # noqa: BLE001
            shutil.rmtree(d, ignore_errors=True)
            if attempt == 2:
                raise
            time.sleep(2.0)


def _local_cluster(n_workers, threads_per_worker):
    from distributed import LocalCluster

    # the workers run this interpreter and import odin_fmu as installed (no upload, no path)
    return LocalCluster(
        n_workers=n_workers or os.cpu_count() or 1,
        threads_per_worker=threads_per_worker,
        processes=True,
        dashboard_address=None,
        # no dashboard; the scheduler's HTTP routes on a free port, not 8787
        scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},
    )


@contextlib.contextmanager
def client(scheduler=None, n_workers: int | None = None, threads_per_worker: int = 1):
    """A Dask client for `scheduler` (as in `sweep`): None -> a LocalCluster of our own
    (processes, `n_workers` default CPU count), closed on exit with its client; an address ->
    a client of that cluster, closed on exit (the cluster stays); a `distributed.Client` ->
    itself, left open."""
    from distributed import Client

    cluster = _local_cluster(n_workers, threads_per_worker) if scheduler is None else None
    if cluster is not None:
        c = Client(cluster)
    elif isinstance(scheduler, str):
        c = Client(scheduler)
    else:
        c = scheduler
    try:
        yield c
    finally:
        if cluster is not None or isinstance(scheduler, str):
            c.close()
        if cluster is not None:
            cluster.close()


def sweep(
    runs: list[dict],
    scheduler=None,
    *,
    plant_fmu=None,
    ctrl_fmu=None,
    n_workers: int | None = None,
    threads_per_worker: int = 1,
    progress: bool = True,
    digest: bool = False,
    frame: bool = True,
    out=None,
    snapshot: bool | None = None,
    info: dict | None = None,
    dist=None,
    store=None,
    resume: bool = True,
    context: dict | None = None,
):
    """Run every run dict (see the module doc) and return one row per run, in the order of
    `runs`: a pandas DataFrame (`frame=True`; `df.attrs["sweep"]` holds the throughput and
    environment) or a list of dicts.

    scheduler: None -> a LocalCluster (processes, `n_workers` default CPU count,
    `threads_per_worker`), closed on return; an address "tcp://host:port" -> that cluster
    (left running; its workers must have odin_fmu installed); a `distributed.Client` -> used
    as is; "inline" -> this process, no Dask.
    plant_fmu / ctrl_fmu: default the FMUs of `dist` (`odin_fmu.paths`: ODIN_DIST or dist/).
    snapshot: copy the FMUs to a private directory first (default: unless the workers are
    remote, which need paths they can read). digest: add `record_sha256`. out: also write the
    table (.parquet or .csv) and `<stem>.json`. info: a dict to fill with the same summary.
    store: a path (or `odin_fmu.store.Store`) where each finished run is written as soon as
    its row arrives; with `resume` (default) the runs already there under the same key
    (`odin_fmu.store.run_key`: the run, `context`, `digest`, both FMUs' SHA-256, the code)
    are taken from it and only the others computed; `resume=False` computes every run and
    replaces their stored rows. None: no store."""
    runs = [_normalize(r, i) for i, r in enumerate(runs)]
    if plant_fmu is None or ctrl_fmu is None:
        p_def, c_def = paths.require_fmus(dist)
        plant_fmu, ctrl_fmu = plant_fmu or p_def, ctrl_fmu or c_def
    plant_fmu, ctrl_fmu = Path(plant_fmu).resolve(), Path(ctrl_fmu).resolve()
    remote = scheduler is not None and scheduler != "inline"
    remote = remote and not (hasattr(scheduler, "cluster") and _is_local(scheduler))
    snapshot = (not remote) if snapshot is None else snapshot
    summary = dict(
        n_runs=len(runs),
        plant_fmu=str(plant_fmu),
        ctrl_fmu=str(ctrl_fmu),
        plant_sha256=_sha256(plant_fmu),
        ctrl_sha256=_sha256(ctrl_fmu),
    )
    tmp = None
    clients = contextlib.ExitStack()
    t_setup = time.perf_counter()
    try:
        if snapshot:
            tmp, plant_fmu, ctrl_fmu = copy_fmus(plant_fmu, ctrl_fmu)
            summary.update(plant_sha256=_sha256(plant_fmu), ctrl_sha256=_sha256(ctrl_fmu))
        # the store: what is there already, and a writer for each run as it finishes
        st = None if store is None else clients.enter_context(_open_store(store))
        rows, todo, sink = _from_store(st, runs, summary, digest, resume, context)
        if not todo:
            setup_s, t0 = time.perf_counter() - t_setup, time.perf_counter()
            summary.update(scheduler="none (every run from the store)", n_workers=0, threads_per_worker=0)
            t1 = t0
        elif scheduler == "inline":
            setup_s = time.perf_counter() - t_setup
            summary.update(scheduler="inline", n_workers=1, threads_per_worker=1)
            t0 = time.perf_counter()
            rows = _collect(
                ((r, run_one(r, plant_fmu, ctrl_fmu, digest)) for r in todo), rows, progress, sink
            )
            t1 = time.perf_counter()
            close_worker_cosims()
        else:
            from distributed import as_completed

            dask = clients.enter_context(client(scheduler, n_workers, threads_per_worker))
            nthreads = dask.nthreads()
            summary.update(
                scheduler=dask.scheduler.address if scheduler is not None else "LocalCluster",
                n_workers=len(nthreads),
                threads_per_worker=max(nthreads.values(), default=0),
            )
            setup_s = time.perf_counter() - t_setup
            t0 = time.perf_counter()
            futs = dask.map(
                _task, todo, plant_fmu=str(plant_fmu), ctrl_fmu=str(ctrl_fmu), digest=digest, pure=False
            )
            index = {f.key: r for f, r in zip(futs, todo)}
            pending = {f.key: f for f in futs}
            del futs

            def results():
                # a future is let go once its row is here (and stored): a worker lost later
                # then costs only the runs it was running, not the results it still held
                for f in as_completed(list(pending.values())):
                    row = f.result()
                    del pending[f.key]
                    yield index[f.key], row

            try:
                rows = _collect(results(), rows, progress, sink)
            except BaseException:
                dask.cancel(list(pending.values()))  # a task raised (or Ctrl-C): stop the rest
                raise
            t1 = time.perf_counter()
            del pending, index
            if isinstance(scheduler, str):  # a shared cluster: free our FMU instances there
                dask.run(close_worker_cosims)
    finally:
        t_close = time.perf_counter()
        clients.close()  # ours; a Client passed in stays open
        close_s = time.perf_counter() - t_close
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    wall = t1 - t0
    done = [rows[r["run_index"]] for r in todo]  # the runs computed now (the rates are theirs)
    busy = sum(r["wall_s"] for r in done)
    cpu = sum(r["cpu_s"] for r in done)
    slots = max(1, summary["n_workers"] * summary["threads_per_worker"])
    summary.update(
        wall_s=wall,
        runs_per_s=len(done) / wall if wall > 0 else math.nan,
        setup_s=setup_s,
        close_s=close_s,
        run_wall_sum_s=busy,
        run_wall_mean_s=busy / len(done) if done else math.nan,
        run_cpu_sum_s=cpu,
        run_cpu_mean_s=cpu / len(done) if done else math.nan,
        # busy share of the worker slots; and the rate if every slot had a free core
        parallel_efficiency=busy / (wall * slots) if wall > 0 else math.nan,
        cpu_bound_runs_per_s=slots * len(done) / cpu if cpu > 0 else math.nan,
        n_failed=sum(1 for r in rows if r["error"]),
        instances=len({r["worker"] for r in done}),
        digest=digest,
        versions=_versions(),
        cpu_count=os.cpu_count(),
        platform=platform.platform(),
        finished=time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    )
    if info is not None:
        info.update(summary)
    if progress:
        reused = f" ({summary['n_reused']} more from the store)" if summary["n_reused"] else ""
        print(
            f"{len(done)} runs{reused} in {wall:.1f} s: {summary['runs_per_s']:.2f} runs/s on "
            f"{summary['n_workers']} x {summary['threads_per_worker']} "
            f"(mean run {summary['run_wall_mean_s']:.3f} s wall, {summary['run_cpu_mean_s']:.3f} s "
            f"CPU; parallel efficiency "
            f"{summary['parallel_efficiency']:.2f}; setup {setup_s:.1f} s)",
            file=sys.stderr,
        )
    if out is not None or frame:
        df = to_frame(rows, runs)
        df.attrs["sweep"] = summary
        if out is not None:
            write(df, out, summary)
        if frame:
            return df
    return _flat_rows(rows, runs)


def _is_local(client) -> bool:
    from distributed import LocalCluster

    return isinstance(getattr(client, "cluster", None), LocalCluster)


def _open_store(store):
    """A Store for `store` (a path, closed on exit; a Store, left open)."""
    from .store import Store

    if isinstance(store, Store):
        return contextlib.nullcontext(store)
    return Store(store)


def _from_store(st, runs, summary, digest, resume, context):
    """(rows by run_index with the stored runs filled in, the runs to compute, the function
    that stores a finished row). Without a store: nothing filled in, every run, no-op."""
    rows: list = [None] * len(runs)
    summary.update(n_reused=0, n_computed=len(runs), store=None, session=None)
    if st is None:
        return rows, list(runs), lambda run, row: None
    from .store import run_key

    session = f"{socket.gethostname()}:{os.getpid()}:{uuid.uuid4().hex[:12]}"
    fmus = {"plant": summary["plant_sha256"], "ctrl": summary["ctrl_sha256"]}
    keys = {r["run_index"]: run_key(r, fmus, digest, context) for r in runs}
    have = st.load(k for k, _ in keys.values()) if resume else {}
    todo = []
    for r in runs:
        key = keys[r["run_index"]][0]
        got = have.get(key)
        if got is None or (r.get("keep") and not got[1]):  # missing, or its record is
            todo.append(r)
            continue
        row = got[0]
        if r.get("keep"):
            row["result"] = st.result(key)
        rows[r["run_index"]] = row
    summary.update(n_reused=len(runs) - len(todo), n_computed=len(todo), store=str(st.path), session=session)

    def sink(run, row):
        key, spec = keys[run["run_index"]]
        st.put(
            key,
            spec,
            {k: v for k, v in row.items() if k != "result"},
            row.get("result") if run.get("keep") else None,
            session,
        )

    return rows, todo, sink


def _collect(pairs, rows, progress, sink) -> list[dict]:
    """Rows by run_index (`rows`, None where still missing, filled in), each stored by
    `sink` as it arrives, with a tqdm bar (runs/s) over completions."""
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=sum(r is None for r in rows), unit="run", desc="sweep", smoothing=0.1)
    try:
        for run, row in pairs:
            sink(run, row)
            rows[run["run_index"]] = row
            if bar is not None:
                bar.update()
                if row["error"]:
                    bar.set_postfix_str(
                        f"failed: case {run['case']} method {run['method']} seed {run['seed']}"
                    )
    finally:
        if bar is not None:
            bar.close()
    return rows


def _flat_rows(rows, runs) -> list[dict]:
    """Each row: run_index, run keys, method_name, parameter columns, extra keys, results."""
    cols = _param_columns(runs, RESERVED | {k for r in rows for k in r})
    out = []
    for run, row in zip(runs, rows):
        d = {"run_index": run["run_index"], **{k: run[k] for k in RUN_KEYS}}
        d["method_name"] = METHODS.get(run["method"], str(run["method"]))
        for name, v in run["ctrl_params"].items():
            d[cols[("c", name)]] = v
        for name, v in run["plant_params"].items():
            d[cols[("p", name)]] = v
        for k, v in run.items():
            if k not in d and k not in ("ctrl_params", "plant_params", "keep", "run_index"):
                d[k] = v
        d.update(row)
        out.append(d)
    return out


def to_frame(rows, runs):
    """The rows as a DataFrame; columns in row order, a completed run's first (a failed
    run's row has no metric keys)."""
    import pandas as pd

    flat = _flat_rows(rows, runs)
    first = sorted(flat, key=lambda r: bool(r.get("error")))
    return pd.DataFrame(flat, columns=list(dict.fromkeys(k for r in first for k in r)))


def write(df, out, summary) -> None:
    """The table to `out` (.parquet via pyarrow, or .csv) and the summary to `<stem>.json`."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    df = df.drop(columns=[c for c in ("result",) if c in df.columns])
    if out.suffix == ".csv":
        df.to_csv(out, index=False)
    elif out.suffix in (".parquet", ".pq"):
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pandas(df, preserve_index=False)
        meta = dict(table.schema.metadata or {})
        meta[b"odin_sweep"] = json.dumps(summary, default=str).encode()
        pq.write_table(table.replace_schema_metadata(meta), out)
    else:
        raise ValueError(f"{out}: the output must end in .parquet or .csv")
    out.with_suffix(".json").write_text(
        json.dumps({**summary, "table": str(out)}, indent=2, default=str) + "\n"
    )


def _versions() -> dict:
    out = {"python": platform.python_version()}
    for m in ("numpy", "fmpy", "dask", "distributed", "pandas", "pyarrow"):
        try:
            out[m] = __import__(m).__version__
        except Exception:  # noqa: BLE001
            out[m] = None
    return out


# ---------------------------------------------------------------------------- parameters by name
def split_params(items: dict, cs) -> tuple[dict, dict]:
    """Sort NAME -> value into (controller, plant) by the FMUs' variables; `ctrl.NAME` /
    `plant.NAME` choose explicitly (needed for a name both FMUs have)."""
    ctrl, plant = {}, {}
    for name, v in items.items():
        kind, _, bare = name.partition(".") if name.startswith(("ctrl.", "plant.")) else ("", "", name)
        has = {k: _has(s, bare) for k, s in (("ctrl", cs.ctrl), ("plant", cs.plant))}
        if not kind:
            if has["ctrl"] and has["plant"]:
                raise SystemExit(f"{name}: both FMUs have it; write ctrl.{name} or plant.{name}")
            kind = "ctrl" if has["ctrl"] else "plant" if has["plant"] else ""
        if not kind or not has[kind]:
            raise SystemExit(f"{name}: no such parameter in the {kind or 'controller or plant'} FMU")
        if (kind, bare) in (("ctrl", "method"), ("plant", "noise_seed")):
            raise SystemExit(f"{name}: use --methods / --seeds")
        (ctrl if kind == "ctrl" else plant)[bare] = v
    return ctrl, plant


def _has(slave, name) -> bool:
    try:
        return slave.lookup(name)[0].causality == "parameter"
    except KeyError:
        return False
