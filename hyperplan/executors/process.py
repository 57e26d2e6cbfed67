"""One worker subprocess seen from the caller: send a job, collect its outcome, never hang.

A job ends in one of four ways (the statuses of :mod:`hyperplan.planning.statuses`): SUCCESS (the worker said ``done``),
TIMEOUT (still running at the job's wall limit: the worker is killed),
CRASHED (the worker died, or reported a bug), MEMOUT (the worker ran out of
its memory limit). Records that arrived before the end are kept either way.
After anything but SUCCESS the process is gone and the next job starts a
fresh one. A worker that dies before it is ready is started again, up to
``START_ATTEMPTS`` times; then the job ends CRASHED (MEMOUT when it ran out
of memory) with the worker's last stderr lines, and the run goes on.
"""

from __future__ import annotations

import collections
import errno
import json
import os
import selectors
import signal
import subprocess
import sys
import threading
import time
from typing import Callable

from ..errors import UserError
from ..planning.job import PlanningJob
from ..planning.records import RunRecord
from ..planning.statuses import Status
from .base import Outcome
from .lifeline import Lifeline

STARTUP_LIMIT = 120.0  # seconds for imports and loading a job's problems
START_ATTEMPTS = 3     # a worker that fails to start is tried this often, then the job is CRASHED/MEMOUT
_EOF = {"type": "eof"}
_MEMOUT_MARKERS = ("MemoryError", "std::bad_alloc", "out of memory", "Cannot allocate memory",
                   "failed to map segment",  # a shared library that no longer fits the address-space limit
                   # CPython's compile() when an allocation inside it fails (seen at a 256 MB limit while
                   # the worker imported the planner catalogue; tests/executors/test_worker_faults.py)
                   "<built-in function compile> returned NULL without setting an exception")


class StartFailure(Exception):
    """A worker process did not get to ``ready``; ``memout`` when it ran out of memory doing so."""

    def __init__(self, message: str, memout: bool):
        super().__init__(message)
        self.memout = memout


