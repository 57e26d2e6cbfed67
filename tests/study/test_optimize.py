"""The optimize loop end to end: real workers, a kill mid-run, injected crashes and hangs."""

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time

import pytest

from hyperplan.study.config import load_config
from hyperplan.errors import UserError
from hyperplan.executors.local import LocalExecutor
from hyperplan.study.optimize import run_optimization
from hyperplan.storage.store import open_store
from tests.conftest import ROOT

CONFIG = f"""
problems: [{ROOT / 'scenes' / 'problems' / 'fetch_box.yaml'}]
loss: L_q
budgets: {{min: 0.1, max: 0.3, eta: 3}}
optimizer: {{name: hyperband, seed: 3, brackets: 2}}
space: speed.yaml
workers: 1
output: out
"""
# brackets s=1 (3 configs at 0.1 s, 1 promoted to 0.3 s) and s=0 (2 at 0.3 s): 6 evaluations
TOTAL = 6


def write(tmp_path, text=CONFIG):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    return p


def results(out):
    with open_store(out) as s:
        return s.results(include_records=False)


def test_kill_mid_run_then_resume_loses_and_repeats_nothing(tmp_path):
    path = write(tmp_path)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "hyperplan.cli", "optimize", str(path), "--no-baseline"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + 120
    before = []
    while time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.2)
        if (out / "hyperplan.sqlite").exists():
            try:
                before = results(out)
            except sqlite3.OperationalError:
                continue  # the file exists but its tables are not written yet
            if len(before) >= 2:
                break
    assert proc.poll() is None, "the run finished before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    before = results(out)
    assert 2 <= len([r for r in before if "-r" not in r["job_id"]]) < TOTAL

    summary = run_optimization(load_config(path), say=lambda s: None)
    after = results(out)
    assert summary["finished"]
    ids = [r["job_id"] for r in after]
    assert len(ids) == len(set(ids))  # nothing duplicated
    assert len([i for i in ids if "-r" not in i]) == TOTAL  # the schedule completed
    assert all(i.rsplit("-r", 1)[0] in ids for i in ids)   # a confirmation repeats a job of the run
    kept = {r["job_id"]: r for r in after}
    for r in before:  # nothing finished before the kill was lost or re-run
        assert kept[r["job_id"]]["loss"] == r["loss"]
        assert kept[r["job_id"]]["wall_time"] == r["wall_time"]
    assert (out / "best.yaml").exists() and (out / "evaluations.csv").exists()


def test_resume_with_a_different_config_is_an_error(tmp_path):
    path = write(tmp_path)
    run_optimization(load_config(path), say=lambda s: None, max_evaluations=1)
    path.write_text(CONFIG.replace("loss: L_q", "loss: D_q"))
    with pytest.raises(UserError, match=r"config differs from the stored run .*loss"):
        run_optimization(load_config(path), say=lambda s: None)


FAKE_WORKER = textwrap.dedent("""
    import json, os, signal, sys, time
    print(json.dumps({"type": "ready", "pid": os.getpid(), "engine": "fake"}), flush=True)
    for line in sys.stdin:
        job = json.loads(line)
        print(json.dumps({"type": "started", "id": job["id"]}), flush=True)
        if job["planner"] in ("KPIECE1", "BKPIECE1", "LBKPIECE1"):
            os.kill(os.getpid(), signal.SIGSEGV)           # a planner that crashes the worker
        if job["planner"] in ("PRM", "SBL", "EST"):
            time.sleep(3600)                                # a planner that ignores its time limit
        rng = float(job["params"].get("range", 10.0))
        for i, problem in enumerate(["fetch-box-nominal"]):
            rec = {"problem": problem, "run": 0, "status": "exact", "time": min(job["budget"], rng / 1000),
                   "length": 1.0, "simplified_length": None, "duration": 1.0, "goal_distance": 0.0,
                   "cost_over_time": [], "checks": 1}
            print(json.dumps({"type": "record", "id": job["id"], "record": rec}), flush=True)
        print(json.dumps({"type": "done", "id": job["id"], "timings": {}}), flush=True)
""")


def test_crashing_and_hanging_planners_are_recorded_and_the_run_goes_on(tmp_path):
    path = write(tmp_path, CONFIG.replace("brackets: 2", "brackets: 3").replace("seed: 3", "seed: 1"))
    cfg = load_config(path)
    executor = LocalExecutor(1, command=[sys.executable, "-c", FAKE_WORKER])
    try:
        summary = run_optimization(cfg, executor=executor, say=lambda s: None)
    finally:
        executor.close()
    rows = results(tmp_path / "out")
    statuses = {r["status"] for r in rows}
    assert summary["finished"]
    assert "SUCCESS" in statuses
    assert statuses & {"CRASHED", "TIMEOUT"}, statuses  # seed 1 samples at least one bad planner
    for r in rows:
        planner = r["config"]["planner"]
        if planner in ("KPIECE1", "BKPIECE1", "LBKPIECE1"):
            assert r["status"] == "CRASHED" and r["loss"] is None
        elif planner in ("PRM", "SBL", "EST"):
            assert r["status"] == "TIMEOUT" and r["loss"] is None
        else:
            assert r["status"] == "SUCCESS"
    assert summary["best"]["config"]["planner"] not in ("KPIECE1", "BKPIECE1", "LBKPIECE1", "PRM", "SBL", "EST")
