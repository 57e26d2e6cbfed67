"""Hand-computed losses for every branch of hyperplan.study.losses.

Quantiles are numpy's linear interpolation: sorted x_0..x_{n-1},
h = q·(n-1), Q = x_floor(h) + frac(h)·(x_ceil(h) - x_floor(h)).
"""

import math

import pytest

from hyperplan.errors import UserError
from hyperplan.study.losses import (
                                    CONVERGENCE, SPEED, ConvergenceLoss, SpeedExecutionLoss, SpeedLoss, get_loss,
                                    )
from hyperplan.planning.records import RunRecord


def exact(run, time, duration=1.0, length=2.0, cot=(), problem="p"):
    return RunRecord(problem, run, "exact", time, length, None, duration, 0.0,
                     [list(p) for p in cot], 10)


def unsolved(run, status="approximate", d=None, time=1.0, problem="p"):
    has_path = d is not None
    return RunRecord(problem, run, status, time, 5.0 if has_path else None, None,
                     4.0 if has_path else None, d, [], 10)


approx = lambda x: pytest.approx(x, rel=1e-12, abs=1e-12)  # noqa: E731


# ---------------------------------------------------------------- L_q
class TestLq:
    L = SpeedLoss()  # q = 0.7, l_max = 100

    def test_quantile_of_solved_times_cut_off_run_ignored(self):
        recs = [exact(0, 0.5), exact(1, 0.1), exact(2, 0.3), unsolved(3, d=2.0)]
        # sorted [0.1, 0.3, 0.5], h = 0.7*2 = 1.4 -> 0.3 + 0.4*(0.5-0.3) = 0.38
        assert self.L.problem_loss("p", recs, 2.0) == approx(0.38)

    def test_single_solve(self):
        assert self.L.problem_loss("p", [exact(0, 0.6), unsolved(1, "timeout")], 1.0) == approx(0.6)

    def test_q_extremes(self):
        recs = [exact(0, 0.5), exact(1, 0.1), exact(2, 0.3)]
        assert SpeedLoss(q=0).problem_loss("p", recs, 2.0) == approx(0.1)   # minimum
        assert SpeedLoss(q=1).problem_loss("p", recs, 2.0) == approx(0.5)   # maximum
        assert SpeedLoss(q=0.5).problem_loss("p", recs, 2.0) == approx(0.3)  # median

    def test_crash_among_solved_is_not_a_sample(self):
        recs = [exact(0, 0.2), unsolved(1, "crash"), exact(2, 0.4), unsolved(3, d=1.0)]
        # samples [0.2, 0.4], q=0.5: h = 0.5 -> 0.2 + 0.5*0.2 = 0.3
        assert SpeedLoss(q=0.5).problem_loss("p", recs, 1.0) == approx(0.3)

    def test_overrun_clipped_to_budget(self):
        # an exact solution reported at 1.02 s for t = 1 counts as 1.0
        assert self.L.problem_loss("p", [exact(0, 1.02)], 1.0) == approx(1.0)

    def test_none_solved_goal_distance(self):
        # t + d^2 = 1 + 0.5^2 = 1.25
        assert self.L.problem_loss("p", [unsolved(0, d=0.5)], 1.0) == approx(1.25)

    def test_none_solved_smallest_goal_distance(self):
        recs = [unsolved(0, "crash"), unsolved(1, d=0.7), unsolved(2, "timeout", d=0.3)]
        # d = min(0.7, 0.3) = 0.3: 3 + 0.09 = 3.09
        assert self.L.problem_loss("p", recs, 3.0) == approx(3.09)

    def test_no_path_at_all(self):
        # t + l_max = 2 + 100 = 102; with l_max = 7: 2 + 7 = 9
        assert self.L.problem_loss("p", [unsolved(0, "timeout")], 2.0) == approx(102.0)
        assert SpeedLoss(l_max=7).problem_loss("p", [unsolved(0, "crash")], 2.0) == approx(9.0)
        assert self.L.problem_loss("p", [unsolved(0, "invalid_start")], 2.0) == approx(102.0)

    def test_unsolved_always_worse_than_solved(self):
        solved = self.L.problem_loss("p", [exact(0, 0.99)], 1.0)
        assert solved < self.L.problem_loss("p", [unsolved(0, d=0.01)], 1.0)


