"""Evaluations on a Dask cluster (``executor: {kind: dask, scheduler: tcp://host:8786}``).

The optimizer, its SQLite store and the config stay on the machine that runs
``hyperplan optimize``; only planning jobs travel. :class:`DaskExecutor` has
the interface of :class:`~hyperplan.executors.local.LocalExecutor`:
``submit(job)`` returns a :class:`concurrent.futures.Future` resolving to an
:class:`~hyperplan.executors.process.Outcome`, ``slots`` says how many jobs
can run at once, ``close()`` lets go of the cluster.

How a job runs on a Dask worker
-------------------------------
Each Dask worker holds a pool of our persistent worker subprocesses
(``python -m hyperplan.worker``, the same engine and records as a local run),
one per Dask thread that has run a job, in the worker plugin
``hyperplan-planners``. They keep their loaded robots, meshes and scenes
between jobs, and a planner that crashes or hangs ends as a CRASHED or
TIMEOUT outcome exactly as it does locally: the subprocess dies, the Dask
worker does not. A subprocess exits by itself within a second of its Dask
worker dying (it watches its parent), so a killed worker leaves no planners
behind.

How problems travel (no shared file system)
-------------------------------------------
Before the first job on a set of problems, the executor packs every file the
problems need into a *bundle*: the problem files, the robot YAML, its URDF,
SRDF, allowed-collision list and the URDF's collision meshes (a package a
mesh was found in through ROS_PACKAGE_PATH or AMENT_PREFIX_PATH is added to
the bundled robot file's ``packages:``, as the nodes lack that
environment), the scene files
(with their includes, mesh files and OctoMaps) and MoveIt request files. The
files keep their layout relative to one common folder, so every relative
reference inside them still holds. The robot models cache (``{models}`` in a
robot YAML) is shipped too, not fetched on the nodes: only the collision
meshes a URDF names (a few hundred kB for Fetch) are packed, and on unpacking
``{models}`` in the robot YAML is replaced by the unpacked copy. Nodes need
neither PyPI nor the model cache.

A bundle is named by the SHA-256 of its contents and sent once, as the worker
plugin ``hyperplan-bundle-<hash>``: the scheduler hands it to every worker
that is connected now or joins later, and each worker unpacks it once into
``$HYPERPLAN_CACHE/bundles/<hash>`` (default ``~/.cache/hyperplan/bundles``;
unpacked into a temporary folder and renamed into place, so workers of one
node can share the folder). Each job's problem paths are rewritten to the
unpacked copies on the worker. References by absolute path inside problem,
robot or scene files are not rewritten: those files must exist at that path
on the nodes (a warning names them).

What must be on every node: hyperplan itself (the same version), with the
engine the config asks for, and the same ``dask``/``distributed`` versions as
the machine running ``optimize``. ``engine: auto`` is resolved on that machine
(native when built there, else python) and the workers are told the result,
so every evaluation of a run plans with the engine its search space was
restricted to; a node that lacks it fails the job loudly.

A worker lost mid-evaluation
----------------------------
When a Dask worker dies, the scheduler reschedules the jobs it was running on
other workers by itself (up to ``distributed.scheduler.allowed-failures``
deaths per job). A job whose Dask future still ends in ``KilledWorker`` or is
lost (cancelled while the client is connected) is submitted again under a new
key, up to ``resubmits`` times, then ends as CRASHED; an exception raised
inside the task is retried ``retries`` times by Dask. Either way each
``submit`` resolves exactly once, so the optimizer gets one result per job id
and the store (which ignores a duplicate job id anyway) keeps it once. When
the connection to the scheduler itself is lost, the running jobs' futures
raise :class:`~hyperplan.errors.UserError`: the run stops and can be resumed.
"""

from __future__ import annotations

import concurrent.futures as cf
import hashlib
import os
import shutil
import sys
import tempfile
import threading
import uuid
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from ..errors import UserError
from ..job import Job
from ..optimizers.base import Status
from ..engines.describe import resolve_engine
from .process import Outcome, WorkerProcess

POOL_PLUGIN = "hyperplan-planners"
BUNDLE_FORMAT = 1
_COMPLETE = ".complete"

