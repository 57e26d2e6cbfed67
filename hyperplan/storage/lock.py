"""An exclusive lock on a run's output directory, held for the run's lifetime.

``hyperplan optimize`` and ``hyperplan evaluate`` write one results store
each; two processes writing the same store interleave their events and
leave a run that can never be resumed. :class:`RunLock` prevents that.

Contract:

* the lock is a file next to the store (``hyperplan.sqlite.lock``), locked with ``flock`` (the
  kernel releases it when the holding process dies, however it dies), and
  holding ``pid host started-at command`` of the holder;
* :meth:`RunLock.acquire` either gets the lock or raises a
  :class:`~hyperplan.errors.UserError` naming the holder's pid and host;
* a lock file left by a process that is gone (killed with ``kill -9``, a
  crashed machine) is not held by anyone: it is taken over, and
  :attr:`RunLock.stale` describes the previous holder so the caller can say so;
* the lock file stays in place after :meth:`release` (removing it would let
  a third process lock a file that a second one already opened).

``flock`` works on local file systems; on NFS it may be emulated or absent,
which is why an output directory on a local disk is recommended.
"""

from __future__ import annotations

import errno
import fcntl
import os
import socket
import sys
import time
from pathlib import Path

from ..errors import UserError

LOCK_SUFFIX = ".lock"


def lock_path(store_file: str | os.PathLike) -> Path:
    """The lock file of a store file: ``hyperplan.sqlite`` -> ``hyperplan.sqlite.lock``."""
    p = Path(store_file)
    return p.with_name(p.name + LOCK_SUFFIX)


class RunLock:
    """``with RunLock(path, what="optimize"):`` an exclusive hold on the lock file ``path``."""

    def __init__(self, path: str | os.PathLike, what: str = "run"):
        self.path = Path(path)
        self.what = what
        self.stale: str | None = None
        self._fd: int | None = None

    def acquire(self) -> "RunLock":
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as exc:
            raise UserError(f"cannot create the run lock: {exc.strerror}", file=str(self.path)) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _read(fd)
            os.close(fd)
            if exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                raise UserError(f"another hyperplan is using this directory ({describe(holder)}); "
                                "wait for it to finish, stop it, or use another output directory",
                                file=str(self.path.parent)) from None
            raise UserError(f"cannot lock: {exc.strerror}", file=str(self.path)) from None
        previous = _read(fd)
        if previous.get("pid"):
            self.stale = describe(previous)
        text = (f"pid {os.getpid()}\nhost {socket.gethostname()}\nstarted {time.time():.3f}\n"
                f"command {self.what} {' '.join(sys.argv[1:])}\n")
        os.ftruncate(fd, 0)
        os.pwrite(fd, text.encode(), 0)
        os.fsync(fd)
        self._fd = fd
        return self

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            os.ftruncate(self._fd, 0)  # an empty lock file: nobody held it last
        except OSError:
            pass
        os.close(self._fd)  # closing the descriptor releases the flock
        self._fd = None

    @property
    def held(self) -> bool:
        return self._fd is not None

    def __enter__(self) -> "RunLock":
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()


def _read(fd: int) -> dict[str, str]:
    try:
        text = os.pread(fd, 4096, 0).decode(errors="replace")
    except OSError:
        return {}
    out = {}
    for line in text.splitlines():
        key, _, value = line.partition(" ")
        out[key] = value.strip()
    return out


def describe(holder: dict[str, str]) -> str:
    """``pid 123 on host node1, optimize cfg.yaml, since 2026-12-15 01:02:03``."""
    if not holder.get("pid"):
        return "holder unknown"
    bits = [f"pid {holder['pid']} on host {holder.get('host', '?')}"]
    if holder.get("command"):
        bits.append(holder["command"])
    try:
        bits.append("since " + time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(float(holder["started"]))))
    except (KeyError, ValueError):
        pass
    return ", ".join(bits)
