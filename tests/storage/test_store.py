import math
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hyperplan.errors import UserError
from hyperplan.planning.records import RunRecord
from hyperplan.storage.store import DB_NAME, open_store, open_study

REPO = Path(__file__).resolve().parents[2]

CONFIG = {
    "loss": {"name": "L_q", "q": 0.7},
    "problems": ["p1", "p2"],
    "space": {"planners": ["RRT", "PRM"]},
    "executor": {"workers": 2},
}
KEYS = ["loss", "problems", "space"]


def rec(problem="p1", run=0, time_=0.25):
    return RunRecord(problem, run, "exact", time_, 2.0, 1.5, 1.0, 0.0, [[0.1, 2.0]], 42)


@pytest.fixture
def store(tmp_path):
    s = open_study(tmp_path, CONFIG, KEYS)
    yield s
    s.close()


def test_round_trip(tmp_path):
    s = open_study(tmp_path / "out", CONFIG, KEYS)
    assert s.path == tmp_path / "out" / DB_NAME
    assert s.log_ask("j0", {"planner": "RRT", "range": 2.5}, 1.0, iteration=0, bracket=2, rung=0)
    assert s.log_ask("j1", {"planner": "PRM", "max_nearest_neighbors": 7}, 1.0, 0, 2, 0)
    assert s.log_result("j1", "SUCCESS", 0.5, {"p1": 0.4, "p2": 0.6},
                        {"p1": [rec()], "p2": [rec("p2")]}, wall_time=3.5, worker="w1",
                        timings={"setup": 0.2})
    assert s.log_ask("j2", {"planner": "RRT", "range": 9.0}, 3.0, 0, 2, 1)
    s.close()

    s = open_study(tmp_path / "out", CONFIG, KEYS)      # resume: same fingerprint
    assert s.config == CONFIG
    assert s.events() == [("ask", "j0"), ("ask", "j1"), ("tell", "j1", 0.5, "SUCCESS"),
                          ("ask", "j2")]
    assert [p["job_id"] for p in s.pending()] == ["j0", "j2"]
    assert s.pending()[1] == {"job_id": "j2", "config": {"planner": "RRT", "range": 9.0},
                              "budget": 3.0, "iteration": 0, "bracket": 2, "rung": 1, "ask_seq": 4}
    (r,) = s.results()
    assert r["job_id"] == "j1" and r["status"] == "SUCCESS" and r["loss"] == 0.5
    assert r["config"] == {"planner": "PRM", "max_nearest_neighbors": 7}
    assert (r["budget"], r["iteration"], r["bracket"], r["rung"]) == (1.0, 0, 2, 0)
    assert r["per_problem_losses"] == {"p1": 0.4, "p2": 0.6}
    assert r["wall_time"] == 3.5 and r["worker"] == "w1" and r["timings"] == {"setup": 0.2}
    assert (r["ask_seq"], r["tell_seq"]) == (2, 3)
    assert RunRecord.from_dict(r["records"]["p2"][0]) == rec("p2")
    assert "records" not in s.results(include_records=False)[0]
    assert s.result("j1") == r and s.result("j0") is None
    assert s.budgets() == [1.0, 3.0]
    assert s.integrity_check() == "ok"
    s.close()


def test_duplicate_result_ignored(store):
    store.log_ask("j0", {"planner": "RRT"}, 1.0)
    assert store.log_result("j0", "SUCCESS", 1.5, {"p1": 1.5}, None, 1.0, "w1") is True
    assert store.log_result("j0", "SUCCESS", 0.1, {"p1": 0.1}, None, 1.0, "w2") is False
    assert store.log_result("j0", "CRASHED", None) is False
    (r,) = store.results()
    assert r["loss"] == 1.5 and r["worker"] == "w1"
    assert store.events() == [("ask", "j0"), ("tell", "j0", 1.5, "SUCCESS")]


