"""The executor contract (hyperplan.executors.base), run on both executors with real workers.

The Dask side is a real scheduler and worker on localhost.
"""

from __future__ import annotations

import concurrent.futures as cf
import time

import pytest

from hyperplan.errors import UserError
from hyperplan.executors.base import Executor, Outcome
from hyperplan.executors.local import LocalExecutor
from hyperplan.planning.job import PlanningJob
from hyperplan.planning.records import RunRecord
from hyperplan.planning.statuses import Status
from tests.conftest import ROOT

FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def job(job_id: str, **kw) -> PlanningJob:
    return PlanningJob(**{"problems": [FETCH_BOX], "planner": "RRTConnect", "budget": 0.2, "id": job_id, **kw})


@pytest.fixture(scope="module")
def dask_cluster(tmp_path_factory):
    pytest.importorskip("distributed")
    from hyperplan.executors.dask_cluster import LocalDaskCluster
    with LocalDaskCluster(2, tmp_path_factory.mktemp("dask")) as cluster:
        yield cluster


@pytest.fixture(params=["local", "dask"])
def make(request):
    """A factory of executors of one kind, each closed at the end of the test."""
    made: list[Executor] = []

    def factory() -> Executor:
        if request.param == "local":
            ex = LocalExecutor(2, "auto")
        else:
            from hyperplan.executors.dask import DaskExecutor
            ex = DaskExecutor(request.getfixturevalue("dask_cluster").address, engine="auto")
        made.append(ex)
        return ex

    yield factory
    for ex in made:
        ex.close()


def test_is_an_executor_with_slots(make):
    ex = make()
    assert isinstance(ex, Executor)
    assert ex.slots == 2


def test_every_submitted_job_resolves_once_to_an_outcome(make):
    ex = make()
    futures = [ex.submit(job(f"j{i}")) for i in range(ex.slots + 1)]   # more jobs than slots: they queue
    assert all(isinstance(f, cf.Future) for f in futures)
    outcomes = [f.result(timeout=300) for f in futures]
    for out in outcomes:
        assert isinstance(out, Outcome)
        assert out.status == Status.SUCCESS
        assert out.records and all(isinstance(r, RunRecord) for r in out.records)
        assert {r.problem for r in out.records} == {"fetch-box-nominal"}
        assert out.worker and out.wall_time > 0


def test_a_mistake_in_the_job_raises_a_user_error(make):
    ex = make()
    with pytest.raises(UserError, match="no_such_parameter"):
        ex.submit(job("bad", params={"no_such_parameter": 1})).result(timeout=300)
    # the executor still runs jobs afterwards
    assert ex.submit(job("good")).result(timeout=300).status == Status.SUCCESS


def test_close_is_idempotent_and_a_context_manager_closes(make):
    ex = make()
    with ex as same:
        assert same is ex
    ex.close()


def _planner_processes() -> list:
    psutil = pytest.importorskip("psutil")
    out = []
    for p in psutil.Process().children(recursive=True):
        try:
            if "hyperplan.executors.worker" in " ".join(p.cmdline()):
                out.append(p)
        except psutil.NoSuchProcess:
            pass
    return out


def test_a_planner_process_killed_mid_job_is_a_crashed_outcome(make):
    ex = make()
    future = ex.submit(job("long", budget=30.0, max_runs=10**6))   # re-plans until the 30 s are used
    time.sleep(12.0)   # started (a few seconds at most) and planning
    assert not future.done()
    for p in _planner_processes():   # the one running the job among them
        p.kill()
    out = future.result(timeout=120)
    assert out.status == Status.CRASHED and "died" in out.message
    assert out.records   # what arrived before the end is kept
    assert ex.submit(job("after")).result(timeout=300).status == Status.SUCCESS   # a fresh process