# ---------------------------------------------------------------- D_q
class TestDq:
    D = SpeedExecutionLoss()  # q = 0.7, l_max = 100

    def test_quantile_of_plan_plus_execution_cut_off_dropped(self):
        recs = [exact(0, 0.2, duration=1.0), exact(1, 0.4, duration=0.5),
                exact(2, 0.1, duration=2.0), unsolved(3, d=3.0)]
        # D_j = 1.2, 0.9, 2.1; sorted [0.9, 1.2, 2.1], h = 1.4 -> 1.2 + 0.4*0.9 = 1.56
        assert self.D.problem_loss("p", recs, 1.0) == approx(1.56)

    def test_crash_dropped_when_some_solved(self):
        recs = [exact(0, 0.2, duration=0.3), unsolved(1, "crash"), unsolved(2, d=1.0)]
        # only D_0 = 0.5
        assert self.D.problem_loss("p", recs, 1.0) == approx(0.5)

    def test_overrun_clipped(self):
        # min(1.5, 1) + 0.5 = 1.5
        assert self.D.problem_loss("p", [exact(0, 1.5, duration=0.5)], 1.0) == approx(1.5)

    def test_none_solved_goal_distance(self):
        # t + l_max + d^2 = 1 + 100 + 4 = 105
        assert self.D.problem_loss("p", [unsolved(0, d=2.0)], 1.0) == approx(105.0)

    def test_none_solved_smallest_goal_distance(self):
        recs = [unsolved(0, "crash"), unsolved(1, d=0.5)]
        # 2 + 10 + 0.25 = 12.25 (l_max = 10)
        assert SpeedExecutionLoss(l_max=10).problem_loss("p", recs, 2.0) == approx(12.25)

    def test_no_path_at_all(self):
        # t + 2 l_max = 1 + 200 = 201
        assert self.D.problem_loss("p", [unsolved(0, "timeout")], 1.0) == approx(201.0)

    def test_exact_without_duration_is_an_error(self):
        with pytest.raises(ValueError, match="duration"):
            self.D.problem_loss("p", [exact(0, 0.2, duration=None)], 1.0)


# ---------------------------------------------------------------- C_q
class TestCq:
    C = ConvergenceLoss(m=1)  # q = 0.7, l_max = 1e5; t = T for one run

    def run(self, record, T=1.0):
        return self.C.run_loss(record, T)

    def test_area_under_step_function(self):
        r = exact(0, 1.0, cot=[(0.2, 10), (0.5, 6), (0.8, 5)])
        # t0*l(t0) = 0.2*10 = 2; 10*0.3 + 6*0.3 + 5*0.2 = 3 + 1.8 + 1 -> 7.8 / T=1 = 7.8
        assert self.run(r) == approx(7.8)
        assert self.C.problem_loss("p", [r], 1.0) == approx(7.8)

    def test_normalised_by_run_length(self):
        r = exact(0, 2.0, cot=[(0.5, 8), (1.0, 4)])
        # T = 2: 0.5*8 + 8*0.5 + 4*1.0 = 4 + 4 + 4 = 12 -> 12/2 = 6
        assert self.run(r, T=2.0) == approx(6.0)

    def test_empty_cost_over_time_uses_length(self):
        r = exact(0, 0.4, length=3.0)
        # 0.4*3 + 3*(1 - 0.4) = 3 -> 3/1 = 3
        assert self.run(r) == approx(3.0)

    def test_points_after_run_length_ignored(self):
        r = exact(0, 1.0, cot=[(0.5, 4), (1.5, 1)])
        # 0.5*4 + 4*(1 - 0.5) = 4; the point at 1.5 > T is ignored -> 4
        assert self.run(r) == approx(4.0)

    def test_first_solution_after_run_length_clipped(self):
        # t0 = min(1.2, 1) = 1: 1*4 / 1 = 4
        assert self.run(exact(0, 1.2, cot=[(1.2, 4)])) == approx(4.0)

    def test_unsolved_goal_distance(self):
        # l_max + d^2 = 100000 + 9 = 100009
        assert self.run(unsolved(0, d=3.0)) == approx(100009.0)

    def test_unsolved_no_path(self):
        # 2 l_max = 200000
        assert self.run(unsolved(0, "timeout")) == approx(200000.0)
        assert self.run(unsolved(0, "crash")) == approx(200000.0)

    def test_quantile_over_m_runs(self):
        C = ConvergenceLoss(m=3)
        recs = [exact(0, 1, cot=[(0.2, 10), (0.5, 6), (0.8, 5)]),   # C_0 = 7.8 (above)
                exact(1, 0.4, length=3.0),                         # C_1 = 3
                unsolved(2, d=3.0)]                                # C_2 = 100009
        # t = 3 -> T = 1; sorted [3, 7.8, 100009], h = 1.4 -> 7.8 + 0.4*(100009-7.8) = 40008.28
        assert C.problem_loss("p", recs, 3.0) == approx(40008.28)

    def test_run_length_is_budget_over_m(self):
        C = ConvergenceLoss(m=2)
        recs = [exact(0, 2.0, cot=[(0.5, 8), (1.0, 4)]), exact(1, 2.0, cot=[(0.5, 8), (1.0, 4)])]
        # t = 4, m = 2 -> T = 2: each C_j = 6 (see test_normalised_by_run_length)
        assert C.problem_loss("p", recs, 4.0) == approx(6.0)
        assert C.run_time_limit(4.0) == 2.0

    def test_wrong_number_of_runs(self):
        with pytest.raises(ValueError, match="m=2"):
            ConvergenceLoss(m=2).problem_loss("p", [exact(0, 0.5)], 1.0)

    def test_exact_without_any_cost(self):
        with pytest.raises(ValueError, match="length"):
            self.C.problem_loss("p", [exact(0, 0.5, length=None)], 1.0)


