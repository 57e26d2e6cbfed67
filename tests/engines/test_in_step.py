"""The two engines treat what a run hands back alike (issue 34): goal distances, path durations.

The C++ duration is checked against :func:`hyperplan.planning.paths.path_duration` on
the native engine's own solution paths (asked of a child process, which never
shares this process's OMPL).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from hyperplan.engines.base import finish_record, goal_distance
from hyperplan.planning.job import PlanningJob
from hyperplan.planning.paths import path_duration
from hyperplan.planning.records import APPROXIMATE, EXACT, RunRecord
from tests.engines.test_native import _AVAILABLE, probe


@pytest.mark.parametrize("distance, kept", [(math.inf, None), (math.nan, None), (-1.0, None), (0.25, 0.25),
                                            (None, None)])
def test_a_goal_distance_that_is_no_distance_is_none_on_both_engines(distance, kept):
    # both engines build their records through goal_distance: a record refuses a non-finite one
    assert goal_distance(distance) == kept
    RunRecord("p", 0, APPROXIMATE, 1.0, 3.0, None, 2.0, goal_distance(distance), (), 10)


def test_an_exact_convergence_run_without_costs_holds_its_length():
    rec = RunRecord("p", 0, EXACT, 1.5, 3.0, None, 2.0, 0.0, (), 10)
    done = finish_record(rec, PlanningJob(problems=["p"], planner="RRT", mode="convergence", runs=2))
    assert done.cost_over_time == ((1.5, 3.0),)


def test_path_duration_is_the_slowest_joint_per_segment():
    states = np.array([[0.0, 0.0], [1.0, 0.5], [1.0, 2.5]])
    # segment 1: max(1/1, 0.5/2) = 1; segment 2: max(0, 2/2) = 1
    assert math.isclose(path_duration(states, np.array([1.0, 2.0])), 2.0)
    assert path_duration(states[:1], np.array([1.0, 2.0])) == 0.0


@pytest.mark.skipif(not _AVAILABLE["available"], reason="the native engine is not built")
def test_the_native_duration_is_pythons():
    jobs = [{"problems": ["scenes/problems/fetch_box.yaml"], "planner": "RRTConnect", "budget": 3.0, "max_runs": 3},
            {"problems": ["scenes/problems/fetch_table.yaml"], "planner": "RRTConnect", "budget": 3.0,
             "max_runs": 2, "simplify": True}]
    runs = probe("durations", {"jobs": jobs})["runs"]
    assert len(runs) >= 3 and any(r["simplified"] for r in runs)
    for r in runs:
        # the duration is the final path's: simplified when it was simplified
        path = np.array(r["simplified"] if r["simplified"] is not None else r["raw"])
        assert len(path) >= 2
        assert math.isclose(r["duration"], path_duration(path, np.array(r["velocity"])), rel_tol=1e-12)
