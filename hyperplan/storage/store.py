"""The results store: one SQLite file per run (``<output_dir>/hyperplan.sqlite``).

What it keeps:

* a **study header**: the run config (JSON) as first stored, and a fingerprint
  of the parts of it that must match to resume (:func:`open_study`);
* an **event log** for deterministic optimizer replay: every ask
  (:meth:`Store.log_ask`) and every result (:meth:`Store.log_result`) gets the
  next number of one global sequence. Replaying :meth:`Store.events` in order
  into a freshly seeded optimizer reproduces its state; :meth:`Store.pending`
  lists the asked jobs that have no result yet (to re-run on resume);
* the **evaluations**: configuration, budget, status (``SUCCESS``,
  ``CRASHED``, ``TIMEOUT``, ``MEMOUT``), loss (NULL unless ``SUCCESS``),
  per-problem losses, run records, wall time, worker, timings.

Durability: WAL journal, ``synchronous=FULL``, and every write is its own
committed transaction (``BEGIN IMMEDIATE`` ... ``COMMIT``), so when a method
returns, the write is on disk; a ``kill -9`` at any moment loses nothing that
had returned. A result is stored at most once per job id: a duplicate delivery
(e.g. a rescheduled distributed task finishing twice) is ignored and
:meth:`Store.log_result` returns ``False``.

Concurrency: one writer process (the optimizer) and any number of readers
(:func:`open_store` with ``readonly=True``, e.g. a report while a run goes on).
Readers see every committed write and never block the writer. Within a
process a :class:`Store` may be shared between threads (calls are serialised
by a lock).

Conventions the rest of the code relies on:

* job ids are strings chosen by the optimizer, unique within the study;
* ``loss`` is ``None`` in :meth:`Store.results` for non-SUCCESS evaluations and
  ``float('inf')`` in :meth:`Store.events` (what the optimizer is told);
* configurations are JSON objects (numpy scalars are converted).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import sqlite3
import sys
import threading
import time
from numbers import Integral, Real
from pathlib import Path
from typing import Any, Mapping, Sequence

from hyperplan.errors import UserError
from hyperplan.fsio import StorageError
from hyperplan.optimizers.incumbent import incumbent_of_rows
from hyperplan.planning.records import RunRecord
from hyperplan.planning.statuses import Status
from hyperplan.storage.fingerprint import diff_configs, fingerprint_of, lookup
from hyperplan.storage.integrity import READER_HINT, check_empty_file, check_existing, wal_lost
from hyperplan.storage.lock import RunLock, lock_path

DB_NAME = "hyperplan.sqlite"
SCHEMA_VERSION = 1
#: free bytes below which a failed write names the free space (SQLite's errors may not say "full")
LOW_DISK = 1 << 20

EVAL_STATUSES = tuple(s.value for s in Status)

_SCHEMA = f"""
CREATE TABLE IF NOT EXISTS meta (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS sessions (
    id        INTEGER PRIMARY KEY,
    opened_at REAL NOT NULL,
    pid       INTEGER NOT NULL,
    config    TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS events (
    seq    INTEGER PRIMARY KEY AUTOINCREMENT,
    kind   TEXT NOT NULL CHECK (kind IN ('ask', 'tell')),
    job_id TEXT NOT NULL,
    at     REAL NOT NULL,
    UNIQUE (kind, job_id)
);
CREATE TABLE IF NOT EXISTS jobs (
    job_id    TEXT PRIMARY KEY,
    seq       INTEGER NOT NULL UNIQUE REFERENCES events(seq),
    config    TEXT NOT NULL,
    budget    REAL NOT NULL,
    iteration INTEGER,
    bracket   INTEGER,
    rung      INTEGER
);
CREATE TABLE IF NOT EXISTS results (
    job_id      TEXT PRIMARY KEY REFERENCES jobs(job_id),
    seq         INTEGER NOT NULL UNIQUE REFERENCES events(seq),
    status      TEXT NOT NULL CHECK (status IN ({", ".join(repr(s) for s in EVAL_STATUSES)})),
    loss        REAL,
    per_problem TEXT,
    records     TEXT,
    wall_time   REAL,
    worker      TEXT,
    timings     TEXT,
    CHECK ((status = 'SUCCESS') = (loss IS NOT NULL))
);
"""

# ----------------------------------------------------------------------------- helpers
def db_path(path: str | os.PathLike) -> Path:
    """The database file for ``path``: ``path`` itself if it is an existing file
    or ends in ``.sqlite``/``.sqlite3``/``.db``; else ``path/hyperplan.sqlite``
    (``path`` is the output directory)."""
    p = Path(path)
    if p.is_file() or (not p.is_dir() and p.suffix.lower() in (".sqlite", ".sqlite3", ".db")):
        return p
    return p / DB_NAME


def _json_default(obj: Any) -> Any:
    if isinstance(obj, RunRecord):
        return obj.to_dict()
    if hasattr(obj, "tolist") and callable(obj.tolist):   # numpy scalars and arrays
        return obj.tolist()
    if isinstance(obj, (set, frozenset)):
        return sorted(obj)
    if isinstance(obj, os.PathLike):
        return os.fspath(obj)
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def _dumps(obj: Any, **kw: Any) -> str:
    return json.dumps(obj, default=_json_default, **kw)


def _normalise(obj: Any) -> Any:
    """``obj`` as it reads back from JSON (tuples -> lists, numpy -> Python)."""
    return json.loads(_dumps(obj))


def _connect(path: Path, readonly: bool) -> sqlite3.Connection:
    if readonly:
        uri = "file:" + str(path.resolve()).replace("?", "%3f").replace("#", "%23") + "?mode=ro"
        if _read_only_fs(path):
            uri += "&immutable=1"  # nobody can write there, and WAL readers could not make their -shm file
        conn = sqlite3.connect(uri, uri=True, isolation_level=None, check_same_thread=False,
                               timeout=30.0)
        conn.execute("PRAGMA query_only = ON")
    else:
        conn = sqlite3.connect(str(path), isolation_level=None, check_same_thread=False,
                               timeout=30.0)
        mode = conn.execute("PRAGMA journal_mode = WAL").fetchone()[0]
        if mode.lower() != "wal":
            conn.close()
            raise UserError(f"cannot use WAL journaling here (got {mode!r}); "
                            "use an output directory on a local file system", file=str(path))
        conn.execute("PRAGMA synchronous = FULL")
    conn.execute("PRAGMA foreign_keys = ON")
    conn.execute("PRAGMA busy_timeout = 30000")
    return conn


def _read_only_fs(path: Path) -> bool:
    try:
        return bool(os.statvfs(path.parent).f_flag & os.ST_RDONLY)
    except OSError:
        return False


def _check_job_id(job_id: Any) -> str:
    if not isinstance(job_id, str) or not job_id:
        raise TypeError(f"job_id must be a non-empty string, got {job_id!r}")
    return job_id


def _opt_int(value: Any, name: str) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise TypeError(f"{name} must be an integer or None, got {value!r}")
    return int(value)


def _opt_float(value: Any, name: str) -> float | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, Real):
        raise TypeError(f"{name} must be a number or None, got {value!r}")
    return float(value)


def _loads(text: str | None) -> Any:
    return None if text is None else json.loads(text)


# ----------------------------------------------------------------------------- opening
def open_study(path: str | os.PathLike, config: Mapping[str, Any],
               fingerprint_keys: Sequence[str] | None = None, *,
               config_file: str | None = None, force_new: bool = False,
               holder: str = "run") -> "Store":
    """Create the store at ``path`` (the output directory, or a file: see :func:`db_path`)
    for ``config``,
    or reopen it to resume.

    When the store exists, the values at ``fingerprint_keys`` (dotted paths,
    e.g. ``["loss", "space", "problems", "optimizer.seed"]``; None = the whole
    config) of the stored config and of ``config`` must be equal; otherwise a
    :class:`UserError` (naming ``config_file``) lists the differences. Keys
    outside the fingerprint (e.g. the number of workers) may change; the stored
    config stays the one of the first session, every session's config is kept
    in the ``sessions`` table.

    ``force_new`` moves an existing store aside (to
    ``hyperplan.sqlite.replaced-<timestamp>``, with its -wal/-shm files) and
    starts a new one.

    The returned store holds the directory's :class:`~hyperplan.storage.lock.RunLock`
    (``holder`` names the command in it) until it is closed: a second writer
    gets a :class:`UserError` naming the first one's pid and host. An existing
    store is checked first (:mod:`hyperplan.storage.integrity`): an empty,
    damaged or header-less file is refused, never taken for a new run.
    """
    if not isinstance(config, Mapping):
        raise TypeError("config must be a mapping")
    p = db_path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    lock = RunLock(lock_path(p), what=holder).acquire()  # held until Store.close()
    try:
        conn = _open_checked(p, config, fingerprint_keys, config_file, force_new)
    except BaseException:
        lock.release()
        raise
    if lock.stale:
        print(f"note: {p.parent}: took over the lock of a run that ended without releasing it "
              f"({lock.stale})", file=sys.stderr)
    return Store(p, conn, readonly=False, lock=lock)


def _open_checked(p: Path, config, fingerprint_keys, config_file, force_new) -> sqlite3.Connection:
    if force_new and p.exists():
        stamp = time.strftime("%Y%m%d-%H%M%S")
        target = p.with_name(f"{p.name}.replaced-{stamp}")
        n = 1
        while target.exists():
            n += 1
            target = p.with_name(f"{p.name}.replaced-{stamp}-{n}")
        for suffix in ("", "-wal", "-shm"):
            src = Path(str(p) + suffix)
            if src.exists():
                os.replace(src, str(target) + suffix)

    keys = None if fingerprint_keys is None else [str(k) for k in fingerprint_keys]
    now_cfg = _normalise(config)
    fp = fingerprint_of(now_cfg, keys)
    check_empty_file(p)
    fresh = not p.exists()
    lost_wal = not fresh and wal_lost(p)   # before our own connection makes a -wal file
    if fresh:
        _create_empty(p, [("schema_version", str(SCHEMA_VERSION)), ("created_at", repr(time.time())),
                          ("config", _dumps(now_cfg)), ("fingerprint_keys", _dumps(keys)), ("fingerprint", fp)])
    try:
        conn = _connect(p, readonly=False)
    except sqlite3.OperationalError as err:  # the directory proved writable: a full disk, an I/O error
        raise _storage_error(p, "open", err) from None
    except sqlite3.DatabaseError as err:
        raise UserError(f"cannot open the results store: {err}", file=str(p)) from None
    try:
        if not fresh:
            check_existing(conn, p, resuming=True, wal_was_lost=lost_wal)
        conn.execute("BEGIN IMMEDIATE")
        # executescript() would COMMIT first: run the statements one by one in this transaction
        for stmt in _SCHEMA.split(";"):
            if stmt.strip():
                conn.execute(stmt)
        meta = dict(conn.execute("SELECT key, value FROM meta").fetchall())
        if int(meta.get("schema_version", "0")) != SCHEMA_VERSION:
            raise UserError(f"results store has schema version {meta.get('schema_version')}, "
                            f"this HyperPlan writes {SCHEMA_VERSION}; use a new output "
                            "directory or --force-new", file=str(p))
        stored_cfg = json.loads(meta["config"])
        # the key-by-key comparison decides (so 1 and 1.0 match); the
        # fingerprint hash is kept in the header for reference
        if keys is None:
            lines = diff_configs(stored_cfg, now_cfg)
        else:
            lines = [line for k in keys
                     for line in diff_configs(lookup(stored_cfg, k), lookup(now_cfg, k), k)]
        if lines:
            raise UserError(f"config differs from the stored run in {p.parent}: "
                            + "; ".join(lines)
                            + "; use a new output directory or --force-new",
                            file=config_file)
        conn.execute("INSERT INTO sessions (opened_at, pid, config) VALUES (?, ?, ?)",
                     (time.time(), os.getpid(), _dumps(now_cfg)))
        conn.execute("COMMIT")
    except sqlite3.OperationalError as err:  # disk full, I/O error: nothing of this session was committed
        _roll_back(conn)
        raise _storage_error(p, "write", err) from None
    except BaseException:
        _roll_back(conn)
        raise
    return conn


def _storage_error(p: Path, verb: str, err: sqlite3.Error) -> StorageError:
    """Exit 4 naming the store; SQLite says "disk I/O error" for a full disk too, so the free space is named."""
    try:
        free = shutil.disk_usage(p.parent).free
    except OSError:
        free = None
    full = f", {free // 1024} KB free on its disk" if free is not None and free < LOW_DISK else ""
    return StorageError(p, f"cannot {verb} the results store ({err}{full}); everything stored before is kept, "
                           "rerun the command to resume")


def _roll_back(conn: sqlite3.Connection) -> None:
    try:
        if conn.in_transaction:
            conn.execute("ROLLBACK")
    except sqlite3.Error:
        pass
    conn.close()


def _create_empty(p: Path, header: Sequence[tuple[str, str]]) -> None:
    """Create the file with its tables and run header under a temporary name and rename it
    into place, so a reader that finds the file always finds the tables and the header too.
    (The first session is committed later, through the WAL: a store with a header but no
    session either lost its WAL writes or was killed before that commit; :func:`wal_lost`
    tells them apart, see :mod:`hyperplan.storage.integrity`.)"""
    tmp = p.with_name(f".{p.name}.init-{os.getpid()}")
    conn = sqlite3.connect(str(tmp), isolation_level=None)
    try:
        conn.execute("BEGIN")
        for stmt in _SCHEMA.split(";"):
            if stmt.strip():
                conn.execute(stmt)
        conn.executemany("INSERT INTO meta (key, value) VALUES (?, ?)", header)
        conn.execute("COMMIT")
    finally:
        conn.close()
    os.replace(tmp, p)


def open_store(path: str | os.PathLike, *, readonly: bool = True) -> "Store":
    """Open an existing store without checking any config (for reports and exports).

    ``readonly=True`` (default) never writes and may run while the optimizer
    writes. A missing store is a :class:`UserError`.
    """
    p = db_path(path)
    if not p.is_file():
        raise UserError("no HyperPlan results store here", file=str(p))
    check_empty_file(p, READER_HINT)
    try:
        conn = _connect(p, readonly=readonly)
    except sqlite3.DatabaseError as err:
        raise UserError(f"not a HyperPlan results store ({err})", file=str(p)) from None
    try:
        check_existing(conn, p, hint=READER_HINT)
    except BaseException:
        conn.close()
        raise
    return Store(p, conn, readonly=readonly)


# ----------------------------------------------------------------------------- the store
class Store:
    """An open results store. Use :func:`open_study` or :func:`open_store`."""

    def __init__(self, path: Path, conn: sqlite3.Connection, readonly: bool, lock: RunLock | None = None):
        self.path = path
        self.readonly = readonly
        self._conn = conn
        self._lock = threading.RLock()
        self._run_lock = lock

    # -- lifetime ------------------------------------------------------------------
    def close(self) -> None:
        with self._lock:
            if self._conn is not None:
                self._conn.close()
                self._conn = None
            if self._run_lock is not None:
                self._run_lock.release()
                self._run_lock = None

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _db(self) -> sqlite3.Connection:
        if self._conn is None:
            raise ValueError("the store is closed")
        return self._conn

    def _write(self, fn):
        """Run ``fn(conn)`` in one immediate transaction; commit, or roll back on error."""
        if self.readonly:
            raise ValueError("the store is open read-only")
        with self._lock:
            conn = self._db()
            try:
                conn.execute("BEGIN IMMEDIATE")
                try:
                    out = fn(conn)
                except BaseException:
                    if conn.in_transaction:
                        conn.execute("ROLLBACK")
                    raise
                conn.execute("COMMIT")
            except sqlite3.OperationalError as err:
                # disk full, I/O error, read-only file: the transaction is rolled back, the
                # store keeps everything committed before
                if conn.in_transaction:
                    try:
                        conn.execute("ROLLBACK")
                    except sqlite3.Error:
                        pass
                raise _storage_error(self.path, "write", err) from None
            return out

    def _read(self, sql: str, args: Sequence[Any] = ()) -> list[dict[str, Any]]:
        with self._lock:
            conn = self._db()
            cur = conn.execute(sql, args)
            names = [d[0] for d in cur.description]
            return [dict(zip(names, row)) for row in cur.fetchall()]

    # -- header --------------------------------------------------------------------
    def _meta(self, key: str) -> str | None:
        rows = self._read("SELECT value FROM meta WHERE key = ?", (key,))
        return rows[0]["value"] if rows else None

    @property
    def config(self) -> dict[str, Any]:
        """The run config as stored by the first session."""
        return json.loads(self._meta("config"))

    @property
    def fingerprint(self) -> str:
        return self._meta("fingerprint")

    @property
    def fingerprint_keys(self) -> list[str] | None:
        return json.loads(self._meta("fingerprint_keys"))

    # -- event log -----------------------------------------------------------------
    def log_ask(self, job_id: str, config: Mapping[str, Any], budget: float,
                iteration: int | None = None, bracket: int | None = None,
                rung: int | None = None) -> bool:
        """Record that the optimizer asked for ``config`` at ``budget``.

        Returns True when logged; False when this job was already logged with
        the same config and budget (a replayed ask). The same job id with a
        different config or budget is a ValueError.
        """
        job_id = _check_job_id(job_id)
        if not isinstance(config, Mapping):
            raise TypeError("config must be a mapping")
        b = _opt_float(budget, "budget")
        if b is None or not math.isfinite(b) or b <= 0:
            raise ValueError(f"budget must be a finite number > 0, got {budget!r}")
        cfg = _dumps(config)
        row = (_opt_int(iteration, "iteration"), _opt_int(bracket, "bracket"),
               _opt_int(rung, "rung"))

        def tx(conn):
            old = conn.execute("SELECT config, budget FROM jobs WHERE job_id = ?",
                               (job_id,)).fetchone()
            if old is not None:
                if json.loads(old[0]) == json.loads(cfg) and old[1] == b:
                    return False
                raise ValueError(f"job {job_id!r} was already asked with another "
                                 "config or budget")
            seq = conn.execute("INSERT INTO events (kind, job_id, at) VALUES ('ask', ?, ?)",
                               (job_id, time.time())).lastrowid
            conn.execute("INSERT INTO jobs (job_id, seq, config, budget, iteration, bracket, rung)"
                         " VALUES (?, ?, ?, ?, ?, ?, ?)", (job_id, seq, cfg, b, *row))
            return True

        return self._write(tx)

    def log_result(self, job_id: str, status: str, loss: float | None,
                   per_problem_losses: Mapping[str, float] | None = None,
                   records: Any = None, wall_time: float | None = None,
                   worker: str | None = None, timings: Mapping[str, Any] | None = None) -> bool:
        """Store the result of an asked job; at most once per job id.

        ``status`` is one of SUCCESS, CRASHED, TIMEOUT, MEMOUT. A SUCCESS needs a
        finite ``loss``; other statuses take ``None`` or ``inf`` (stored NULL).
        ``records`` is typically ``{problem: [RunRecord, ...]}`` (RunRecords are
        stored as dicts). Returns True when stored, False for a duplicate
        delivery (the first result is kept). A job that was never asked is a
        ValueError.
        """
        job_id = _check_job_id(job_id)
        if status not in EVAL_STATUSES:
            raise ValueError(f"status must be one of {', '.join(EVAL_STATUSES)}, got {status!r}")
        value = _opt_float(loss, "loss")
        if status == Status.SUCCESS.value:
            if value is None or not math.isfinite(value):
                raise ValueError(f"a SUCCESS needs a finite loss, got {loss!r}")
        else:
            if value is not None and not (math.isinf(value) and value > 0):
                raise ValueError(f"a {status} evaluation has no loss (None or inf), got {loss!r}")
            value = None
        per = None
        if per_problem_losses is not None:
            per = _dumps({str(k): _opt_float(v, f"per_problem_losses[{k!r}]")
                          for k, v in per_problem_losses.items()})
        recs = None if records is None else _dumps(records)
        tim = None if timings is None else _dumps(timings)
        wall = _opt_float(wall_time, "wall_time")
        if worker is not None and not isinstance(worker, str):
            worker = str(worker)

        def tx(conn):
            if conn.execute("SELECT 1 FROM jobs WHERE job_id = ?", (job_id,)).fetchone() is None:
                raise ValueError(f"result for job {job_id!r}, which was never asked")
            if conn.execute("SELECT 1 FROM results WHERE job_id = ?", (job_id,)).fetchone():
                return False
            seq = conn.execute("INSERT INTO events (kind, job_id, at) VALUES ('tell', ?, ?)",
                               (job_id, time.time())).lastrowid
            conn.execute("INSERT INTO results (job_id, seq, status, loss, per_problem, records,"
                         " wall_time, worker, timings) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                         (job_id, seq, status, value, per, recs, wall, worker, tim))
            return True

        return self._write(tx)

    def events(self) -> list[tuple]:
        """The event log in sequence order: ``("ask", job_id)`` and
        ``("tell", job_id, loss, status)`` with loss ``inf`` when NULL."""
        rows = self._read("SELECT e.kind, e.job_id, r.loss, r.status FROM events e "
                          "LEFT JOIN results r ON r.seq = e.seq ORDER BY e.seq")
        out: list[tuple] = []
        for r in rows:
            if r["kind"] == "ask":
                out.append(("ask", r["job_id"]))
            else:
                loss = math.inf if r["loss"] is None else float(r["loss"])
                out.append(("tell", r["job_id"], loss, r["status"]))
        return out

    def pending(self) -> list[dict[str, Any]]:
        """Asked jobs without a result, in ask order: dicts with job_id, config,
        budget, iteration, bracket, rung, ask_seq."""
        rows = self._read("SELECT j.job_id, j.config, j.budget, j.iteration, j.bracket, j.rung,"
                          " j.seq AS ask_seq FROM jobs j LEFT JOIN results r"
                          " ON r.job_id = j.job_id WHERE r.job_id IS NULL ORDER BY j.seq")
        for r in rows:
            r["config"] = json.loads(r["config"])
        return rows

    # -- evaluations ---------------------------------------------------------------
    _RESULT_SQL = ("SELECT j.job_id, j.config, j.budget, j.iteration, j.bracket, j.rung,"
                   " r.status, r.loss, r.per_problem, {records} r.wall_time, r.worker,"
                   " r.timings, j.seq AS ask_seq, r.seq AS tell_seq"
                   " FROM results r JOIN jobs j ON j.job_id = r.job_id")

    def _results(self, where: str = "", args: Sequence[Any] = (), order: str = "r.seq",
                 include_records: bool = True, limit: str = "") -> list[dict[str, Any]]:
        sql = self._RESULT_SQL.format(records="r.records," if include_records else "")
        rows = self._read(f"{sql} {where} ORDER BY {order} {limit}", args)
        for r in rows:
            r["config"] = json.loads(r["config"])
            r["per_problem_losses"] = _loads(r.pop("per_problem"))
            r["timings"] = _loads(r["timings"])
            if include_records:
                r["records"] = _loads(r["records"])
        return rows

    def results(self, include_records: bool = True) -> list[dict[str, Any]]:
        """All finished evaluations in result order, as dicts: job_id, config,
        budget, iteration, bracket, rung, status, loss (None unless SUCCESS),
        per_problem_losses, records (JSON: RunRecords as dicts; omitted when
        ``include_records`` is False), wall_time, worker, timings, ask_seq, tell_seq."""
        return self._results(include_records=include_records)

    def result(self, job_id: str) -> dict[str, Any] | None:
        """The evaluation of one job, or None."""
        rows = self._results("WHERE r.job_id = ?", (job_id,))
        return rows[0] if rows else None

    def budgets(self) -> list[float]:
        """The distinct budgets asked so far, ascending."""
        return [r["budget"] for r in self._read("SELECT DISTINCT budget FROM jobs ORDER BY budget")]

    def best(self, budget: float | None = None) -> dict[str, Any] | None:
        """The best SUCCESS evaluation (lowest loss, earliest on ties) at the
        largest budget that has a SUCCESS, or at ``budget``; None if there is none.

        A run made with ``optimizer.confirm`` > 1 (without ``budget``): the
        incumbent's first evaluation, as the optimizer chose it
        (:func:`hyperplan.optimizers.incumbent.select_incumbent`), with its
        ``loss`` the mean over its evaluations at that budget and
        ``evaluations`` their count."""
        confirm = int(self.config.get("optimizer", {}).get("confirm", 1)) if budget is None else 1
        if confirm > 1:
            # choose on the light rows, then read the one chosen with its run records
            rows = self._results(include_records=False)
            pick = incumbent_of_rows(rows, confirm)
            if pick is None:
                return None
            job_id, mean, n = pick
            return {**self.result(job_id), "loss": mean, "evaluations": n}
        if budget is None:
            rows = self._read("SELECT MAX(j.budget) AS b FROM results r JOIN jobs j"
                              " ON j.job_id = r.job_id WHERE r.status = 'SUCCESS'")
            budget = rows[0]["b"]
            if budget is None:
                return None
        b = float(budget)
        rows = self._results("WHERE r.status = 'SUCCESS' AND abs(j.budget - ?) <= 1e-9 * max(1.0, ?)",
                             (b, abs(b)), order="r.loss, r.seq", limit="LIMIT 1")
        return rows[0] if rows else None

    def invalid_problems(self) -> list[tuple[str, str, str]]:
        """(job_id, problem, status) for every problem a stored job could not plan because its start or
        goal is in collision (records ``invalid_start``/``invalid_goal``): penalties, not measurements."""
        rows = self._read("SELECT job_id, records FROM results WHERE records LIKE '%invalid_start%'"
                          " OR records LIKE '%invalid_goal%' ORDER BY seq")
        out = []
        for r in rows:
            for rec in _loads(r["records"]) or []:
                if rec.get("status") in ("invalid_start", "invalid_goal"):
                    out.append((r["job_id"], rec.get("problem", "?"), rec["status"]))
        return out

    def event_times(self) -> dict[int, float]:
        """When each event was logged: sequence number -> Unix time."""
        return {r["seq"]: r["at"] for r in self._read("SELECT seq, at FROM events")}

    # -- checks --------------------------------------------------------------------
    def integrity_check(self) -> str:
        """SQLite's ``PRAGMA integrity_check`` (``"ok"`` when the file is sound)."""
        return self._read("PRAGMA integrity_check")[0]["integrity_check"]