# The worker subprocess as started on a Dask worker: ``python -m hyperplan.worker``
# plus a thread that ends the process when its parent (the Dask worker) is gone.
_WATCHED_WORKER = """\
import os, runpy, sys, threading, time
parent = os.getppid()
def _watch():
    while True:
        time.sleep(0.5)
        if os.getppid() != parent:
            os._exit(70)
threading.Thread(target=_watch, daemon=True, name="parent-watch").start()
sys.argv = ["hyperplan.worker", *sys.argv[1:]]
runpy.run_module("hyperplan.worker", run_name="__main__", alter_sys=True)
"""


# ============================================================================ bundles
@dataclass
class Bundle:
    """The files some problems need, keyed by their path below one common folder."""

    files: dict[str, bytes]
    problems: list[str]                      # the problems' paths inside the bundle, in order
    expand_models: list[str] = field(default_factory=list)  # files whose "{models}" is replaced
    models: str | None = None                # the models cache inside the bundle
    absolute_refs: list[str] = field(default_factory=list)
    digest: str = ""

    def __post_init__(self):
        if not self.digest:
            h = hashlib.sha256(f"hyperplan-bundle-{BUNDLE_FORMAT}\n".encode())
            for rel in sorted(self.files):
                h.update(f"{rel}\0{hashlib.sha256(self.files[rel]).hexdigest()}\n".encode())
            h.update(repr((sorted(self.expand_models), self.models)).encode())
            self.digest = h.hexdigest()

    @property
    def size(self) -> int:
        return sum(len(b) for b in self.files.values())

    def unpack(self, cache: Path) -> Path:
        """The unpacked copy under ``cache/<digest>`` (made once; safe against concurrent unpacking)."""
        dest = cache / self.digest
        if (dest / _COMPLETE).exists():
            return dest
        cache.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=cache, prefix=f".{self.digest[:12]}-"))
        try:
            models = str(dest / self.models) if self.models is not None else None
            for rel, data in self.files.items():
                parts = Path(rel).parts
                if Path(rel).is_absolute() or ".." in parts or not parts:
                    raise ValueError(f"bad path in bundle: {rel!r}")
                target = tmp / rel
                target.parent.mkdir(parents=True, exist_ok=True)
                if rel in self.expand_models and models is not None:
                    data = data.decode().replace("{models}", models).encode()
                target.write_bytes(data)
            (tmp / _COMPLETE).write_text(f"{len(self.files)} files\n")
            try:
                os.rename(tmp, dest)
            except OSError:
                if not (dest / _COMPLETE).exists():  # not a concurrent unpack that won the race
                    raise
        finally:
            if tmp.exists():
                shutil.rmtree(tmp, ignore_errors=True)
        return dest


def bundle_cache() -> Path:
    """Where Dask workers unpack bundles: ``$HYPERPLAN_CACHE/bundles`` or ``~/.cache/hyperplan/bundles``."""
    env = os.environ.get("HYPERPLAN_CACHE")
    base = Path(env) if env else Path.home() / ".cache" / "hyperplan"
    return base / "bundles"


def _lexical(path: str | Path) -> Path:
    """An absolute path, normalised as text (what a worker will look up inside the bundle)."""
    return Path(os.path.normpath(os.path.abspath(os.fspath(path))))


