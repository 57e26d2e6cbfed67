"""One writer per store: a second optimize or evaluate is refused, a dead holder's lock is taken over."""

import csv
import socket
import subprocess
import sys

import pytest

from hyperplan.storage.lock import RunLock, lock_path
from hyperplan.storage.store import open_store
from tests.faults import TINY_TOTAL, cli, killpg, one_error_line, start_cli, tiny_config, wait_for

HOLD = r"""
import sys, time
from hyperplan.storage.store import open_study
store = open_study(sys.argv[1], {"kind": "evaluate"}, None, holder="evaluate")
print("held", flush=True)
time.sleep(600)
"""


def test_lock_names_the_holder_and_a_dead_holder_is_taken_over(tmp_path):
    target = lock_path(tmp_path / "hyperplan.sqlite")
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        lock = RunLock(target, what="test")
        try:
            lock.acquire()
            raise AssertionError("a second holder got the lock")
        except Exception as exc:  # noqa: BLE001 - the UserError is the point
            assert f"pid {holder.pid} on host {socket.gethostname()}" in str(exc)
            assert "evaluate" in str(exc)
    finally:
        holder.kill()
        holder.wait()
    with RunLock(target, what="test") as lock:   # killed holder: the kernel released its flock
        assert lock.held and f"pid {holder.pid}" in lock.stale


@pytest.mark.slow   # three real optimizations, one killed; the lock's own tests above stay in the default tier
def test_second_optimize_on_one_output_is_refused_and_a_killed_run_is_taken_over(tmp_path):
    config = tiny_config(tmp_path, budgets=(1, 3))  # ~12 s of planning: the second run comes while it runs
    out = tmp_path / "out"
    first = start_cli("optimize", config, "--no-baseline")
    try:
        wait_for(lambda: (out / "hyperplan.sqlite.lock").is_file()
                 and f"pid {first.pid}" in (out / "hyperplan.sqlite.lock").read_text(),
                 what="the first run to hold the lock", proc=first)
        second = cli("optimize", config, "--no-baseline")
        assert first.poll() is None, "the first run ended before the second one came"
        assert second.returncode == 2, second.stderr
        line = one_error_line(second.stderr)
        assert f"pid {first.pid} on host {socket.gethostname()}" in line and str(out) in line
    finally:
        killpg(first)  # kill -9 mid-run: its lock file stays behind, its flock is gone

    third = cli("optimize", config, "--no-baseline")
    assert third.returncode == 0, third.stderr
    assert f"took over the lock of a run that ended without releasing it (pid {first.pid}" in third.stderr
    with open_store(out) as store:
        rows = store.results(include_records=False)
        assert len({r["job_id"] for r in rows}) == len(rows) == TINY_TOTAL
        # case 9: the resolved engine and its OMPL version, in the store and in every evaluation
        engine, version = store.config["engine_resolved"], store.config["ompl_version"]
        assert engine in ("native", "python") and store.config["engine"] == "auto"
        assert version in ("1.5.2", "2.0.1")
        assert all(r["timings"]["engine"] == engine for r in rows)
    with open(out / "evaluations.csv", newline="") as fh:
        assert {(r["engine"], r["ompl_version"]) for r in csv.DictReader(fh)} == \
            {(engine, version)}

    # evaluate on the same run while another process holds its evaluation store
    holder = subprocess.Popen([sys.executable, "-c", HOLD, str(out / "evaluate")], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        ev = cli("evaluate", out, "--no-octomap")
        assert ev.returncode == 2, ev.stderr
        assert f"pid {holder.pid} on host {socket.gethostname()}" in one_error_line(ev.stderr)
    finally:
        holder.kill()
        holder.wait()

    report = cli("report", out)
    assert report.returncode == 0, report.stderr
    text = (out / "report" / "report.md").read_text()
    assert f"planned with the {engine} engine (OMPL {version})" in text
