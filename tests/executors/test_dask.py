"""Evaluations on a real Dask cluster on localhost: a worker SIGKILLed mid-evaluation, bundles, the CLI option."""

import signal
import threading
import time

import pytest

pytest.importorskip("distributed")
psutil = pytest.importorskip("psutil")

from hyperplan.study.config import load_config  # noqa: E402
from hyperplan.executors import make_executor  # noqa: E402
from hyperplan.executors.bundle import make_bundle  # noqa: E402
from hyperplan.executors.dask_cluster import LocalDaskCluster  # noqa: E402
from hyperplan.executors.local import LocalExecutor  # noqa: E402
from hyperplan.study.optimize import run_optimization  # noqa: E402
from hyperplan.storage.store import open_store  # noqa: E402
from tests.conftest import ROOT  # noqa: E402
from tests.study.test_optimize import CONFIG as OPTIMIZE_CONFIG  # noqa: E402
from tests.study.test_optimize import TOTAL  # noqa: E402

# without confirmation repeats: how many there are depends on the measured losses, and the Dask run is
# compared job for job with a local one
CONFIG = OPTIMIZE_CONFIG.replace("brackets: 2}", "brackets: 2, confirm: 1}")
assert CONFIG != OPTIMIZE_CONFIG

FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def rows(out):
    with open_store(out) as s:
        return s.results(include_records=False)


def events(out):
    with open_store(out) as s:
        return s.events()


def gone(proc: "psutil.Process") -> bool:
    try:
        return not proc.is_running() or proc.status() == psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return True


def wait_until(condition, timeout: float, step: float = 0.02) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(step)
    return condition()


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    """The reference: the same optimization on the local process pool."""
    d = tmp_path_factory.mktemp("local")
    (d / "c.yaml").write_text(CONFIG)
    cfg = load_config(d / "c.yaml")
    executor = LocalExecutor(1, cfg.engine, cfg.memory_limit_mb)
    try:
        summary = run_optimization(cfg, executor=executor, say=lambda s: None)
    finally:
        executor.close()
    assert summary["finished"]
    return rows(d / "out")


def check_same_schedule(got: list[dict], ref: list[dict]) -> None:
    """Same jobs, budgets and brackets as the local run; rung-0 configs of the first bracket identical.

    Which configuration a rung promotes depends on measured (noisy) losses,
    so a promoted job's id may name another configuration of its rung than
    in the local run; it must be one of that rung's configurations.
    """
    def shape(rs):
        return sorted((r["iteration"], r["bracket"], r["rung"], r["budget"]) for r in rs)

    assert shape(got) == shape(ref)
    rung0 = lambda rs: {r["job_id"]: r["config"] for r in rs if r["rung"] == 0}  # noqa: E731
    assert rung0(got) == rung0(ref)
    first = min(r["iteration"] for r in ref)
    assert {k: v for k, v in rung0(got).items() if k.startswith(f"{first}-")} == \
           {k: v for k, v in rung0(ref).items() if k.startswith(f"{first}-")}
    configs = rung0(got)
    for r in got:
        if r["rung"] > 0:
            it, c, _ = r["job_id"].split("-")
            assert r["config"] == configs[f"{it}-{c}-0"]


