"""Workers die with their parent: a pipe whose only writer is the parent.

A worker runs in a session of its own (so a Ctrl-C in the terminal reaches
the parent only, which then shuts the workers down in order). The price is
that killing the parent (``kill -9``, a crash, an out-of-memory kill) does
not reach the workers: they would plan on until their job ends, and compete
for the CPU with a resumed run.

So the parent makes a pipe per worker and keeps its write end (never
inherited: it is close-on-exec and the worker is started with
``close_fds``); the worker gets the read end and a thread that blocks on it.
Nothing is ever written: the read returns end-of-file exactly when the last
write end closes, which the kernel does when the parent dies, however it
dies. The thread then kills the worker's process group at once.

Why not ``prctl(PR_SET_PDEATHSIG)``: on Linux it fires when the *thread*
that started the child exits, not the process, and workers are started from
executor threads (local pool threads, Dask worker threads) whose lifetime is
not the parent's.
"""

from __future__ import annotations

import os
import signal
import threading

ENV = "HYPERPLAN_LIFELINE_FD"


class Lifeline:
    """The parent's side: ``child_fd`` goes to the worker (``pass_fds``), :meth:`close` after use."""

    def __init__(self):
        self.child_fd, self._parent_fd = os.pipe()

    def env(self) -> dict[str, str]:
        return {ENV: str(self.child_fd)}

    def started(self) -> None:
        """The worker has its copy of the read end: drop ours."""
        if self.child_fd >= 0:
            os.close(self.child_fd)
            self.child_fd = -1

    def close(self) -> None:
        """Cut the line (the worker then exits by itself if it is still running)."""
        self.started()
        if self._parent_fd >= 0:
            os.close(self._parent_fd)
            self._parent_fd = -1


def watch_parent() -> bool:
    """In a worker: exit as soon as the parent's end of the lifeline closes. False without a lifeline."""
    value = os.environ.pop(ENV, None)
    if value is None:
        return False
    fd = int(value)

    def wait_for_eof() -> None:
        while True:
            try:
                if not os.read(fd, 1):
                    break
            except InterruptedError:
                continue
            except OSError:
                break
        if os.getpgrp() == os.getpid():
            os.killpg(os.getpid(), signal.SIGKILL)  # this worker and anything it started
        os._exit(70)

    threading.Thread(target=wait_for_eof, name="hyperplan-lifeline", daemon=True).start()
    return True