class _Collector:
    """Walks problem, robot, scene and URDF files for the files they reference."""

    def __init__(self):
        self.files: dict[Path, Path] = {}      # lexical path -> path to read
        self.expand: set[Path] = set()
        self.absolute: set[str] = set()
        self.uses_models = False
        # robot file -> {package: folder} for packages found through the ROS environment
        self.env_packages: dict[Path, dict[str, Path]] = {}
        self._seen: set[tuple[str, Path]] = set()

    def _once(self, kind: str, path: Path) -> bool:
        key = (kind, path)
        if key in self._seen:
            return False
        self._seen.add(key)
        return True

    def add(self, path: Path, what: str) -> Path:
        lex = _lexical(path)
        if not Path(path).is_file():
            raise UserError(f"{what} {path} not found (needed on the Dask workers)")
        self.files[lex] = Path(path)
        return lex

    def ref(self, text: str, base: Path, owner: Path, *, models_ok: bool = False) -> Path:
        """The file a reference in ``owner`` names (relative to ``base``)."""
        if "{models}" in text:
            if not models_ok:
                raise UserError(f"{owner}: {{models}} is only expanded in a robot's urdf, srdf and "
                                f"allowed_collisions")
            from ..robot.models import models_dir
            self.expand.add(_lexical(owner))
            self.uses_models = True
            return Path(text.replace("{models}", str(models_dir()))).expanduser()
        p = Path(text).expanduser()
        if p.is_absolute():
            self.absolute.add(f"{owner}: {text}")
            return p
        return base / p

    # -- file kinds ---------------------------------------------------------------
    def problem(self, path: Path) -> None:
        from ..yamlio import load_yaml
        lex = _lexical(path)
        if not self._once("problem", lex):
            return
        self.add(path, "problem file")
        data = load_yaml(path)
        if not isinstance(data, dict):
            return
        base = path.parent
        if isinstance(data.get("robot"), str):
            self.robot(self.ref(data["robot"], base, path))
        if isinstance(data.get("scene"), str):
            self.scene(self.ref(data["scene"], base, path))
        if isinstance(data.get("request"), str):
            self.add(self.ref(data["request"], base, path), "motion plan request")

    def robot(self, path: Path) -> None:
        from ..yamlio import load_yaml
        if not self._once("robot", _lexical(path)):
            return
        self.add(path, "robot file")
        data = load_yaml(path)
        if not isinstance(data, dict):
            return
        base = path.parent
        packages = data.get("packages") if isinstance(data.get("packages"), dict) else {}
        packages = {k: self.ref(v, base, path, models_ok=True) for k, v in packages.items() if isinstance(v, str)}
        if isinstance(data.get("urdf"), str):
            self.urdf(self.ref(data["urdf"], base, path, models_ok=True), packages, owner=_lexical(path))
        if isinstance(data.get("srdf"), str):
            self.add(self.ref(data["srdf"], base, path, models_ok=True), "SRDF")
        allowed = data.get("allowed_collisions")
        if isinstance(allowed, str) and allowed != "srdf":
            self.add(self.ref(allowed, base, path, models_ok=True), "allowed-collisions file")

    def urdf(self, path: Path, packages: dict[str, Path] | None = None, owner: Path | None = None) -> None:
        from ..robot.description import mesh_resolver
        if not self._once("urdf", _lexical(path)):
            return
        self.add(path, "URDF")
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as exc:
            raise UserError(f"not valid XML: {exc}", file=str(path)) from None
        resolve = mesh_resolver(path.parent, packages)
        # only collision meshes: planning never reads the visual ones
        for collision in root.iter("collision"):
            for mesh in collision.iter("mesh"):
                name = mesh.get("filename")
                if name:
                    if name.startswith("file://") or Path(name).is_absolute():
                        self.absolute.add(f"{path}: {name}")
                    self.add(resolve.resolve(name, what="collision mesh", file=str(path)), "collision mesh")
                    found = resolve.environment_package(name)
                    if found and owner is not None:
                        self.env_packages.setdefault(owner, {})[found[0]] = _lexical(found[1])

    def scene(self, path: Path) -> None:
        from ..yamlio import load_yaml
        if not self._once("scene", _lexical(path)):
            return
        self.add(path, "scene file")
        data = load_yaml(path)
        if not isinstance(data, dict) or "world" in data:  # a MoveIt PlanningScene: meshes are inline
            return
        base = path.parent
        if isinstance(data.get("include"), str):
            self.scene(self.ref(data["include"], base, path))
        for obj in data.get("objects") or []:
            if isinstance(obj, dict) and isinstance(obj.get("mesh"), str):
                self.add(self.ref(obj["mesh"], base, path), "scene mesh")
        if isinstance(data.get("octomap"), str):
            self.add(self.ref(data["octomap"], base, path), "OctoMap file")


