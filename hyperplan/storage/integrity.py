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
  file beside it was deleted or not copied along. A run killed in the moment
  between creating the file and committing its first session left no such
  loss, and resumes: its file is not yet in WAL mode, or its ``-wal`` file is
  still there (:func:`wal_lost` tells the two apart).

* a row whose stored JSON (a job's configuration, a result's records,
  per-problem losses or timings, a session's or the header's config) is not
  UTF-8 JSON of the right kind (:func:`check_rows`): every one is decoded
  once on open, so damage inside a row is named (table, column, job id)
  instead of surfacing later as a traceback, a silent resume, or a write
  failure that a rerun repeats.

The message says how to go on, in the words of the command that opened the
store: ``optimize``/``evaluate``/``benchmark`` (writers) have ``--force-new``,
which moves the damaged file aside (nothing is deleted) and starts over;
``status``, ``report`` and ``export`` (readers) say to run that.
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path

from ..errors import UserError

_HINT = "; --force-new moves it aside and starts a new run"
#: what a command that only reads a store (status, report, export) suggests instead
READER_HINT = ("; rerunning the optimize (or evaluate) command that made it with --force-new moves it aside "
               "and starts over")

#: JSON columns checked on open: table -> (row key column, [(column, JSON types allowed, nullable)])
_JSON_COLUMNS = {
    "meta": ("key", [("value", None, False)]),
    "sessions": ("id", [("config", (dict,), False)]),
    "jobs": ("job_id", [("config", (dict,), False)]),
    "results": ("job_id", [("per_problem", (dict,), True), ("records", (dict, list), True),
                           ("timings", (dict,), True)]),
}
#: meta rows that hold JSON (the others are plain text)
_JSON_META = ("config", "fingerprint_keys")


def check_empty_file(path: Path, hint: str = _HINT) -> None:
    """Refuse a store file of 0 bytes (before SQLite would take it for a new database)."""
    if path.is_file() and path.stat().st_size == 0:
        raise UserError("the results store is empty (0 bytes): it was truncated or its writes were lost, "
                        "so there is no run to resume" + hint, file=str(path))


def check_existing(conn: sqlite3.Connection, path: Path, *, resuming: bool = False, wal_was_lost: bool = True,
                   hint: str = _HINT) -> None:
    """Refuse a store whose pages are damaged or whose run header is missing; when ``resuming``
    (a writer reopening it), also one that has no session when ``wal_was_lost`` (:func:`wal_lost`, asked
    before the writer's connection made a new ``-wal`` file): its WAL writes were lost.
    ``hint`` ends each refusal (how the command that opened it goes on)."""
    try:
        rows = conn.execute("PRAGMA quick_check").fetchall()
    except sqlite3.OperationalError as err:   # not damage: the file cannot be read (permissions, I/O)
        raise UserError(f"cannot read the results store ({err})", file=str(path)) from None
    except sqlite3.DatabaseError as err:
        raise UserError(f"the results store is damaged ({err})" + hint, file=str(path)) from None
    problems = [r[0] for r in rows if r[0] != "ok"]
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise UserError(f"the results store is damaged: {problems[0]}{more}" + hint, file=str(path))
    try:
        has_meta = conn.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'meta'").fetchone()
        header = has_meta and conn.execute("SELECT 1 FROM meta WHERE key = 'config'").fetchone()
    except sqlite3.DatabaseError as err:
        raise UserError(f"the results store is damaged ({err})" + hint, file=str(path)) from None
    if not has_meta:
        raise UserError("not a HyperPlan results store (no meta table)" + hint, file=str(path))
    if not header:
        raise UserError("the results store has no run header: the run's writes were lost (was its -wal file "
                        "deleted, or the store copied without it?)" + hint, file=str(path))
    if resuming and wal_was_lost and not conn.execute("SELECT 1 FROM sessions LIMIT 1").fetchone():
        raise UserError("the results store has a run header but no session: the run's writes were lost "
                        "(was its -wal file deleted, or the store copied without it?)" + hint, file=str(path))
    check_rows(conn, path, hint)


def wal_lost(path: Path) -> bool:
    """Whether a store without a session lost its ``-wal`` file, rather than being killed before its
    first session committed: its header says WAL mode (bytes 18-19 of the file are 2 once a
    connection switched it) but no ``-wal`` file lies beside it. A run killed with its connection open
    leaves the ``-wal`` file, and a file renamed into place but never opened is not yet in WAL mode.
    Ask before opening a connection to the file: a writer's connection makes a new ``-wal`` file."""
    with open(path, "rb") as fh:
        header = fh.read(20)
    in_wal_mode = len(header) == 20 and header[18] == 2 and header[19] == 2
    return in_wal_mode and not Path(f"{path}-wal").exists()


def check_rows(conn: sqlite3.Connection, path: Path, hint: str = _HINT) -> None:
    """Refuse a store with a row whose JSON does not decode, naming table, column and row."""
    for table, (key, columns) in _JSON_COLUMNS.items():
        if not conn.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?", (table,)).fetchone():
            continue
        # as bytes: a damaged TEXT value must not fail inside sqlite3's own UTF-8 decoding
        cols = ", ".join(f"CAST({c} AS BLOB)" for c, _, _ in columns)
        where = f" WHERE {key} IN ({', '.join('?' * len(_JSON_META))})" if table == "meta" else ""
        args = _JSON_META if table == "meta" else ()
        for row in conn.execute(f"SELECT CAST({key} AS BLOB), {cols} FROM {table}{where}", args):
            name = _row_name(row[0])
            for (column, kinds, nullable), raw in zip(columns, row[1:]):
                problem = _json_problem(raw, kinds, nullable)
                if problem:
                    raise UserError(f"the results store is damaged: table {table}, row {name}, column {column}: "
                                    f"{problem}" + hint, file=str(path))


def _row_name(raw) -> str:
    if isinstance(raw, bytes):
        try:
            return repr(raw.decode("utf-8"))
        except UnicodeDecodeError:
            return repr(raw)
    return repr(raw)


def _json_problem(raw: bytes | None, kinds: tuple | None, nullable: bool) -> str | None:
    """Why ``raw`` is not the stored JSON it should be, or None when it is."""
    if raw is None:
        return None if nullable else "missing"
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        return f"not UTF-8 text (byte {exc.start})"
    try:
        value = json.loads(text)
    except ValueError as exc:
        return f"not JSON ({exc})"
    if kinds is not None and not (isinstance(value, kinds) or (nullable and value is None)):
        return f"expected a JSON {' or '.join('object' if k is dict else 'array' for k in kinds)}"
    return None
