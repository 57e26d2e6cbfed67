"""Reproducible runs: every planning run is seeded from (run seed, job, problem, run index)."""

import json

import pytest

from hyperplan.executors.process import WorkerProcess
from hyperplan.planning.job import PlanningJob as Job
from hyperplan.planning.seeding import run_seed
from tests.faults import FETCH_BOX, cli


def test_run_seed_depends_on_every_part():
    base = run_seed(0, "j", "p", 0)
    assert base == run_seed(0, "j", "p", 0) and 1 <= base < 2**31
    assert len({base, run_seed(1, "j", "p", 0), run_seed(0, "k", "p", 0), run_seed(0, "j", "q", 0),
                run_seed(0, "j", "p", 1)}) == 5


def first_run(*args):
    proc = cli("plan", FETCH_BOX, "--planner", "RRTConnect", "--once", "--time", "20", "--json", "--records", *args)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout)
    (rec,) = summary["problems"]["fetch-box-nominal"]["records"]
    assert rec["status"] == "exact"
    return rec["length"], rec["checks"]


@pytest.mark.parametrize("engine", ["auto", "python"])
def test_plan_with_the_same_seed_plans_the_same_path_twice(engine):
    a = first_run("--seed", "8", "--engine", engine)
    assert first_run("--seed", "8", "--engine", engine) == a   # a new process each time
    assert first_run("--seed", "9", "--engine", engine) != a


@pytest.mark.parametrize("engine", ["auto", "python"])
def test_a_rerun_job_draws_the_same_samples_in_a_persistent_worker(engine):
    # OMPL's RNGs exist by the second job: reseeding must work after that, in both builds
    def job(jid, seed=0):
        return Job(problems=[str(FETCH_BOX)], planner="RRTConnect", budget=20, max_runs=1, seed=seed, id=jid)

    worker = WorkerProcess(engine=engine)
    try:
        first = worker.run(job("j1")).records
        worker.run(job("other", seed=5))          # whatever ran in between does not matter
        again = worker.run(job("j1")).records
        different = worker.run(job("j2")).records
    finally:
        worker.close()
    key = [(r.length, r.checks) for r in first]
    assert key == [(r.length, r.checks) for r in again]
    assert key != [(r.length, r.checks) for r in different]
