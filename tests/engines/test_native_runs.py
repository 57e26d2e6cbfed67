"""How the native engine ends a run and an evaluation: time limits of a second and more, and max_runs.

A native run reads its time limit in the planner's own termination checks (no
thread of OMPL's, which ``solve(seconds)`` starts for limits of 1 s and more);
these tests make sure such limits still end a run, and that a speed job stops
re-planning after ``max_runs`` runs while budget is left (the stopping rule
of docs/stopping.md). Engine checks run in a child process
(``native_probe.py``) through test_native.py's ``probe``.
"""

from __future__ import annotations

import pytest

from tests.engines.test_native import _AVAILABLE, probe

BOX = "scenes/problems/fetch_box.yaml"

pytestmark = pytest.mark.skipif(not _AVAILABLE["available"], reason="native engine not built")


@pytest.fixture(scope="module")
def runs():
    jobs = {
        # an anytime planner never meets a cost threshold of 0: only the time limit ends its run
        "limit": {"problems": [BOX], "planner": "RRTstar", "budget": 1.5, "mode": "convergence", "runs": 1},
        "max_runs": {"problems": [BOX], "planner": "RRTConnect", "budget": 60.0, "max_runs": 3},
    }
    r = probe("plan", {"engine": "native", "jobs": list(jobs.values())})
    return {name: (j["records"], j["wall"]) for name, j in zip(jobs, r["jobs"])}


def test_a_limit_of_more_than_a_second_still_ends_the_run(runs):
    (rec,), _ = runs["limit"]
    assert rec["time"] >= 1.5 - 0.01, rec
    # the planner checks the clock every iteration; a loaded machine may delay the last one
    assert rec["time"] < 1.5 + 1.0, rec


def test_a_speed_job_stops_after_max_runs_with_budget_left(runs):
    recs, wall = runs["max_runs"]
    assert [r["run"] for r in recs] == [0, 1, 2]
    assert all(r["status"] == "exact" for r in recs), recs
    # the three Box solves take well under a second each: the job did not wait for its 60 s
    assert sum(r["time"] for r in recs) < 60.0 and wall < 60.0
