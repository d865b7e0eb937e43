"""Evaluate many points at once on the Dask sweep: point -> runs (case x method x seed) -> objective.

One `Evaluator` holds a Dask client (a LocalCluster of its own, an address, or "inline") and a
private copy of the FMUs for the whole study, so every worker keeps its reused CoSim between
batches. `evaluate(points)` returns one `objective.evaluate` dict per point, in order.
"""

from __future__ import annotations

import contextlib
import shutil

from .. import paths, sweep
from . import objective, space


class Evaluator:
    """Runs points on the sweep. seeds: the seeds of every point; case: 1 (the fitted case)."""

    def __init__(
        self,
        seeds=(1, 2, 3, 4, 5),
        case: int = 1,
        stop: float = 100.0,
        reconstruction_weight: float = 0.0,
        scheduler=None,
        n_workers: int | None = None,
        dist=None,
        fixed: dict | None = None,
    ):
        self.seeds, self.case, self.stop = tuple(seeds), case, stop
        self.reconstruction_weight = reconstruction_weight
        self.methods = (1, 2, 3) if reconstruction_weight > 0 else (1,)
        self.fixed = dict(fixed or {})  # factor values every point shares (not searched)
        plant, ctrl = paths.require_fmus(dist)
        self._tmp, self.plant_fmu, self.ctrl_fmu = sweep.copy_fmus(plant, ctrl)
        self._client = contextlib.ExitStack()  # the Dask client of the whole study
        self.client = None
        if scheduler != "inline":
            self.client = self._client.enter_context(sweep.client(scheduler, n_workers))
        self.runs_done = 0

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        self._client.close()
        self.client = None
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None

    def params(self, point: dict) -> tuple[dict, dict]:
        """(plant, controller) parameters of one point: the fixed factors and the point's."""
        params = space.to_params({**self.fixed, **point})
        return params["plant"], params["ctrl"]

    def runs(self, point: dict, label: int) -> list[dict]:
        """The sweep runs of one point (every method x seed), tagged with `point_index`."""
        plant, ctrl = self.params(point)
        return [
            dict(
                case=self.case,
                method=m,
                seed=s,
                stop=self.stop,
                point_index=label,
                plant_params=plant,
                ctrl_params=ctrl,
            )
            for m in self.methods
            for s in self.seeds
        ]

    def rows_by_point(self, points: list[dict]) -> list[list[dict]]:
        """The sweep's rows of every point (methods x seeds), one list per point, in order."""
        runs = [r for i, p in enumerate(points) for r in self.runs(p, i)]
        if not runs:
            return [[] for _ in points]
        rows = sweep.sweep(
            runs,
            self.client if self.client is not None else "inline",
            plant_fmu=self.plant_fmu,
            ctrl_fmu=self.ctrl_fmu,
            progress=False,
            frame=False,
            snapshot=False,
        )
        self.runs_done += len(rows)
        grouped: list[list[dict]] = [[] for _ in points]
        for r in rows:
            grouped[int(r["point_index"])].append(r)
        return grouped

    def evaluate(self, points: list[dict]) -> list[dict]:
        """Objective dicts of `points`, in order."""
        if not points:
            return []
        grouped = [
            {m: [r for r in rows if int(r["method"]) == m] for m in self.methods}
            for rows in self.rows_by_point(points)
        ]
        return [objective.evaluate(g, self.reconstruction_weight, self.case) for g in grouped]
