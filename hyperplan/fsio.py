"""File-system faults as one-line errors: check a directory before a run writes into it.

A run, an evaluation or a report checks its output directory up front with
:func:`writable_dir` (it creates the directory and writes, syncs and removes
a probe file), so a path that cannot be used (under ``/proc``, on a
read-only file system, an existing file, no permission) is a
:class:`~hyperplan.errors.UserError` naming the path before anything is
computed: exit status 2.

A write that fails later, mid-run (the disk fills up, an I/O error), is a
:class:`StorageError`: the CLI prints it as one line naming the path and
exits with :data:`EXIT_STORAGE`. Every result committed before it stays in
the store (each is its own SQLite transaction), so the same command resumes
once the cause is fixed.

A file that others read whole (a run's ``run.yaml``, a cache entry, a
grid's rows) is written with :func:`atomic_write_text` or
:func:`atomic_write_bytes`.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

from .errors import UserError

#: exit status of a write that failed mid-run (disk full, I/O error)
EXIT_STORAGE = 4


class StorageError(Exception):
    """A write to ``path`` failed after the run started (not the user's input)."""

    def __init__(self, path: str | os.PathLike, what: str):
        self.path = str(path)
        super().__init__(f"{self.path}: {what}")


def _reason(exc: OSError) -> str:
    return exc.strerror or str(exc)


def writable_dir(path: str | os.PathLike, what: str = "output directory", *,
                 file: str | None = None, field: str | None = None) -> Path:
    """``path`` created if needed and proven writable, or a UserError naming it.

    ``file``/``field`` name where the path came from (a config file and its
    field); without them the message names the path itself.
    """
    p = Path(path)

    def fail(problem: str) -> UserError:
        if file:
            return UserError(f"{what} {p}: {problem}", file=file, field=field)
        return UserError(f"{what}: {problem}", file=str(p))
    try:
        p.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        try:
            os.stat(p)
        except OSError as exc:  # a symlink loop, or a link to nothing: what is in the way is the link
            raise fail(f"cannot create the directory: a symbolic link that leads nowhere ({_reason(exc)})") from None
        raise fail("cannot create the directory: a file is in the way") from None
    except OSError as exc:
        raise fail(f"cannot create the directory: {_reason(exc)}") from None
    if not p.is_dir():
        raise fail("not a directory")
    probe = p / f".hyperplan-write-test-{os.getpid()}"
    try:
        fd = os.open(probe, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        try:
            os.write(fd, b"x")
            os.fsync(fd)
        finally:
            os.close(fd)
        os.unlink(probe)
    except OSError as exc:
        try:
            probe.unlink()
        except OSError:
            pass
        raise fail(f"cannot write into it: {_reason(exc)}") from None
    return p


def _temp_beside(path: Path) -> Path:
    # the same directory, so os.replace is a rename within one file system; the
    # dot keeps it out of listings, the pid apart from another process's
    return path.with_name(f".{path.name}.tmp-{os.getpid()}")


def atomic_write_text(path: str | os.PathLike, text: str, *,
                      encoding: str | None = None, newline: str | None = None) -> None:
    """Write ``text`` to ``path`` through a temporary file renamed over it.

    Why: a reader, or the next run after this one is killed, finds the old
    file or the whole new one, never half of it; a write that fails raises
    and leaves ``path`` as it was. ``encoding`` and ``newline`` are
    :func:`open`'s: by default the locale's encoding, which is what
    :meth:`~pathlib.Path.read_text` reads back. There is no fsync: that is
    for a machine that loses power, not a process that dies.
    """
    p = Path(path)
    tmp = _temp_beside(p)
    with _cleaned_up(tmp, p):
        tmp.write_text(text, encoding=encoding, newline=newline)
        os.replace(tmp, p)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` as :func:`atomic_write_text` writes text."""
    p = Path(path)
    tmp = _temp_beside(p)
    with _cleaned_up(tmp, p):
        tmp.write_bytes(data)
        os.replace(tmp, p)


@contextlib.contextmanager
def _cleaned_up(tmp: Path, target: Path):
    """On a failed write: no temporary file left, and the error names ``target``.

    Why the name: a full disk fails at ``close``, whose OSError names no file.
    """
    try:
        yield
    except OSError as exc:
        try:
            tmp.unlink()
        except OSError:
            pass
        raise OSError(exc.errno, _reason(exc), str(target)) from None


def describe_os_error(exc: OSError) -> str:
    """``<path>: <what failed>`` for an OSError that escaped (the CLI's last resort)."""
    paths = [x for x in (exc.filename, exc.filename2) if x]
    reason = _reason(exc)
    return f"{' -> '.join(map(str, paths))}: {reason}" if paths else reason
