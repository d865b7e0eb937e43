"""The search: an Optuna study over the screened factors, kept in SQLite, evaluated in batches
on the Dask sweep.

Optuna's TPE sampler (multivariate, with the constant liar for batches) takes continuous and log
factors as floats and readings as categorical choices; the funnel (`violation` <= 0 on every
seed) is its constraint (`Trial.set_constraint`). Each batch asks `batch` trials, runs all their
seeds at once on the sweep, and tells each trial as soon as its batch is back; the storage
commits every tell, so a killed study (even `kill -9`) keeps every finished trial. On start,
`run` loads the study of the same name if the storage has one, marks trials left RUNNING by a
killed process as FAIL, enqueues their parameters again (as many as the budget has room for),
and runs until `n_trials` trials are COMPLETE. The sampler's seed makes a fresh study repeatable.
"""

from __future__ import annotations

import math

from . import space
from .objective import FAILED_VIOLATION

SEARCH_ATTR = "odin_search_factors"


def _suggest(trial, f: space.Factor):
    if f.kind == "choice":
        return trial.suggest_categorical(f.name, list(f.choices))
    return trial.suggest_float(f.name, f.low, f.high, log=f.kind == "log")


def open_study(storage: str, name: str, factors: list[str], seed: int = 1):
    """The study `name` in `storage` (created if absent). The factors of an existing study must
    be the ones asked for: a different set is a different study."""
    import optuna

    sampler = optuna.samplers.TPESampler(
        seed=seed, multivariate=True, constant_liar=True, n_startup_trials=24
    )
    study = optuna.create_study(
        storage=storage, study_name=name, direction="minimize", sampler=sampler, load_if_exists=True
    )
    have = study.user_attrs.get(SEARCH_ATTR)
    if have is None:
        study.set_user_attr(SEARCH_ATTR, list(factors))
    elif list(have) != list(factors):
        raise ValueError(
            f"study {name!r} in {storage} searches {have}, not {list(factors)}; "
            f"choose another --study name or storage"
        )
    return study


def recover(study, budget: int | None = None) -> int:
    """Trials a killed process left RUNNING: mark them FAIL and enqueue their parameters again
    (the first `budget` of those that had drawn parameters; all if None). Returns how many
    were marked."""
    from optuna.trial import TrialState

    stale = study.get_trials(deepcopy=False, states=(TrialState.RUNNING,))
    left = len(stale) if budget is None else max(budget, 0)
    for t in stale:
        study.tell(t.number, state=TrialState.FAIL)
        if t.params and left > 0:
            study.enqueue_trial(dict(t.params), user_attrs={"requeued_from": t.number})
            left -= 1
    return len(stale)


def n_complete(study) -> int:
    from optuna.trial import TrialState

    return len(study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)))


def run(study, evaluator, factors: list[str], n_trials: int, batch: int = 8, progress: bool = True) -> int:
    """Ask, evaluate and tell until the study has `n_trials` COMPLETE trials. Returns the
    number of trials told in this call."""
    from tqdm import tqdm

    fs = [space.FACTORS[n] for n in factors]
    recover(study, n_trials - n_complete(study))
    done = n_complete(study)
    told = 0
    bar = tqdm(
        total=n_trials,
        initial=min(done, n_trials),
        desc="identify",
        unit="trial",
        disable=not progress,
        dynamic_ncols=True,
    )
    try:
        while done < n_trials:
            trials = [study.ask() for _ in range(min(batch, n_trials - done))]
            points = [{f.name: _suggest(t, f) for f in fs} for t in trials]
            results = evaluator.evaluate(points)
            for t, res in zip(trials, results):
                for k, v in res.items():
                    if isinstance(v, (int, float, str, bool)) and k != "value":
                        t.set_user_attr(k, v)
                t.set_user_attr("violation", float(res["violation"]))
                t.set_constraint("funnel", min(float(res["violation"]), FAILED_VIOLATION))
                value = res["value"]
                study.tell(t, value if math.isfinite(value) else 1e3)
                told += 1
            done = n_complete(study)
            best = _best_feasible(study)
            bar.n = min(done, n_trials)
            bar.set_postfix(best=f"{best.value:.4f}" if best else "-", runs=evaluator.runs_done)
            bar.refresh()
    finally:
        bar.close()
    return told


def _best_feasible(study):
    from optuna.trial import TrialState

    ok = [
        t
        for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
        if t.user_attrs.get("violation", math.inf) <= 0 and t.value is not None
    ]
    return min(ok, key=lambda t: t.value) if ok else None


def best(study) -> tuple[dict, dict, float] | None:
    """(params, user_attrs, value) of the best feasible trial, or None."""
    t = _best_feasible(study)
    return (dict(t.params), dict(t.user_attrs), t.value) if t else None