# ---------------------------------------------------------------- over problems
def test_per_problem_and_mean():
    L = get_loss("L_q")
    by_problem = {
        "a": [exact(0, 0.2, problem="a"), unsolved(1, d=1.0, problem="a")],   # 0.2
        "b": [unsolved(0, d=1.0, problem="b")],                              # 1 + 1 = 2
        "c": [unsolved(0, "timeout", problem="c")],                          # 1 + 100 = 101
    }
    per = L.per_problem(by_problem, 1.0)
    assert per == {"a": approx(0.2), "b": approx(2.0), "c": approx(101.0)}
    # (0.2 + 2 + 101) / 3 = 34.4
    assert L.aggregate(per) == approx(34.4)
    value, per2 = L.evaluate(by_problem, 1.0)
    assert value == approx(34.4) and per2 == per


def test_records_as_dicts():
    L = get_loss("speed")
    assert L.problem_loss("p", [exact(0, 0.3).to_dict()], 1.0) == approx(0.3)


def test_aggregate_errors():
    L = get_loss("L_q")
    with pytest.raises(ValueError):
        L.aggregate({})
    with pytest.raises(ValueError):
        L.aggregate({"a": math.inf})


# ---------------------------------------------------------------- registry and errors
@pytest.mark.parametrize("name, cls, mode", [
    ("L_q", SpeedLoss, SPEED), ("speed", SpeedLoss, SPEED), ("l_q", SpeedLoss, SPEED),
    ("D_q", SpeedExecutionLoss, SPEED), ("speed_execution", SpeedExecutionLoss, SPEED),
    ("C_q", ConvergenceLoss, CONVERGENCE), ("convergence", ConvergenceLoss, CONVERGENCE),
])
def test_registry(name, cls, mode):
    loss = get_loss(name)
    assert type(loss) is cls and loss.mode == mode


def test_defaults():
    assert get_loss("L_q").params() == {"name": "L_q", "q": 0.7, "l_max": 100.0}
    assert get_loss("D_q").params() == {"name": "D_q", "q": 0.7, "l_max": 100.0}
    assert get_loss("C_q").params() == {"name": "C_q", "q": 0.7, "l_max": 1e5, "m": 10}
    assert get_loss("L_q").m is None and get_loss("L_q").run_time_limit(3.0) == 3.0
    assert get_loss("C_q").run_time_limit(3.0) == pytest.approx(0.3)


@pytest.mark.parametrize("kwargs, field", [
    ({"name": "fast"}, "loss.name"),
    ({"name": "L_q", "q": 1.5}, "loss.q"),
    ({"name": "L_q", "q": -0.1}, "loss.q"),
    ({"name": "L_q", "q": True}, "loss.q"),
    ({"name": "D_q", "l_max": 0}, "loss.l_max"),
    ({"name": "D_q", "l_max": math.inf}, "loss.l_max"),
    ({"name": "C_q", "m": 0}, "loss.m"),
    ({"name": "C_q", "m": 2.5}, "loss.m"),
    ({"name": "L_q", "m": 10}, "loss.m"),
])
def test_bad_settings_are_user_errors(kwargs, field):
    with pytest.raises(UserError) as e:
        get_loss(file="configs/x.yaml", **kwargs)
    assert e.value.field == field and str(e.value).startswith("configs/x.yaml: " + field)


@pytest.mark.parametrize("budget", [0, -1.0, math.nan, math.inf, None])
def test_bad_budget(budget):
    with pytest.raises(ValueError, match="budget"):
        get_loss("L_q").problem_loss("p", [exact(0, 0.1)], budget)


def test_wrong_problem_duplicate_run_empty():
    L = get_loss("L_q")
    with pytest.raises(ValueError, match="'q'"):
        L.per_problem({"p": [exact(0, 0.1, problem="q")]}, 1.0)
    with pytest.raises(ValueError, match="duplicate"):
        L.problem_loss("p", [exact(0, 0.1), exact(0, 0.2)], 1.0)
    with pytest.raises(ValueError, match="no run records"):
        L.problem_loss("p", [], 1.0)
    with pytest.raises(ValueError, match="no problems"):
        L.per_problem({}, 1.0)
