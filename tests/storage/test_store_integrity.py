"""A damaged store is refused when opened, never taken for a new run; --force-new starts over."""

import os
import signal
import subprocess
import sys

import pytest

from hyperplan.errors import UserError
from hyperplan.storage.store import open_store, open_study
from tests.faults import cli, one_error_line, tiny_config

CONFIG = {"loss": "L_q", "problems": ["p"]}
KEYS = ["loss", "problems"]

WRITER = r"""
import os, signal, sys
from hyperplan.storage.store import open_study
store = open_study(sys.argv[1], {"loss": "L_q", "problems": ["p"]}, ["loss", "problems"])
for i in range(20):
    store.log_ask(f"j{i}", {"planner": "RRT"}, 1.0)
    store.log_result(f"j{i}", "SUCCESS", 0.5)
os.kill(os.getpid(), signal.SIGKILL)   # no checkpoint: everything is still in the -wal file
"""


def test_empty_store_is_refused_and_force_new_starts_over(tmp_path):
    config = tiny_config(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "hyperplan.sqlite").write_bytes(b"")
    proc = cli("optimize", config, "--no-baseline")
    assert proc.returncode == 2
    line = one_error_line(proc.stderr)
    assert str(out / "hyperplan.sqlite") in line and "empty (0 bytes)" in line and "--force-new" in line
    assert (out / "hyperplan.sqlite").stat().st_size == 0   # nothing written over it
    with pytest.raises(UserError, match="empty"):
        open_store(out)
    s = open_study(out, CONFIG, KEYS, force_new=True)
    assert s.events() == []
    s.close()
    assert [p.name for p in out.iterdir() if ".replaced-" in p.name]  # the empty file was moved aside


def test_store_whose_wal_was_lost_is_refused(tmp_path):
    proc = subprocess.run([sys.executable, "-c", WRITER, str(tmp_path)], capture_output=True, text=True)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    wal = tmp_path / "hyperplan.sqlite-wal"
    assert wal.stat().st_size > 0
    os.unlink(wal)
    with pytest.raises(UserError, match=r"hyperplan.sqlite: the results store has a run header but no session: "
                                         r"the run's writes were lost \(was its -wal file deleted"):
        open_study(tmp_path, CONFIG, KEYS)
    with open_store(tmp_path) as reader:   # a reader (report) sees what is left: nothing
        assert reader.results() == []


#: a writer killed while creating its store: right after the file is renamed into place (before any
#: connection switched it to WAL mode), or with its connection open and the first session not committed
KILLED_CREATING = r"""
import os, signal, sqlite3, sys
from pathlib import Path
from hyperplan.storage import store
real_connect = store._connect
def killed_at_connect(p, readonly):
    if sys.argv[2] == "before-connect":
        os.kill(os.getpid(), signal.SIGKILL)
    conn = real_connect(p, readonly)
    conn.execute("SELECT * FROM meta").fetchall()       # the -wal file exists from here on
    real_execute = conn.execute
    class Dying:
        def __getattr__(self, name):
            return getattr(conn, name)
        def execute(self, sql, *args):
            if sql.startswith("INSERT INTO sessions"):
                os.kill(os.getpid(), signal.SIGKILL)
            return real_execute(sql, *args)
    return Dying()
store._connect = killed_at_connect
store.open_study(sys.argv[1], {"loss": "L_q", "problems": ["p"]}, ["loss", "problems"])
"""


@pytest.mark.parametrize("moment", ["before-connect", "before-session"])
def test_a_run_killed_while_creating_its_store_resumes(tmp_path, moment):
    proc = subprocess.run([sys.executable, "-c", KILLED_CREATING, str(tmp_path), moment], capture_output=True,
                          text=True)
    assert proc.returncode == -signal.SIGKILL, proc.stderr
    db = tmp_path / "hyperplan.sqlite"
    assert db.is_file() and (tmp_path / "hyperplan.sqlite-wal").exists() == (moment == "before-session")
    with open_study(tmp_path, CONFIG, KEYS) as s:    # nothing was lost, so nothing is refused
        s.log_ask("j0", {"planner": "RRT"}, 1.0)
        s.log_result("j0", "SUCCESS", 0.5)
    with open_study(tmp_path, CONFIG, KEYS) as s:
        assert [r["loss"] for r in s.results()] == [0.5]


def test_store_with_a_damaged_page_is_refused(tmp_path):
    s = open_study(tmp_path, CONFIG, KEYS)
    for i in range(300):
        s.log_ask(f"j{i}", {"planner": "RRT", "pad": "x" * 200}, 1.0)
        s.log_result(f"j{i}", "SUCCESS", 0.5, {"p": 0.5}, {"p": ["y" * 300]})
    s.close()   # the last connection checkpoints the WAL into the file
    db = tmp_path / "hyperplan.sqlite"
    data = bytearray(db.read_bytes())
    page = 4096
    assert len(data) > 20 * page
    # scribble over the middle of a few pages (not the header page)
    for k in (5, 9, 13):
        data[k * page + 100:k * page + 900] = os.urandom(800)
    db.write_bytes(bytes(data))
    with pytest.raises(UserError, match=r"hyperplan.sqlite: the results store is damaged"):
        open_study(tmp_path, CONFIG, KEYS)
    with pytest.raises(UserError, match="damaged"):
        open_store(tmp_path)
    s = open_study(tmp_path, CONFIG, KEYS, force_new=True)
    assert s.integrity_check() == "ok" and s.events() == []
    s.close()
