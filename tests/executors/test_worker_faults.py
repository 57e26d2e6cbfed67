"""Workers that fail to start, and workers whose parent dies."""

import sys
import time

import pytest

from hyperplan.executors.local import LocalExecutor
from hyperplan.executors.process import START_ATTEMPTS, WorkerProcess
from hyperplan.planning.job import PlanningJob as Job
from hyperplan.planning.statuses import Status
from hyperplan.storage.store import open_store
from tests.faults import (FETCH_BOX, TINY_TOTAL, alive, children, cli, killpg, one_error_line, start_cli,
                          tiny_config, wait_for)

# killed while starting (as by the OOM killer or a user's kill -9)
DIES_AT_START = [sys.executable, "-c", "import os, sys; sys.stderr.write('dying on purpose\\n'); sys.stderr.flush(); "
                                       "os.kill(os.getpid(), 9)"]
MEMOUT_AT_START = [sys.executable, "-c", "import sys; sys.stderr.write('MemoryError\\n'); sys.exit(1)"]


def job():
    return Job(problems=[str(FETCH_BOX)], planner="RRTConnect", budget=0.2, id="j")


def test_a_worker_that_dies_while_starting_is_retried_then_the_job_is_crashed():
    for command, status, how in ((DIES_AT_START, Status.CRASHED, "by signal 9"),
                                 (MEMOUT_AT_START, Status.MEMOUT, "with exit code 1")):
        worker = WorkerProcess(command=command)
        outcome = worker.run(job())
        assert outcome.status == status
        assert f"did not start (exited {how})" in outcome.message
        assert f"tried {START_ATTEMPTS} times" in outcome.message
        worker.close()


@pytest.mark.slow
def test_the_run_goes_on_when_workers_cannot_start(tmp_path):
    from hyperplan.study.config import load_config
    from hyperplan.study.optimize import run_optimization
    cfg = load_config(tiny_config(tmp_path))
    executor = LocalExecutor(1, command=DIES_AT_START)
    try:
        summary = run_optimization(cfg, executor=executor, say=lambda s: None)
    finally:
        executor.close()
    assert summary["finished"] and summary["best"] is None
    with open_store(tmp_path / "out") as store:
        rows = store.results(include_records=False)
    assert len(rows) == TINY_TOTAL and {r["status"] for r in rows} == {"CRASHED"}
    assert all("dying on purpose" in r["timings"]["message"] for r in rows)


def test_a_memory_limit_too_small_for_any_worker_is_an_error_up_front(tmp_path):
    config = tiny_config(tmp_path, extra="memory_limit_mb: 256\n")
    proc = cli("optimize", config, "--no-baseline", timeout=300)
    assert proc.returncode == 2, proc.stderr
    line = one_error_line(proc.stderr)
    assert f"{config}: memory_limit_mb: 256 MB is too small to start a worker" in line
    assert not (tmp_path / "out").exists()


def test_workers_exit_within_moments_of_their_parent_being_killed():
    # one 60 s run of an anytime planner: the worker sends nothing until it ends (a worker that
    # writes a record notices a dead parent by itself, through the broken pipe)
    plan = start_cli("plan", FETCH_BOX, "--planner", "RRTstar", "--mode", "convergence", "--runs", "1",
                     "--time", "60")
    try:
        worker = wait_for(lambda: children(plan.pid), what="the plan worker", proc=plan)[0]
        time.sleep(3)   # let it load the problem and plan
        assert alive(worker)
    finally:
        killpg(plan)   # kill -9: the worker is in a session of its own, so this does not reach it
    # without the lifeline it would plan on for the rest of its 60 s
    wait_for(lambda: not alive(worker), timeout=5, what="the orphaned worker to exit")