def test_ask_idempotent_and_bad_calls(store):
    assert store.log_ask("j0", {"planner": "RRT", "range": 1}, 1.0) is True
    assert store.log_ask("j0", {"planner": "RRT", "range": 1}, 1.0) is False   # replayed ask
    with pytest.raises(ValueError, match="already asked"):
        store.log_ask("j0", {"planner": "RRT", "range": 2}, 1.0)
    with pytest.raises(ValueError, match="never asked"):
        store.log_result("nope", "SUCCESS", 1.0)
    with pytest.raises(ValueError, match="finite loss"):
        store.log_result("j0", "SUCCESS", None)
    with pytest.raises(ValueError, match="finite loss"):
        store.log_result("j0", "SUCCESS", math.nan)
    with pytest.raises(ValueError, match="no loss"):
        store.log_result("j0", "TIMEOUT", 3.0)
    with pytest.raises(ValueError, match="status"):
        store.log_result("j0", "OK", 3.0)
    with pytest.raises(TypeError):
        store.log_ask(3, {}, 1.0)
    with pytest.raises(ValueError, match="budget"):
        store.log_ask("j1", {}, 0)
    assert store.events() == [("ask", "j0")]   # failed calls left nothing behind


def test_failures_have_null_loss(store):
    for i, status in enumerate(["CRASHED", "TIMEOUT", "MEMOUT"]):
        store.log_ask(f"j{i}", {"planner": "RRT"}, 1.0)
        assert store.log_result(f"j{i}", status, math.inf if i else None, wall_time=2.0, worker="w")
    assert [r["loss"] for r in store.results()] == [None, None, None]
    assert [e[2:] for e in store.events() if e[0] == "tell"] == [
        (math.inf, "CRASHED"), (math.inf, "TIMEOUT"), (math.inf, "MEMOUT")]
    assert store.best() is None
    raw = sqlite3.connect(store.path).execute("SELECT COUNT(*) FROM results WHERE loss IS NULL")
    assert raw.fetchone()[0] == 3


def test_best(store):
    for jid, budget, status, loss in [("a", 1.0, "SUCCESS", 0.3), ("b", 1.0, "SUCCESS", 0.2),
                                      ("c", 3.0, "SUCCESS", 0.9), ("d", 3.0, "SUCCESS", 0.5),
                                      ("e", 3.0, "SUCCESS", 0.5), ("f", 9.0, "CRASHED", None)]:
        store.log_ask(jid, {"planner": jid}, budget)
        store.log_result(jid, status, loss)
    assert store.best()["job_id"] == "d"        # largest budget with a SUCCESS; earliest tie
    assert store.best(1.0)["job_id"] == "b"
    assert store.best(9.0) is None


def test_config_mismatch_message(tmp_path):
    open_study(tmp_path, CONFIG, KEYS).close()
    changed = {
        "loss": {"name": "D_q", "q": 0.7, "l_max": 50},
        "problems": ["p1", "p2"],
        "space": {"planners": ["RRT", "PRM"]},
        "executor": {"workers": 8},                 # not fingerprinted: may change
    }
    with pytest.raises(UserError) as e:
        open_study(tmp_path, changed, KEYS, config_file="configs/x.yaml")
    msg = str(e.value)
    assert msg.startswith(f"configs/x.yaml: config differs from the stored run in {tmp_path}: ")
    assert "loss.name: 'L_q' (stored) vs 'D_q' (now)" in msg
    assert "loss.l_max: absent (stored) vs 50 (now)" in msg
    assert "workers" not in msg and "loss.q" not in msg
    assert msg.endswith("use a new output directory or --force-new")
    assert e.value.file == "configs/x.yaml"

    # a flat value, as in "loss: 'L_q' (stored) vs 'D_q' (now)"
    open_study(tmp_path / "flat", {"loss": "L_q", "seed": 1}, ["loss", "seed"]).close()
    with pytest.raises(UserError, match=r"loss: 'L_q' \(stored\) vs 'D_q' \(now\); seed: 1 "
                                        r"\(stored\) vs 2 \(now\)"):
        open_study(tmp_path / "flat", {"loss": "D_q", "seed": 2}, ["loss", "seed"])

    s = open_study(tmp_path, {**CONFIG, "executor": {"workers": 8}}, KEYS)   # only non-key change
    assert s.config == CONFIG
    s.close()


def test_force_new_moves_old_store_aside(tmp_path):
    s = open_study(tmp_path, CONFIG, KEYS)
    s.log_ask("j0", {"planner": "RRT"}, 1.0)
    s.close()
    s = open_study(tmp_path, {**CONFIG, "loss": "C_q"}, KEYS, force_new=True)
    assert s.events() == [] and s.config["loss"] == "C_q"
    s.close()
    (old,) = [p for p in tmp_path.iterdir() if ".replaced-" in p.name and not p.name.endswith(("-wal", "-shm"))]
    with open_store(old) as o:
        assert o.events() == [("ask", "j0")]


