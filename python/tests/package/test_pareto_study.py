"""The Pareto study's loop (odin_fmu.identify.pareto.run_study) on a synthetic evaluator: the
ordering constraint reaches every trial, through Optuna's non-deprecated path."""

import warnings

from odin_fmu.identify import pareto


class Synthetic:
    """Both objectives from the point; the ordering holds for half of the space."""

    def evaluate(self, pts):
        return [
            dict(
                proposed=abs(p["adapt_omega"] - 2.0), joint=p["adapt_omega"], ordering=p["adapt_omega"] < 3.0
            )
            for p in pts
        ]


def test_the_ordering_constraint_is_set_on_each_trial_without_a_future_warning():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        st = pareto.run_study(None, "t", ["adapt_omega"], Synthetic(), n_trials=20, batch=4, seed=3)
    future = [str(w.message) for w in caught if issubclass(w.category, FutureWarning)]
    assert future == []
    trials = st.get_trials(deepcopy=False)
    assert len(trials) == 20
    for t in trials:
        assert t.constraints == {"ordering": 0.0 if t.user_attrs["ordering"] else 1.0}
    assert {t.constraints["ordering"] for t in trials} == {0.0, 1.0}