@pytest.mark.parametrize("allowed_failures", [0, 3], ids=["KilledWorker-resubmitted", "dask-rescheduled"])
def test_worker_killed_mid_evaluation_loses_and_repeats_nothing(tmp_path, local_run, allowed_failures):
    # allowed-failures 0: the scheduler gives up on the task at once (KilledWorker) and the
    # executor submits it again; 3 (Dask's default): the scheduler reschedules it by itself.
    cache = tmp_path / "cache"   # the workers' HYPERPLAN_CACHE: bundles only, no robot models
    cluster = LocalDaskCluster(
        2, tmp_path / "cluster", env={"HYPERPLAN_CACHE": str(cache)},
        scheduler_env={"DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES": str(allowed_failures)})
    executor = None
    try:
        address = cluster.start(timeout=60)
        assert address.startswith("tcp://127.0.0.1:")
        (tmp_path / "c.yaml").write_text(CONFIG + f"executor: {{kind: dask, scheduler: {address}}}\n")
        cfg = load_config(tmp_path / "c.yaml")
        executor = make_executor(cfg)
        assert executor.slots == 2

        victim, survivor = (cluster.worker_addresses[n] for n in ("w0", "w1"))
        victim_proc = psutil.Process(cluster.workers["w0"].pid)
        result: dict = {}

        def optimize():
            try:
                result["summary"] = run_optimization(cfg, executor=executor, say=lambda s: None)
            except BaseException as exc:  # noqa: BLE001 - re-raised in the test thread
                result["error"] = exc

        runner = threading.Thread(target=optimize, daemon=True)
        runner.start()
        # kill w0 while it is running a job whose planner subprocess is up
        killed = {}

        def victim_busy():
            keys = executor.client.processing(workers=[victim]).get(victim) or []
            planners = victim_proc.children()
            if keys and planners:
                killed["key"], killed["planners"] = keys[0], planners
                return True
            return False

        assert wait_until(victim_busy, timeout=30), "w0 never ran a job"
        time.sleep(0.3)
        assert executor.client.processing(workers=[victim]).get(victim), "w0 finished before the kill"
        victim_proc.send_signal(signal.SIGKILL)
        runner.join(timeout=60)
        assert not runner.is_alive(), "the optimization did not finish after the kill"
        if "error" in result:
            raise result["error"]
        assert result["summary"]["finished"]

        got = rows(tmp_path / "out")
        ids = [r["job_id"] for r in got]
        assert len(ids) == len(set(ids)) == TOTAL           # complete, nothing twice
        tells = [e[1] for e in events(tmp_path / "out") if e[0] == "tell"]
        assert sorted(tells) == sorted(ids)
        check_same_schedule(got, local_run)

        # the job that was running on w0 was run again, on w1, and stored once
        job_id = killed["key"][len("hyperplan-"):-13]
        row = next(r for r in got if r["job_id"] == job_id)
        assert row["worker"].startswith(survivor + "/"), row["worker"]
        assert row["status"] == "SUCCESS", row
        resubmits = (row["timings"] or {}).get("dask_resubmits")
        assert resubmits == (1.0 if allowed_failures == 0 else None), row["timings"]
        # a dead Dask worker leaves no planner behind
        assert wait_until(lambda: all(gone(p) for p in killed["planners"]), timeout=5)
        # problems travelled as a bundle; the workers needed no model cache of their own
        digest = make_bundle(cfg.problems).digest
        assert (cache / "bundles" / digest / ".complete").exists()
        assert not (cache / "models").exists()

        survivor_planners = psutil.Process(cluster.workers["w1"].pid).children()
        assert survivor_planners  # persistent between jobs
    finally:
        if executor is not None:
            executor.close()
        cluster.stop()
    assert all(p.poll() is not None for p in cluster.workers.values())
    assert cluster.scheduler.poll() is not None
    assert wait_until(lambda: all(gone(p) for p in survivor_planners), timeout=10)


def test_bundle_carries_everything_a_problem_needs(tmp_path, monkeypatch):
    bundle = make_bundle([FETCH_BOX])
    assert make_bundle([FETCH_BOX]).digest == bundle.digest        # content-addressed, stable
    names = set(bundle.files)
    assert any(n.endswith("robots/fetch.yaml") for n in names)
    assert any(n.endswith("scenes/box.yaml") for n in names)
    assert any(n.endswith("fetch/fetch.urdf") for n in names) and any(n.endswith(".stl") for n in names)
    assert not any(n.endswith(".dae") for n in names)              # visual meshes stay home
    assert bundle.size < 2_000_000
    root = bundle.unpack(tmp_path / "bundles")
    assert bundle.unpack(tmp_path / "bundles") == root             # unpacked once
    # on a node without the model cache: the copy must not need it
    monkeypatch.setenv("HYPERPLAN_CACHE", str(tmp_path / "empty-cache"))
    import hyperplan.problems.problem as problem_mod
    monkeypatch.setattr(problem_mod, "_ROBOT_CACHE", {})
    monkeypatch.setattr(problem_mod, "_SCENE_CACHE", {})
    from hyperplan.robot.links import link_geometries
    p = problem_mod.load_problem(root / bundle.problems[0])
    assert p.id == "fetch-box-nominal"
    assert str(p.robot.urdf_path).startswith(str(root)) and str(p.scene.file).startswith(str(root))
    assert link_geometries(p.robot)
    assert not (tmp_path / "empty-cache").exists()


