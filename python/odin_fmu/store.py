"""The store of finished runs: one SQLite file in the results folder, one row per run.

    from odin_fmu.store import Store, run_key
    st = Store("results/sweep.sqlite")
    key, spec = run_key(run, fmus={"plant": sha_p, "ctrl": sha_c}, digest=False)
    st.put(key, spec, row, result=None, session="...")   # committed before it returns
    st.load([key])                                        # {key: (row, has_result)}

`odin_fmu.sweep.sweep` writes each run here as soon as its row reaches the client, so a sweep
or a reproduction that is killed keeps every run it had finished; run again with the same
store it computes only the runs whose keys are missing (docs/sweeps.md).

The key is the SHA-256 of a canonical JSON text (`spec`, kept beside the row for a reader)
of everything that decides a run's row: case, method, seed, start, stop, step, the
controller and plant overrides, any label keys of the run, a caller's context (the preset of
`odin-fmu reproduce`), whether the record digest is asked for, the SHA-256 of both FMU files,
the SHA-256 of the Python modules that compute a row (`CODE`) and the numpy and fmpy
versions. A run whose key is stored would be recomputed bit for bit (the runs are
deterministic: a CoSim reset through fmi2Reset gives the results of a fresh one, see
python/tests/package/test_sweep.py), so reusing it loses nothing; any change of FMU or code gives new
keys and the old rows are left unused. Python's JSON writes a float as its shortest
round-trip text, so two equal floats give the same key and two different ones different keys
(1 and 1.0 differ, which at worst recomputes a run).

The row is stored as a pickle (numpy scalars, NaN and -0.0 come back as they went in), the
record of a `keep` run (the `odin_fmu.master.Result`) as a zlib-compressed pickle beside it.
The file is the user's own results, read by the user's own program, as the Parquet table
beside it; a store from an unknown source should not be opened (a pickle can run code).
Each put is one transaction in WAL mode: a process killed at any instant leaves every
committed run readable and no partial one.
"""

from __future__ import annotations

import hashlib
import json
import pickle
import sqlite3
import time
import zlib
from pathlib import Path

SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    key TEXT PRIMARY KEY,      -- SHA-256 of spec
    spec TEXT NOT NULL,        -- canonical JSON of what decides the run
    row BLOB NOT NULL,         -- pickle of the sweep's row (no Result)
    result BLOB,               -- zlib(pickle(Result)) of a keep run, else NULL
    session TEXT NOT NULL,     -- the sweep call that computed it
    finished REAL NOT NULL     -- time.time() when it was stored
)
"""

CODE_MODULES = ("master", "metrics", "slave", "slave2", "slave3", "sweep")
"""The modules of this package whose code decides a row (their source is in every key)."""


def _code_digest() -> str:
    h = hashlib.sha256()
    here = Path(__file__).parent
    for m in CODE_MODULES:
        h.update(m.encode() + b"\0" + (here / f"{m}.py").read_bytes() + b"\0")
    return h.hexdigest()


def _versions() -> dict:
    out = {}
    for m in ("numpy", "fmpy"):
        try:
            out[m] = __import__(m).__version__
        except Exception:  # noqa: BLE001 - a missing module gives its own key
            out[m] = None
    return out


CODE = _code_digest()
VERSIONS = _versions()


def _plain(x):
    """numpy scalars and arrays as JSON values (their exact Python equivalents)."""
    if hasattr(x, "tolist"):
        return x.tolist()
    raise TypeError(f"{type(x).__name__} in a run's definition: not a JSON value")


def run_key(run: dict, fmus: dict, digest: bool, context: dict | None = None) -> tuple[str, str]:
    """(key, spec) of a normalized run dict (`odin_fmu.sweep._normalize`). Left out: the run's
    position (`run_index`) and whether its record is wanted (`keep`, see `Store.load`)."""
    spec = {k: v for k, v in run.items() if k not in ("run_index", "keep")}
    spec.update(
        _fmus=fmus, _code=CODE, _versions=VERSIONS, _digest=bool(digest), _context=dict(context or {})
    )
    text = json.dumps(spec, sort_keys=True, separators=(",", ":"), default=_plain)
    return hashlib.sha256(text.encode()).hexdigest(), text


class Store:
    """One SQLite file of finished runs (created with its folder if missing)."""

    def __init__(self, path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.db = sqlite3.connect(self.path, timeout=60.0)
        self.db.execute("PRAGMA journal_mode=WAL")
        self.db.execute("PRAGMA synchronous=NORMAL")  # a killed process loses no commit
        self.db.execute(SCHEMA)
        self.db.commit()

    def close(self) -> None:
        self.db.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def put(self, key: str, spec: str, row: dict, result=None, session: str = "") -> None:
        """Store one run (replacing a row of the same key) and commit."""
        blob = pickle.dumps(row, protocol=pickle.HIGHEST_PROTOCOL)
        res = (
            None
            if result is None
            else zlib.compress(pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL), 1)
        )
        with self.db:
            self.db.execute(
                "INSERT OR REPLACE INTO runs VALUES (?, ?, ?, ?, ?, ?)",
                (key, spec, blob, res, session, time.time()),
            )

    def load(self, keys) -> dict:
        """{key: (row, has_result)} for the given keys that are stored."""
        out = {}
        keys = list(dict.fromkeys(keys))
        for i in range(0, len(keys), 500):
            part = keys[i : i + 500]
            q = f"SELECT key, row, result IS NOT NULL FROM runs WHERE key IN ({','.join('?' * len(part))})"
            for key, blob, has in self.db.execute(q, part):
                out[key] = (pickle.loads(blob), bool(has))
        return out

    def result(self, key: str):
        """The stored Result of a keep run (None if it has none)."""
        got = self.db.execute("SELECT result FROM runs WHERE key = ?", (key,)).fetchone()
        return None if got is None or got[0] is None else pickle.loads(zlib.decompress(got[0]))

    def sessions(self) -> dict:
        """{session: number of runs it stored}."""
        return dict(self.db.execute("SELECT session, COUNT(*) FROM runs GROUP BY session"))

    def __len__(self) -> int:
        return self.db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