def make_bundle(problems: list[str]) -> Bundle:
    """Pack the files ``problems`` need (see the module docstring)."""
    c = _Collector()
    for p in problems:
        c.problem(Path(p))
    anchors = [str(p) for p in c.files]
    models_lex = None
    if c.uses_models:
        from ..robot.models import models_dir
        models_lex = _lexical(models_dir())
        anchors.append(str(models_lex))
    root = Path(os.path.commonpath(anchors)) if len(anchors) > 1 else Path(anchors[0]).parent

    def rel(p: Path) -> str:
        return Path(os.path.relpath(p, root)).as_posix()

    files = {rel(lex): src.read_bytes() for lex, src in c.files.items()}
    for robot, found in c.env_packages.items():
        # the nodes lack this machine's ROS environment: the bundled robot file names those packages
        data = yaml.safe_load(files[rel(robot)])
        given = data.get("packages") if isinstance(data.get("packages"), dict) else {}
        data["packages"] = {**{pkg: os.path.relpath(folder, robot.parent) for pkg, folder in found.items()},
                            **given}
        files[rel(robot)] = yaml.safe_dump(data, sort_keys=False).encode()
    bundle = Bundle(files=files, problems=[rel(_lexical(p)) for p in problems],
                    expand_models=sorted(rel(p) for p in c.expand),
                    models=rel(models_lex) if models_lex is not None else None,
                    absolute_refs=sorted(c.absolute))
    if bundle.absolute_refs:
        warnings.warn("these references are absolute paths and must exist on every Dask worker: "
                      + "; ".join(bundle.absolute_refs), stacklevel=2)
    return bundle


# ============================================================================ worker side
try:
    from distributed.diagnostics.plugin import WorkerPlugin as _WorkerPluginBase
except ImportError:  # the module stays importable (e.g. for make_bundle) without distributed
    _WorkerPluginBase = object  # type: ignore[assignment,misc]


class BundlePlugin(_WorkerPluginBase):
    """Unpacks one bundle on every worker (now and when it joins)."""

    idempotent = True

    def __init__(self, bundle: Bundle):
        self.bundle = bundle
        self.name = plugin_name(bundle.digest)
        self.path: Path | None = None

    def setup(self, worker=None):
        self.path = self.bundle.unpack(bundle_cache())

    def ensure(self) -> Path:
        if self.path is None or not (self.path / _COMPLETE).exists():
            self.setup()
        return self.path


def plugin_name(digest: str) -> str:
    return f"hyperplan-bundle-{digest[:20]}"


class PlannerPool(_WorkerPluginBase):
    """Persistent worker subprocesses of one Dask worker, one per thread in use."""

    idempotent = True
    name = POOL_PLUGIN

    def setup(self, worker=None):
        self._lock = threading.Lock()
        self._free: dict[tuple, list[WorkerProcess]] = {}
        self._all: list[WorkerProcess] = []
        self._address = getattr(worker, "address", "") if worker is not None else ""

    def acquire(self, engine: str, memory_limit_mb: int | None) -> WorkerProcess:
        key = (engine, memory_limit_mb)
        with self._lock:
            free = self._free.setdefault(key, [])
            if free:
                return free.pop()
            cmd = [sys.executable, "-c", _WATCHED_WORKER, "--engine", engine]
            if memory_limit_mb:
                cmd += ["--memory-limit", str(memory_limit_mb)]
            wp = WorkerProcess(engine, memory_limit_mb, name=f"p{len(self._all)}", command=cmd)
            self._all.append(wp)
            return wp

    def release(self, wp: WorkerProcess) -> None:
        with self._lock:
            self._free.setdefault((wp.engine, wp.memory_limit_mb), []).append(wp)

    def pids(self) -> list[int]:
        with self._lock:
            return [wp.pid for wp in self._all if wp.alive()]

    def teardown(self, worker=None):
        for wp in list(getattr(self, "_all", [])):
            wp.close()


def evaluate(job: dict[str, Any], digest: str, engine: str, memory_limit_mb: int | None):
    """The Dask task: one planning job on this worker's pool.

    Returns ``("outcome", Outcome)`` or ``("user-error", message)`` (a mistake in
    the input: the same on every worker, so not worth a retry).
    """
    from distributed import get_worker
    worker = get_worker()
    bundle = worker.plugins.get(plugin_name(digest))
    if bundle is None:
        raise RuntimeError(f"bundle {digest[:12]} is not on worker {worker.address}")
    pool = worker.plugins.get(POOL_PLUGIN)
    if pool is None:
        raise RuntimeError(f"worker {worker.address} has no {POOL_PLUGIN} plugin")
    root = bundle.ensure()
    job = Job.from_dict({**job, "problems": [str(root / rel) for rel in job["problems"]]})
    wp = pool.acquire(engine, memory_limit_mb)
    try:
        outcome = wp.run(job)
    except UserError as exc:
        return "user-error", str(exc)
    finally:
        pool.release(wp)
    outcome.worker = f"{worker.address}/{outcome.worker}"
    return "outcome", outcome