class WorkerProcess:
    """A persistent ``python -m hyperplan.executors.worker`` that runs jobs one at a time."""

    def __init__(self, engine: str = "python", memory_limit_mb: int | None = None, name: str = "w0",
                 command: list[str] | None = None, env: dict[str, str] | None = None):
        self.engine = engine
        self.memory_limit_mb = memory_limit_mb
        self.name = name
        self._command = command
        self._env = env
        self._proc: subprocess.Popen | None = None
        self._stderr_tail: collections.deque[str] = collections.deque(maxlen=200)
        self._buffer = b""
        self.jobs_run = 0
        self.restarts = 0
        self.engine_name = ""
        self.ompl_version = ""
        self._lifeline = None
        self._drainer: threading.Thread | None = None

    # -- process lifetime --------------------------------------------------
    def _start(self) -> None:
        """Start the process and wait for ``ready``; StartFailure if it never gets there."""
        cmd = self._command or [sys.executable, "-m", "hyperplan.executors.worker", "--engine", self.engine]
        if self.memory_limit_mb and not self._command:
            cmd += ["--memory-limit", str(self.memory_limit_mb)]
        lifeline = Lifeline()
        env = dict(os.environ, **(self._env or {}), **lifeline.env())
        env.setdefault("PYTHONUNBUFFERED", "1")
        if self.memory_limit_mb:
            # OpenBLAS (under numpy/scipy) spins forever instead of failing when its per-thread
            # buffers do not fit under an address-space limit; with one thread it fails cleanly
            env.setdefault("OPENBLAS_NUM_THREADS", "1")
        try:
            self._proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                          stderr=subprocess.PIPE, env=env, start_new_session=True,
                                          pass_fds=(lifeline.child_fd,))
        except OSError as exc:
            lifeline.close()
            raise StartFailure(f"worker {self.name} could not be started: {exc}", memout=exc.errno == errno.ENOMEM) from None
        lifeline.started()
        self._lifeline = lifeline
        self._buffer = b""
        self._stderr_tail.clear()
        self._drainer = threading.Thread(target=self._drain_stderr, args=(self._proc,), daemon=True)
        self._drainer.start()
        msg = self._read_message(time.monotonic() + STARTUP_LIMIT)
        if isinstance(msg, dict) and msg.get("type") == "error" and msg.get("kind") == "user":
            self.kill()
            raise UserError(msg["message"])
        if msg is None or msg is _EOF or msg.get("type") != "ready":
            try:
                code = self._proc.wait(timeout=2) if msg is _EOF else self._proc.poll()
            except subprocess.TimeoutExpired:
                code = None
            self._last_stderr()
            tail = self.stderr_tail()
            self.kill()
            what = (f"no ready message within {STARTUP_LIMIT:g} s" if msg is None
                    else "exited" + (f" by signal {-code}" if code is not None and code < 0
                                     else f" with exit code {code}" if code is not None else ""))
            memout = (isinstance(msg, dict) and msg.get("kind") == "memout") or \
                any(marker in tail for marker in _MEMOUT_MARKERS)
            raise StartFailure(f"worker {self.name} did not start ({what}){': ' + tail if tail else ''}", memout)
        self.engine_name = str(msg.get("engine", ""))
        self.ompl_version = str(msg.get("ompl_version", ""))

    def _start_retrying(self) -> StartFailure | None:
        """Start, retrying a failed start up to START_ATTEMPTS times; the last failure, or None."""
        failure = None
        for attempt in range(START_ATTEMPTS):
            try:
                self._start()
                return None
            except StartFailure as exc:
                failure = exc
                print(f"hyperplan: {exc} (attempt {attempt + 1} of {START_ATTEMPTS})", file=sys.stderr)
                time.sleep(0.2 * (attempt + 1))
        return failure

    def _last_stderr(self) -> None:
        """Let the stderr thread read what a process that is gone wrote last (it ends at EOF)."""
        if self._drainer is not None and self._proc is not None and self._proc.poll() is not None:
            self._drainer.join(timeout=2.0)
        else:
            time.sleep(0.05)

    def _drain_stderr(self, proc: subprocess.Popen) -> None:
        for line in iter(proc.stderr.readline, b""):
            self._stderr_tail.append(line.decode(errors="replace").rstrip())

    def stderr_tail(self, lines: int = 5) -> str:
        return " | ".join(list(self._stderr_tail)[-lines:])

    @property
    def pid(self) -> int | None:
        return self._proc.pid if self._proc else None

    def alive(self) -> bool:
        return self._proc is not None and self._proc.poll() is None

    def interrupt(self) -> None:
        """Kill the process group now, from any thread: a job running in :meth:`run` ends CRASHED."""
        proc = self._proc
        if proc is not None and proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def kill(self) -> None:
        if self._proc is None:
            return
        if self._proc.poll() is None:
            try:
                os.killpg(self._proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self._proc.wait()
        for stream in (self._proc.stdin, self._proc.stdout):
            try:
                stream.close()
            except OSError:
                pass
        self._proc = None
        if self._lifeline is not None:
            self._lifeline.close()
            self._lifeline = None

    def close(self) -> None:
        if self.alive():
            try:
                self._proc.stdin.close()
                self._proc.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                pass
        self.kill()

    # -- messages ------------------------------------------------------------
    def _read_message(self, deadline: float) -> dict | None:
        """Next JSON message; ``_EOF`` when the worker closed its end; None when the deadline passes."""
        proc = self._proc
        fd = proc.stdout.fileno()
        while b"\n" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return None
            with selectors.DefaultSelector() as sel:
                sel.register(fd, selectors.EVENT_READ)
                if not sel.select(min(remaining, 1.0)):
                    continue
            chunk = os.read(fd, 65536)
            if not chunk:
                return _EOF
            self._buffer += chunk
        line, self._buffer = self._buffer.split(b"\n", 1)
        return json.loads(line)

    # -- jobs -------------------------------------------------------------------
    def run(self, job: PlanningJob, *, grace: float = 5.0,
            on_record: Callable[[RunRecord, list[dict] | None], None] | None = None) -> Outcome:
        """Run ``job``; ``on_record(record, its validation verdicts or None)`` as each record arrives."""
        started = time.monotonic()
        if not self.alive():
            if self._proc is not None:
                self.kill()
            if self.jobs_run:
                self.restarts += 1
            failure = self._start_retrying()
            if failure is not None:
                self.jobs_run += 1
                return Outcome(Status.MEMOUT if failure.memout else Status.CRASHED, [],
                               f"{failure} (tried {START_ATTEMPTS} times)", time.monotonic() - started,
                               f"{self.name}:-")
        records: list[RunRecord] = []
        timings: dict[str, float] = {}
        self.jobs_run += 1
        label = f"{self.name}:{self.pid}"

        paths: dict[tuple[str, int], dict] = {}
        validations: dict[tuple[str, int], list[dict]] = {}

        def end(status: Status, message: str = "") -> Outcome:
            return Outcome(status, records, message, time.monotonic() - started, label, timings,
                           paths, validations, self.engine_name, self.ompl_version)

        try:
            self._proc.stdin.write((json.dumps(job.to_dict()) + "\n").encode())
            self._proc.stdin.flush()
        except BrokenPipeError:
            return self._died(end, "worker died before the job was sent")
        deadline = time.monotonic() + STARTUP_LIMIT
        while True:
            msg = self._read_message(deadline)
            if msg is _EOF:
                return self._died(end, "worker died")
            if msg is None:
                self.kill()
                return end(Status.TIMEOUT, f"killed after {time.monotonic() - started:.1f}s "
                                           f"(limit {job.wall_limit(grace):.1f}s)")
            kind = msg.get("type")
            if kind == "started":
                deadline = time.monotonic() + job.wall_limit(grace)
            elif kind == "record":
                records.append(RunRecord.from_dict(msg["record"]))
                key = (records[-1].problem, records[-1].run)
                if "path" in msg:
                    paths[key] = msg["path"]
                if "validation" in msg:
                    validations[key] = msg["validation"]
                    # re-validation is not planning: it does not eat into the job's wall limit
                    deadline += sum(v["seconds"] for v in msg["validation"])
                if on_record is not None:
                    on_record(records[-1], msg.get("validation"))
            elif kind == "done":
                timings.update(msg.get("timings", {}))
                return end(Status.SUCCESS)
            elif kind == "error":
                if msg.get("kind") == "user":
                    raise UserError(msg["message"])
                if msg.get("kind") == "memout":
                    self.kill()
                    return end(Status.MEMOUT, msg["message"])
                self.kill()
                return end(Status.CRASHED, msg.get("message", "worker error"))

    def _died(self, end, what: str) -> Outcome:
        code = self._proc.wait() if self._proc else None
        self._last_stderr()
        tail = self.stderr_tail()
        self.kill()
        if any(marker in tail for marker in _MEMOUT_MARKERS):
            return end(Status.MEMOUT, f"{what} (out of memory): {tail}")
        sig = f" by signal {-code}" if code is not None and code < 0 else f" with exit code {code}"
        return end(Status.CRASHED, f"{what}{sig}: {tail}" if tail else f"{what}{sig}")


def check_worker_starts(engine: str, memory_limit_mb: int | None, *, file: str | None = None) -> None:
    """Start one worker with ``memory_limit_mb`` and stop it; a limit too small to start any
    worker is a UserError naming the config's ``memory_limit_mb`` (before a run writes anything)."""
    if not memory_limit_mb:
        return
    worker = WorkerProcess(engine, memory_limit_mb, name="probe")
    try:
        worker._start()
    except StartFailure as exc:
        if exc.memout:
            raise UserError(f"{memory_limit_mb} MB is too small to start a worker of the {engine} engine "
                            f"({exc}); raise it (a worker needs about 400-512 MB just to start, more to plan) "
                            "or remove the limit", file=file, field="memory_limit_mb") from None
        raise UserError(f"a worker does not start with this limit: {exc}", file=file,
                        field="memory_limit_mb") from None
    finally:
        worker.close()
