"""One worker subprocess seen from the caller: send a job, collect its outcome, never hang.

A job ends in one of four ways (the statuses of :mod:`hyperplan.status`): SUCCESS (the worker said ``done``),
TIMEOUT (still running at the job's wall limit: the worker is killed),
CRASHED (the worker died, or reported a bug), MEMOUT (the worker ran out of
its memory limit). Records that arrived before the end are kept either way.
After anything but SUCCESS the process is gone and the next job starts a
fresh one.
"""

from __future__ import annotations

import collections
import json
import os
import selectors
import signal
import subprocess
import sys
import threading
import time
from ..errors import UserError
from ..job import PlanningJob
from ..records import RunRecord
from ..status import Status
from .base import Outcome

STARTUP_LIMIT = 120.0  # seconds for imports and loading a job's problems
_EOF = {"type": "eof"}
_MEMOUT_MARKERS = ("MemoryError", "std::bad_alloc", "out of memory", "Cannot allocate memory")


class WorkerProcess:
    """A persistent ``python -m hyperplan.worker`` that runs jobs one at a time."""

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

    # -- process lifetime --------------------------------------------------
    def _start(self) -> None:
        cmd = self._command or [sys.executable, "-m", "hyperplan.worker", "--engine", self.engine]
        if self.memory_limit_mb and not self._command:
            cmd += ["--memory-limit", str(self.memory_limit_mb)]
        env = dict(os.environ, **(self._env or {}))
        env.setdefault("PYTHONUNBUFFERED", "1")
        self._proc = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                      stderr=subprocess.PIPE, env=env, start_new_session=True)
        self._buffer = b""
        self._stderr_tail.clear()
        threading.Thread(target=self._drain_stderr, args=(self._proc,), daemon=True).start()
        msg = self._read_message(time.monotonic() + STARTUP_LIMIT)
        if isinstance(msg, dict) and msg.get("type") == "error" and msg.get("kind") == "user":
            self.kill()
            raise UserError(msg["message"])
        if msg is None or msg is _EOF or msg.get("type") != "ready":
            tail = self.stderr_tail()
            self.kill()
            raise RuntimeError(f"worker {self.name} did not start: {tail or msg}")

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
    def run(self, job: PlanningJob, *, grace: float = 5.0) -> Outcome:
        started = time.monotonic()
        if not self.alive():
            if self._proc is not None:
                self.kill()
            if self.jobs_run:
                self.restarts += 1
            self._start()
        records: list[RunRecord] = []
        timings: dict[str, float] = {}
        self.jobs_run += 1
        label = f"{self.name}:{self.pid}"

        def end(status: Status, message: str = "") -> Outcome:
            return Outcome(status, records, message, time.monotonic() - started, label, timings)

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
        time.sleep(0.05)  # let the stderr thread catch the last lines
        tail = self.stderr_tail()
        self.kill()
        if any(marker in tail for marker in _MEMOUT_MARKERS):
            return end(Status.MEMOUT, f"{what} (out of memory): {tail}")
        sig = f" by signal {-code}" if code is not None and code < 0 else f" with exit code {code}"
        return end(Status.CRASHED, f"{what}{sig}: {tail}" if tail else f"{what}{sig}")