# ============================================================================ client side
class DaskExecutor:
    """Runs planning jobs on the workers of a Dask scheduler (see the module docstring).

    ``retries``: Dask retries of a task that raised; ``resubmits``: new
    submissions of a job whose worker was lost (``KilledWorker``, lost
    future) before it ends as CRASHED.
    """

    def __init__(self, scheduler_address: str | None, engine: str = "auto",
                 memory_limit_mb: int | None = None, *, retries: int = 2, resubmits: int = 3,
                 connect_timeout: float = 30.0, worker_timeout: float = 120.0):
        try:
            from distributed import Client
        except ImportError:
            raise UserError("executor: dask needs the packages dask and distributed "
                            "(pip install dask distributed)") from None
        if not scheduler_address:
            raise UserError("executor: dask needs the scheduler's address, e.g. tcp://host:8786")
        self.address = scheduler_address
        self.engine = resolve_engine(engine)
        self.memory_limit_mb = memory_limit_mb
        self.retries = retries
        self.resubmits = resubmits
        try:
            self.client = Client(scheduler_address, timeout=connect_timeout, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise UserError(f"could not reach the Dask scheduler at {scheduler_address}: {exc}") from None
        self._closed = False
        try:
            try:
                self.client.wait_for_workers(1, timeout=worker_timeout)
            except TimeoutError:
                raise UserError(f"no Dask worker joined the scheduler at {scheduler_address} within "
                                f"{worker_timeout:g} s (start `dask worker {scheduler_address}` on the nodes)"
                                ) from None
            self.client.register_plugin(PlannerPool(), name=POOL_PLUGIN)
            self._initial_slots = self._threads()
        except BaseException:
            self.client.close()
            raise
        self._bundles: dict[tuple[str, ...], Bundle] = {}
        self._bundle_lock = threading.Lock()
        self._pool = cf.ThreadPoolExecutor(max_workers=max(16, 2 * self._initial_slots),
                                           thread_name_prefix="hyperplan-dask")

    # -- cluster -----------------------------------------------------------------
    def _threads(self) -> int:
        return sum(self.client.nthreads().values())

    @property
    def slots(self) -> int:
        """Threads of the workers connected now (at start if none are); at least 1."""
        try:
            live = self._threads()
        except Exception:  # noqa: BLE001 - a lost scheduler shows up in the jobs, not here
            live = 0
        return max(1, live or self._initial_slots)

    def bundle(self, problems: list[str]) -> Bundle:
        """The bundle of ``problems``, made and sent to the workers on first use."""
        key = tuple(str(_lexical(p)) for p in problems)
        with self._bundle_lock:
            b = self._bundles.get(key)
            if b is None:
                b = make_bundle(list(problems))
                self.client.register_plugin(BundlePlugin(b), name=plugin_name(b.digest))
                self._bundles[key] = b
            return b

    # -- jobs ----------------------------------------------------------------------
    def submit(self, job: Job, tag: Any = None) -> cf.Future:
        future = self._pool.submit(self._run, job)
        future.tag = tag  # type: ignore[attr-defined]
        return future

    def _run(self, job: Job) -> Outcome:
        from distributed.scheduler import KilledWorker
        bundle = self.bundle(job.problems)
        payload = {**job.to_dict(), "problems": list(bundle.problems)}
        lost: list[str] = []
        for _ in range(self.resubmits + 1):
            if self._closed:
                raise cf.CancelledError()
            key = f"hyperplan-{job.id or 'job'}-{uuid.uuid4().hex[:12]}"
            fut = self.client.submit(evaluate, payload, bundle.digest, self.engine, self.memory_limit_mb,
                                     key=key, pure=False, retries=self.retries)
            try:
                kind, value = fut.result()
            except KilledWorker as exc:
                lost.append(f"KilledWorker: {exc}")
                continue
            except cf.CancelledError as exc:
                if self._closed:
                    raise
                if self.client.status != "running":
                    raise UserError(f"lost the connection to the Dask scheduler at {self.address}; "
                                    f"finished evaluations are stored: run again to resume") from None
                lost.append(f"lost future: {exc}")
                continue
            finally:
                fut.release()
            if kind == "user-error":
                raise UserError(value)
            outcome: Outcome = value
            if lost:
                outcome.timings = {**outcome.timings, "dask_resubmits": float(len(lost))}
            return outcome
        return Outcome(Status.CRASHED, message=f"Dask workers were lost {len(lost)} times while running "
                                               f"this job: {' | '.join(lost)}")

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._pool.shutdown(wait=False, cancel_futures=True)
        self.client.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


# ============================================================================ a cluster on this machine
class LocalDaskCluster:
    """A ``dask scheduler`` and ``dask worker`` subprocesses on 127.0.0.1 (tests, benchmarks, trying it out).

    Workers are named ``w0``, ``w1``, ... and started without a nanny, so the
    process in :attr:`workers` *is* the Dask worker (kill it to lose the
    worker). Everything started is stopped by :meth:`stop` (or on leaving a
    ``with`` block).
    """

    def __init__(self, n_workers: int, workdir: str | Path, *, nthreads: int = 1,
                 env: dict[str, str] | None = None, scheduler_env: dict[str, str] | None = None):
        self.n_workers = n_workers
        self.nthreads = nthreads
        self.workdir = Path(workdir)
        self.env = env or {}
        self.scheduler_env = scheduler_env or {}
        self.scheduler = None
        self.workers: dict[str, Any] = {}     # name -> subprocess.Popen
        self.address: str | None = None
        self.worker_addresses: dict[str, str] = {}  # name -> address, once started
        self._logs: list[Any] = []

    def _spawn(self, cmd: list[str], log_name: str, env: dict[str, str]):
        import subprocess
        root = str(Path(__file__).resolve().parents[2])
        full_env = dict(os.environ, **env)
        full_env["PYTHONPATH"] = os.pathsep.join(filter(None, [root, full_env.get("PYTHONPATH")]))
        log = open(self.workdir / log_name, "wb")
        self._logs.append(log)
        return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env=full_env, start_new_session=True)

    def start(self, timeout: float = 60.0) -> str:
        """Start the scheduler and the workers; returns the scheduler's address once all joined."""
        import json
        import time
        self.workdir.mkdir(parents=True, exist_ok=True)
        sched_file = self.workdir / "scheduler.json"
        sched_file.unlink(missing_ok=True)
        self.scheduler = self._spawn(
            [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
             "--no-dashboard", "--scheduler-file", str(sched_file)], "scheduler.log", self.scheduler_env)
        for i in range(self.n_workers):
            self.add_worker(f"w{i}", sched_file)
        deadline = time.monotonic() + timeout
        while not sched_file.exists():
            if self.scheduler.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"the Dask scheduler did not start: see {self.workdir / 'scheduler.log'}")
            time.sleep(0.05)
        while True:
            try:
                self.address = json.loads(sched_file.read_text())["address"]
                break
            except (ValueError, KeyError):  # still being written
                time.sleep(0.05)
        from distributed import Client
        with Client(self.address, timeout=timeout, set_as_default=False) as client:
            client.wait_for_workers(self.n_workers, timeout=max(1.0, deadline - time.monotonic()))
            self.worker_addresses = {info["name"]: addr for addr, info in
                                     client.scheduler_info(n_workers=-1)["workers"].items()}
        return self.address

    def add_worker(self, name: str, sched_file: Path | None = None):
        sched_file = sched_file or self.workdir / "scheduler.json"
        local = self.workdir / f"{name}-space"
        local.mkdir(parents=True, exist_ok=True)
        self.workers[name] = self._spawn(
            [sys.executable, "-m", "distributed.cli.dask_worker", "--scheduler-file", str(sched_file),
             "--nthreads", str(self.nthreads), "--no-nanny", "--host", "127.0.0.1", "--no-dashboard",
             "--name", name, "--local-directory", str(local), "--memory-limit", "0",
             "--death-timeout", "30"], f"{name}.log", self.env)
        return self.workers[name]

    def stop(self, timeout: float = 10.0) -> None:
        import signal
        import subprocess
        procs = [*self.workers.values(), *([self.scheduler] if self.scheduler else [])]
        for p in procs:  # workers first: a graceful close tears the planner pools down
            if p.poll() is None:
                p.terminate()
        for p in procs:
            try:
                p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                p.wait()
        for log in self._logs:
            log.close()
        self._logs.clear()

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.stop()
