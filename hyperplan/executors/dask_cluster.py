"""A Dask scheduler and workers as subprocesses on 127.0.0.1: for tests, benchmarks and trying it out."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any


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
        root = str(Path(__file__).resolve().parents[2])
        full_env = dict(os.environ, **env)
        full_env["PYTHONPATH"] = os.pathsep.join(filter(None, [root, full_env.get("PYTHONPATH")]))
        log = open(self.workdir / log_name, "wb")
        self._logs.append(log)
        return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env=full_env, start_new_session=True)

    def start(self, timeout: float = 60.0) -> str:
        """Start the scheduler and the workers; returns the scheduler's address once all joined."""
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
