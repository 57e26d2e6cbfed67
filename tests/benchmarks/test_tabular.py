"""The tabular benchmark's query answer (benchmarks/optsuite/tabular.py): resampled sessions."""

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))

from optsuite.tabular import resample  # noqa: E402

SOLVED, CUT = "exact", "timeout"


def first_runs(runs, budget, n=4000, seed=0):
    rng = np.random.default_rng(seed)
    return [resample(runs, budget, rng)[0] for _ in range(n)]


def test_a_session_cut_off_run_is_not_a_failure_of_a_longer_run():
    # 27 solved runs, then the session's last run, cut after the 0.08 s that were left
    runs = [[SOLVED, 0.03, 0.0]] * 20 + [[SOLVED, 0.09, 0.0]] * 7 + [[CUT, 0.08, None]]
    rng = np.random.default_rng(1)
    sessions = [resample(runs, 1.5, rng) for _ in range(500)]
    assert all(r[0] == SOLVED for s in sessions for r in s[:-1])
    assert all(s[-1][0] == SOLVED or s[-1][1] < 0.09 for s in sessions)    # only the time left ends one


def test_censored_mass_goes_to_the_longer_runs():
    # Kaplan-Meier: the run censored at 0.2 s is one of the runs longer than 0.2 s
    runs = [[SOLVED, 0.1, 0.0], [CUT, 0.2, None], [SOLVED, 0.5, 0.0]]
    times = np.array([r[1] for r in first_runs(runs, 1.0)])
    assert set(np.round(times, 6)) == {0.1, 0.5}
    assert np.mean(times == 0.5) == pytest.approx(2 / 3, abs=0.03)


def test_a_run_censored_beyond_the_time_left_is_the_cut_off():
    runs = [[SOLVED, 0.1, 0.0], [CUT, 0.2, None]]
    first = first_runs(runs, 0.15)
    cut = [r for r in first if r[0] != SOLVED]
    assert np.mean([r[0] != SOLVED for r in first]) == pytest.approx(0.5, abs=0.03)
    assert all(r[1] == pytest.approx(0.15) for r in cut)       # charged the whole time left


def test_a_failure_with_nothing_longer_stays_a_failure():
    runs = [[SOLVED, 0.1, 0.0], [CUT, 1.5, 0.4]]                # approximate after the whole budget
    first = first_runs(runs, 1.5, n=2000)
    failed = [r for r in first if r[0] != SOLVED]
    assert np.mean([r[0] != SOLVED for r in first]) == pytest.approx(0.5, abs=0.04)
    assert all(r[2] == 0.4 for r in failed)                    # keeps its goal distance


class _Deterministic:
    """A problem whose loss is the configuration's x: repeats confirm what the first evaluation said."""

    def evaluate(self, config, budget, rng):
        return "SUCCESS", float(config["x"]), budget

    def true_loss(self, config):
        return float(config["x"])

    optimum = 0.0


def test_confirmation_repeats_are_paid_from_the_same_budget():
    from optsuite.drivers import drive, trace

    from hyperplan.optimizers import RandomSearch
    from hyperplan.optimizers.space import Float, SearchSpace

    space = SearchSpace([Float("x", 0.0, 1.0, 0.5)])
    opt = RandomSearch(space, max_budget=1.0, n_configs=10, seed=0, confirm=2)
    evals = drive(opt, _Deterministic(), seed=0, budget_cap=10.0)
    assert len(evals) == 10 and sum(e[1] for e in evals) == 10.0
    distinct = {e[0]["x"] for e in evals}
    assert len(distinct) < 10                                   # some of the budget went to repeats
    # the incumbent is the best configuration seen twice, and trace() scores it so
    twice = [x for x in distinct if sum(e[0]["x"] == x for e in evals) == 2]
    assert trace(evals, _Deterministic(), confirm=2)[-1][1] == min(twice)
