"""The one job loop and its pieces, with real worker processes."""

import math

import pytest

from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.executors.base import Outcome
from hyperplan.executors.local import LocalExecutor
from hyperplan.planning.records import RunRecord
from hyperplan.study.runner import Ask, planning_job, problem_ids, run_jobs, score
from hyperplan.planning.statuses import Status
from hyperplan.storage.store import open_study
from tests.conftest import ROOT

FETCH_BOX = ROOT / "scenes" / "problems" / "fetch_box.yaml"


@pytest.fixture
def cfg(tmp_path):
    (tmp_path / "c.yaml").write_text(f"problems: [{FETCH_BOX}]\nloss: {{name: D_q, q: 0.5}}\n"
                                     "budgets: {min: 0.1, max: 0.3}\nworkers: 2\nmax_runs: 7\n")
    return load_config(tmp_path / "c.yaml")


def test_planning_job_carries_the_run_settings(cfg):
    j = planning_job(cfg, {"planner": "RRT", "range": 2.0}, 0.3, "a")
    assert (j.planner, j.params, j.budget, j.id) == ("RRT", {"range": 2.0}, 0.3, "a")
    assert j.problems == cfg.problems and j.max_runs == 7 and j.simplify   # D_q simplifies
    k = planning_job(cfg, {"planner": "RRT"}, 0.3, "b", problems=["x.yaml"], representation="octomap",
                     max_runs=1)
    assert (k.problems, k.representation, k.max_runs) == (["x.yaml"], "octomap", 1)


def test_score_needs_records_of_every_problem(cfg):
    ids = problem_ids(cfg)
    rec = RunRecord(ids[0], 0, "exact", 0.05, 1.0, 0.9, 0.4, 0.0, (), 10)
    status, loss, per = score(cfg, Outcome(Status.SUCCESS, [rec]), 0.3, ids)
    assert status == Status.SUCCESS and math.isclose(loss, 0.45) and per == {ids[0]: loss}
    assert score(cfg, Outcome(Status.SUCCESS, [rec]), 0.3, ids + ["other"])[0] == Status.CRASHED
    assert score(cfg, Outcome(Status.TIMEOUT, [rec]), 0.3, ids) == (Status.TIMEOUT, None, {})


def test_problem_ids_reject_a_foreign_robot(tmp_path):
    (tmp_path / "c.yaml").write_text(f"problems: [{FETCH_BOX}]\nloss: L_q\nbudgets: {{max: 1}}\n"
                                     f"robot: {ROOT / 'robots' / 'baxter_left.yaml'}\n")
    with pytest.raises(UserError, match="uses robot"):
        problem_ids(load_config(tmp_path / "c.yaml"))


def test_run_jobs_keeps_the_slots_busy_stores_each_result_once_and_stops_at_the_limit(cfg, tmp_path):
    ids = problem_ids(cfg)
    store = open_study(tmp_path / "store", {"k": 1}, None)
    asked, done, in_flight = [], [], []

    def next_ask():
        n = len(asked)
        asked.append(n)
        in_flight.append(len(asked) - len(done))
        return Ask(f"j{n}", {"planner": "RRTConnect"}, 0.1,
                   planning_job(cfg, {"planner": "RRTConnect"}, 0.1, f"j{n}"), ids, tag=n)

    def on_result(scored):
        # committed before the caller sees it
        assert store.result(scored.ask.job_id)["status"] == scored.status.value
        done.append(scored.ask.tag)

    with LocalExecutor(2, cfg.engine) as ex:
        n = run_jobs(cfg, ex, next_ask, on_result, store=store, limit=5)
    assert n == 5 and sorted(done) == list(range(5)) and len(asked) == 5
    assert max(in_flight) == 2
    assert [e[0] for e in store.events()].count("tell") == 5
    store.close()