def test_dask_scheduler_option_selects_the_dask_executor(tmp_path, monkeypatch):
    from hyperplan import cli
    # the command module holds its own reference to run_optimization: patch it there
    import hyperplan.commands.optimize as optimize_mod
    (tmp_path / "c.yaml").write_text(CONFIG)
    seen = {}

    def fake_run(cfg, **kw):
        seen["cfg"] = cfg
        return {"best": None, "csv": ""}

    monkeypatch.setattr(optimize_mod, "run_optimization", fake_run)
    cli.main(["optimize", str(tmp_path / "c.yaml"), "--no-baseline", "--dask-scheduler", "tcp://127.0.0.1:8786"])
    assert seen["cfg"].executor == "dask" and seen["cfg"].scheduler == "tcp://127.0.0.1:8786"


_DEAD = type("DeadWorker", (), {"address": "tcp://127.0.0.1:2"})()


class _FakeFuture:
    def __init__(self, outcome):
        self.outcome = outcome
        self.released = False

    def result(self):
        if isinstance(self.outcome, BaseException):
            raise self.outcome
        return self.outcome

    def release(self):
        self.released = True


class _FakeClient:
    """Answers each submit with the next scripted result (an exception or a return value)."""

    def __init__(self, script, status="running"):
        self.script = list(script)
        self.status = status
        self.keys = []
        self.futures = []

    def submit(self, fn, *args, key, pure, retries):
        self.keys.append(key)
        self.futures.append(_FakeFuture(self.script.pop(0)))
        return self.futures[-1]


def _executor_with(client, resubmits=2):
    import concurrent.futures as cf
    import threading
    from hyperplan.executors.bundle import Bundle
    from hyperplan.executors.dask import DaskExecutor
    ex = DaskExecutor.__new__(DaskExecutor)
    ex.address, ex.engine, ex.memory_limit_mb = "tcp://127.0.0.1:1", "python", None
    ex.retries, ex.resubmits, ex._closed = 2, resubmits, False
    ex.client = client
    ex.bundle = lambda problems: Bundle(files={"p.yaml": b""}, problems=["p.yaml"])
    ex._pool = cf.ThreadPoolExecutor(2)
    ex._bundle_lock = threading.Lock()
    return ex


def _job():
    from hyperplan.planning.job import PlanningJob
    return PlanningJob(problems=[FETCH_BOX], planner="RRTConnect", budget=0.1, id="0-1-0")


def test_killed_worker_and_lost_futures_are_resubmitted_under_new_keys():
    import concurrent.futures as cf
    from distributed.scheduler import KilledWorker
    from hyperplan.executors.base import Outcome
    from hyperplan.planning.statuses import Status
    done = Outcome(Status.SUCCESS, worker="w")
    client = _FakeClient([KilledWorker("k", _DEAD, 0), cf.CancelledError("lost"), ("outcome", done)])
    ex = _executor_with(client)
    out = ex.submit(_job()).result(timeout=10)
    assert out.status == Status.SUCCESS and out.timings["dask_resubmits"] == 2.0
    assert len(set(client.keys)) == 3 and all(k.startswith("hyperplan-0-1-0-") for k in client.keys)
    assert all(f.released for f in client.futures)
    ex._pool.shutdown()


def test_a_job_that_keeps_losing_workers_ends_crashed_and_a_lost_scheduler_stops_the_run():
    import concurrent.futures as cf
    from distributed.scheduler import KilledWorker
    from hyperplan.errors import UserError
    from hyperplan.planning.statuses import Status
    ex = _executor_with(_FakeClient([KilledWorker("k", _DEAD, 0)] * 3), resubmits=2)
    out = ex.submit(_job()).result(timeout=10)
    assert out.status == Status.CRASHED and "lost 3 times" in out.message
    ex._pool.shutdown()
    ex = _executor_with(_FakeClient([cf.CancelledError("gone")], status="closing"))
    with pytest.raises(UserError, match="lost the connection to the Dask scheduler"):
        ex.submit(_job()).result(timeout=10)
    ex._pool.shutdown()
    ex = _executor_with(_FakeClient([("user-error", "unknown parameter 'x'")]))
    with pytest.raises(UserError, match="unknown parameter"):
        ex.submit(_job()).result(timeout=10)
    ex._pool.shutdown()