def test_event_times_are_the_log_order(store):
    before = time.time()
    store.log_ask("j0", {"planner": "RRT"}, 1.0)
    store.log_result("j0", "SUCCESS", 0.5)
    times = store.event_times()
    assert sorted(times) == [1, 2]
    assert before - 1 <= times[1] <= times[2] <= time.time() + 1


def test_readers_alongside_the_writer(store, tmp_path):
    store.log_ask("j0", {"planner": "RRT"}, 1.0)
    reader = open_store(tmp_path)
    assert reader.events() == [("ask", "j0")] and reader.config == CONFIG
    store.log_result("j0", "SUCCESS", 0.5)
    assert reader.events()[-1] == ("tell", "j0", 0.5, "SUCCESS")
    with pytest.raises(ValueError, match="read-only"):
        reader.log_ask("j1", {}, 1.0)
    reader.close()


def test_open_errors(tmp_path):
    with pytest.raises(UserError, match="no HyperPlan results store"):
        open_store(tmp_path / "nothing")
    bad = tmp_path / "bad.sqlite"
    bad.write_bytes(b"this is not a database, just some text" * 100)
    with pytest.raises(UserError, match="bad.sqlite"):
        open_study(bad, CONFIG, KEYS)
    with pytest.raises(UserError, match="bad.sqlite"):
        open_store(bad)


WRITER = r"""
import sys
from hyperplan.planning.records import RunRecord
from hyperplan.storage.store import open_study

store = open_study(sys.argv[1], {"loss": "L_q"}, ["loss"])
rec = RunRecord("p", 0, "exact", 0.1, 1.0, None, 0.5, 0.0, [[0.05, 1.2]], 7).to_dict()
for i in range(100000):
    jid = f"j{i}"
    store.log_ask(jid, {"planner": "RRT", "range": float(i)}, 1.0, 0, 0, 0)
    assert store.log_result(jid, "SUCCESS", 0.1 * i, {"p": 0.1 * i}, {"p": [rec] * 50}, 0.01, "w0")
    print(jid, flush=True)
"""


def test_kill_9_loses_nothing_committed(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(tmp_path)], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    committed = []
    deadline = time.monotonic() + 60
    try:
        while len(committed) < 40 and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            committed.append(line.strip())
        os.kill(proc.pid, signal.SIGKILL)
        rest, err = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == -signal.SIGKILL, err
    committed += rest.split()
    assert len(committed) >= 40, err

    s = open_study(tmp_path, {"loss": "L_q"}, ["loss"])
    assert s.integrity_check() == "ok"
    results = {r["job_id"]: r for r in s.results()}
    events = s.events()
    for jid in committed:
        assert jid in results and results[jid]["status"] == "SUCCESS"
        assert events.count(("tell", jid, results[jid]["loss"], "SUCCESS")) == 1
        assert events.count(("ask", jid)) == 1
    # at most the one job in flight is asked without a result, and it can be re-run
    assert len(s.pending()) <= 1
    assert len(results) >= len(committed)
    assert s.log_ask("after", {"planner": "PRM"}, 1.0)
    assert s.log_result("after", "SUCCESS", 1.0)
    s.close()


def test_fingerprint_of_whole_config_and_number_types(tmp_path):
    import numpy as np

    open_study(tmp_path, {"seed": 1, "q": 0.5, "planners": ["RRT"]}, None).close()
    # 1 vs 1.0 and numpy scalars compare by value; a list change is one line
    with pytest.raises(UserError) as e:
        open_study(tmp_path, {"seed": np.int64(1), "q": 0.5, "planners": ["RRT", "PRM"]}, None)
    assert "planners: ['RRT'] (stored) vs ['RRT', 'PRM'] (now)" in str(e.value)
    assert "seed" not in str(e.value)
    s = open_study(tmp_path, {"seed": 1.0, "q": np.float64(0.5), "planners": ["RRT"]}, None)
    s.log_ask("j0", {"range": np.float64(2.5), "k": np.int32(3)}, np.float64(1.0))
    assert s.pending()[0]["config"] == {"range": 2.5, "k": 3}
    s.close()
