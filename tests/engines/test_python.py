"""The Python engine on the real robots, scenes and OMPL."""

import math

import pytest

pytest.importorskip("ompl")

from hyperplan.engines.python import PythonEngine, path_duration  # noqa: E402
from hyperplan.errors import UserError  # noqa: E402
from hyperplan.job import PlanningJob  # noqa: E402
from tests.conftest import ROOT  # noqa: E402

FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
BAXTER_TABLE = str(ROOT / "scenes" / "problems" / "baxter_table.yaml")


@pytest.fixture(scope="module")
def engine():
    return PythonEngine()


@pytest.mark.parametrize("problem", [FETCH_BOX, BAXTER_TABLE])
def test_rrtconnect_solves(engine, problem):
    recs = list(engine.run(PlanningJob(problems=[problem], planner="RRTConnect", budget=10.0, max_runs=1,
                               simplify=True)))
    assert len(recs) == 1
    r = recs[0]
    assert r.status == "exact", r
    assert 0 < r.time < 10 and r.goal_distance == 0
    assert r.simplified_length <= r.length + 1e-9
    assert r.duration > 0 and r.checks > 0


def test_speed_mode_replans_until_budget(engine):
    recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=3.0)))
    assert len(recs) >= 2
    # every run but the last is exact; their times fit in the budget
    assert all(r.status == "exact" for r in recs[:-1])
    assert sum(r.time for r in recs) <= 3.0 + 0.1
    assert [r.run for r in recs] == list(range(len(recs)))


def test_convergence_mode_runs_m_times(engine):
    recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTstar", params={"range": 2.0},
                               budget=1.0, mode="convergence", runs=2)))
    assert len(recs) == 2
    # each run gets t/m = 0.5 s: an anytime planner uses its whole slot, not the whole budget
    assert all(0.45 <= r.time < 1.0 for r in recs)
    for r in recs:
        if r.status == "exact":
            costs = [c for _, c in r.cost_over_time]
            assert costs == sorted(costs, reverse=True)  # best cost only improves


def test_projection_planners_accept_both_projections(engine):
    for proj in ("shoulder", "end_effector"):
        recs = list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="LBKPIECE1",
                                   params={"projection": proj, "range": 1.0}, budget=2.0, max_runs=1)))
        assert recs and recs[0].status in ("exact", "approximate", "timeout")


def test_unknown_planner_and_parameter_list_valid_ones(engine):
    with pytest.raises(UserError, match=r"no planner 'RRTFoo'; valid: .*RRTConnect"):
        list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTFoo")))
    with pytest.raises(UserError, match=r"RRTConnect has no parameter 'goal_bias'; valid: intermediate_states, range"):
        list(engine.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", params={"goal_bias": 0.1})))


def test_path_duration_uses_slowest_joint():
    import numpy as np
    states = np.array([[0.0, 0.0], [1.0, 0.5], [1.0, 2.5]])
    # segment 1: max(1/1, 0.5/2) = 1; segment 2: max(0, 2/2) = 1
    assert math.isclose(path_duration(states, np.array([1.0, 2.0])), 2.0)
