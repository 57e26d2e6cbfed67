"""Worker processes: real jobs, and injected hangs, crashes and memory exhaustion."""

import time


from hyperplan.executors.process import WorkerProcess
from hyperplan.planning.job import PlanningJob
from hyperplan.planning.statuses import Status
from tests import faults
from tests.conftest import ROOT

FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def fake_worker(behaviour: str) -> list[str]:
    """A stand-in worker that misbehaves on its first job, after its first record."""
    return faults.fake_worker(f"""
        if {behaviour!r} == "hang":
            time.sleep(3600)
        elif {behaviour!r} == "segfault":
            os.kill(os.getpid(), signal.SIGSEGV)
        elif {behaviour!r} == "memout":
            sys.stderr.write("MemoryError\\n"); sys.stderr.flush()
            os._exit(1)
    """)


def job(budget=0.2):
    return PlanningJob(problems=["p.yaml"], planner="RRTConnect", budget=budget, id="j")


def test_hang_is_a_timeout_and_keeps_records():
    w = WorkerProcess(command=fake_worker("hang"))
    t0 = time.monotonic()
    out = w.run(job(0.2), grace=0.5)
    assert out.status == Status.TIMEOUT
    assert len(out.records) == 1  # what arrived before the kill is kept
    assert time.monotonic() - t0 < 10
    assert not w.alive()


def test_segfault_is_a_crash():
    w = WorkerProcess(command=fake_worker("segfault"))
    out = w.run(job())
    assert out.status == Status.CRASHED
    assert "signal 11" in out.message
    assert len(out.records) == 1


def test_memout_detected_from_stderr():
    w = WorkerProcess(command=fake_worker("memout"))
    out = w.run(job())
    assert out.status == Status.MEMOUT


def test_worker_restarts_after_crash():
    w = WorkerProcess(command=fake_worker("segfault"))
    assert w.run(job()).status == Status.CRASHED
    assert w.run(job()).status == Status.CRASHED  # a fresh process ran the second job
    assert w.restarts == 1


def test_real_worker_persists_between_jobs():
    w = WorkerProcess(engine="python")
    try:
        first = w.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=2.0))
        pid = w.pid
        second = w.run(PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=2.0))
        assert first.status == second.status == Status.SUCCESS
        assert w.pid == pid
        assert second.timings["load"] < 0.05  # the problem stayed loaded
        assert any(r.status == "exact" for r in first.records + second.records)
    finally:
        w.close()


def test_real_worker_killed_at_its_wall_limit():
    # a planner job whose budget is tiny but whose wall limit we shrink below its real run time
    w = WorkerProcess(engine="python")
    try:
        j = PlanningJob(problems=[FETCH_BOX], planner="RRTstar", budget=5.0, mode="convergence", runs=1)
        j.budget = 5.0
        out = w.run(j, grace=-5.5)  # wall limit = 5*1.2 - 5.5 = 0.5 s after loading
        assert out.status == Status.TIMEOUT
        assert "killed" in out.message
    finally:
        w.close()
