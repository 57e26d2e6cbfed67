"""Is an existing results store sound enough to resume? Checked every time one is opened.

A store that exists but is damaged must never be taken for a new run (that
would silently start over and, at the next ``--force-new``, lose the old
results). :func:`check_existing` refuses, with one line naming the file:

* a file of 0 bytes (truncated, or never written: there is nothing to resume);
* a file SQLite cannot read, or whose pages fail ``PRAGMA quick_check``;
* a file with the store's tables but no run header, or (for a writer
  reopening it) a header but no session: the header is written with the
  file, the first session is the first thing committed through the WAL, so
  their absence means the writes were lost, typically because the ``-wal``
  file beside it was deleted or not copied along. (A run killed in the
  moment between creating the file and committing its first session looks
  the same; ``--force-new`` loses nothing then.)

The message says how to go on: ``--force-new`` moves the damaged file aside
(nothing is deleted) and starts over.
"""

from __future__ import annotations

import sqlite3
from pathlib import Path

from .errors import UserError

_HINT = "; --force-new moves it aside and starts a new run"


def check_empty_file(path: Path) -> None:
    """Refuse a store file of 0 bytes (before SQLite would take it for a new database)."""
    if path.is_file() and path.stat().st_size == 0:
        raise UserError("the results store is empty (0 bytes): it was truncated or its writes were lost, "
                        "so there is no run to resume" + _HINT, file=str(path))


def check_existing(conn: sqlite3.Connection, path: Path, *, resuming: bool = False) -> None:
    """Refuse a store whose pages are damaged or whose run header is missing; when ``resuming``
    (a writer reopening it), also one that has no session: its WAL writes were lost."""
    try:
        rows = conn.execute("PRAGMA quick_check").fetchall()
    except sqlite3.OperationalError as err:   # not damage: the file cannot be read (permissions, I/O)
        raise UserError(f"cannot read the results store ({err})", file=str(path)) from None
    except sqlite3.DatabaseError as err:
        raise UserError(f"the results store is damaged ({err})" + _HINT, file=str(path)) from None
    problems = [r[0] for r in rows if r[0] != "ok"]
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise UserError(f"the results store is damaged: {problems[0]}{more}" + _HINT, file=str(path))
    try:
        has_meta = conn.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'").fetchone()
        header = has_meta and conn.execute("SELECT 1 FROM meta WHERE key = 'config'").fetchone()
    except sqlite3.DatabaseError as err:
        raise UserError(f"the results store is damaged ({err})" + _HINT, file=str(path)) from None
    if not has_meta:
        raise UserError("not a HyperPlan results store (no meta table)" + _HINT, file=str(path))
    if not header:
        raise UserError("the results store has no run header: the run's writes were lost (was its -wal file "
                        "deleted, or the store copied without it?)" + _HINT, file=str(path))
    if resuming and not conn.execute("SELECT 1 FROM sessions LIMIT 1").fetchone():
        raise UserError("the results store has a run header but no session: the run's writes were lost "
                        "(was its -wal file deleted, or the store copied without it?)" + _HINT, file=str(path))
