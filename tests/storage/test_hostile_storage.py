"""Storage damage and signals, through the real CLI on real stores: a nearly full disk on the rerun,
SIGTERM, bytes damaged inside stored rows, and what a report says of a run cut off."""

from __future__ import annotations

import errno
import os
import re
import shutil
import signal
import sqlite3

import pytest

from hyperplan.study.best_config import best_of_run
from hyperplan.fsio import atomic_write_text
from hyperplan.storage.store import open_store
from tests.faults import (TINY_TOTAL, alive, children, cli, killpg, mount, one_error_line, start_cli, stored,
                          tiny_config, umount, wait_for)

WRITER_HINT = "--force-new moves it aside and starts a new run"
READER_HINT = "rerunning the optimize (or evaluate) command that made it with --force-new"


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """A finished tiny run (6 evaluations), copied afresh for each test that damages it."""
    folder = tmp_path_factory.mktemp("finished")
    config = tiny_config(folder, budgets=(0.05, 0.15))
    proc = cli("optimize", config, "--no-baseline")
    assert proc.returncode == 0, proc.stderr
    return folder


@pytest.fixture
def run_copy(finished_run, tmp_path):
    shutil.copytree(finished_run, tmp_path / "run", symlinks=True)
    folder = tmp_path / "run"
    config = folder / "c.yaml"
    return folder, config, folder / "out"


def damage(out, sql: str, *args) -> None:
    conn = sqlite3.connect(out / "hyperplan.sqlite")
    conn.execute(sql, args)
    conn.commit()
    conn.close()


def first_job(out) -> str:
    conn = sqlite3.connect(out / "hyperplan.sqlite")
    try:
        return conn.execute("SELECT job_id FROM results ORDER BY seq LIMIT 1").fetchone()[0]
    finally:
        conn.close()


# -- a store checked by content ------------------------------------------------------------
def test_random_bytes_in_a_jobs_config_are_named_by_every_command(run_copy):
    folder, config, out = run_copy
    job = first_job(out)
    damage(out, "UPDATE jobs SET config = CAST(? AS TEXT) WHERE job_id = ?", os.urandom(8) + b"\xff\xfe", job)
    where = f"table jobs, row '{job}', column config: not UTF-8 text"
    status = cli("status", out)
    assert status.returncode == 2, status.stderr
    line = one_error_line(status.stderr)
    assert where in line and READER_HINT in line and WRITER_HINT not in line, line
    report = cli("report", out)
    assert report.returncode == 2 and READER_HINT in one_error_line(report.stderr)
    again = cli("optimize", config, "--no-baseline")
    assert again.returncode == 2, again.stderr          # was exit 4, "rerun to resume", forever
    line = one_error_line(again.stderr)
    assert where in line and WRITER_HINT in line and str(out / "hyperplan.sqlite") in line, line
    fresh = cli("optimize", config, "--no-baseline", "--force-new")
    assert fresh.returncode == 0, fresh.stderr
    assert stored(out) == TINY_TOTAL and list(out.glob("hyperplan.sqlite.replaced-*"))


def test_damaged_records_json_stops_the_resume_and_the_export(run_copy):
    folder, config, out = run_copy
    job = first_job(out)
    damage(out, "UPDATE results SET records = substr(records, 1, 40) WHERE job_id = ?", job)   # cut in half
    where = f"table results, row '{job}', column records: not JSON"
    again = cli("optimize", config, "--no-baseline")
    assert again.returncode == 2, again.stderr          # was a silent resume
    assert where in one_error_line(again.stderr)
    export = cli("export", "ompl-benchmark", out, "--out", folder / "bench")
    assert export.returncode == 2, export.stderr        # was a traceback
    line = one_error_line(export.stderr)
    assert where in line and READER_HINT in line


def test_json_of_the_wrong_kind_in_a_row_is_refused(run_copy):
    _folder, config, out = run_copy
    job = first_job(out)
    damage(out, "UPDATE jobs SET config = '[1, 2]' WHERE job_id = ?", job)
    again = cli("optimize", config, "--no-baseline")
    assert again.returncode == 2
    assert f"table jobs, row '{job}', column config: expected a JSON object" in one_error_line(again.stderr)


# -- report what a run is ------------------------------------------------------------------
@pytest.mark.slow
def test_a_report_of_a_run_cut_off_says_so_and_names_evaluates_incumbent(tmp_path):
    config = tiny_config(tmp_path, budgets=(0.3, 0.9))
    out = tmp_path / "out"
    proc = start_cli("optimize", config, "--no-baseline")
    try:
        wait_for(lambda: stored(out) >= 3, what="three stored results", proc=proc)
    finally:
        killpg(proc)
    n = stored(out)
    assert 3 <= n < TINY_TOTAL and not (out / "best.yaml").exists()
    report = cli("report", out)
    assert report.returncode == 0, report.stderr
    text = (out / "report" / "report.md").read_text()
    assert f"interrupted: {n} of {TINY_TOTAL} evaluations" in text
    job = re.search(r"## Best configuration\n\n.*, job (\S+)\.", text).group(1)
    with open_store(out) as store:
        chosen = store.result(job)["config"]
    assert chosen == best_of_run(out)                  # what evaluate takes, and best.yaml will hold
    done = cli("optimize", config, "--no-baseline")
    assert done.returncode == 0, done.stderr
    cli("report", out)
    assert "interrupted" not in (out / "report" / "report.md").read_text()


# -- signals -------------------------------------------------------------------------------
@pytest.mark.slow
def test_sigterm_is_handled_like_sigint_exit_143_and_the_run_resumes(tmp_path):
    config = tiny_config(tmp_path, budgets=(0.3, 0.9))
    out = tmp_path / "out"
    proc = start_cli("optimize", config, "--no-baseline")
    try:
        wait_for(lambda: stored(out) >= 1, what="a first stored result", proc=proc)
        workers = children(proc.pid)
        os.kill(proc.pid, signal.SIGTERM)           # the parent only, as `kill PID` does
        _out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            killpg(proc)
    assert proc.returncode == 143, err
    assert "Traceback" not in err
    assert "hyperplan: terminated (SIGTERM)" in err and "rerun the same command to resume" in err
    wait_for(lambda: not any(alive(w) for w in workers), timeout=10, what="the workers to exit")
    before = {}
    with open_store(out) as store:
        assert store.integrity_check() == "ok"
        before = {r["job_id"]: r["loss"] for r in store.results(include_records=False)}
    resumed = cli("optimize", config, "--no-baseline")
    assert resumed.returncode == 0, resumed.stderr
    with open_store(out) as store:
        after = {r["job_id"]: r["loss"] for r in store.results(include_records=False)}
    assert len(after) == TINY_TOTAL and all(after[j] == loss for j, loss in before.items())


# -- a nearly full disk on the rerun ---------------------------------------------------------
@pytest.mark.slow
def test_a_rerun_on_a_nearly_full_disk_is_exit_4_naming_the_store_with_no_temp_file(tmp_path):
    disk = tmp_path / "disk"
    mount("tmpfs", disk, "size=3m")
    try:
        out = disk / "out"
        config = tiny_config(tmp_path, output=out, budgets=(0.05, 0.15))
        done = cli("optimize", config, "--no-baseline")
        assert done.returncode == 0, done.stderr
        fd = os.open(disk / "filler", os.O_WRONLY | os.O_CREAT)   # fill the disk up, then give back a page
        try:
            while os.write(fd, b"\0" * 4096):
                pass
        except OSError:
            pass
        finally:
            os.close(fd)
        size = (disk / "filler").stat().st_size
        os.truncate(disk / "filler", size - 4096)
        again = cli("optimize", config, "--no-baseline")
        assert again.returncode == 4, again.stderr
        line = one_error_line(again.stderr)
        assert str(out) in line and ("KB free" in line or "No space" in line), line
        assert not [p.name for p in out.iterdir() if ".tmp-" in p.name or ".init-" in p.name]
        # an atomic write that fails at close (which names no file) names its file and leaves no temporary
        before = (out / "run.yaml").read_text()
        with pytest.raises(OSError) as info:
            atomic_write_text(out / "run.yaml", "x" * (1 << 20))
        assert info.value.errno == errno.ENOSPC and info.value.filename == str(out / "run.yaml")
        assert (out / "run.yaml").read_text() == before and not list(out.glob(".run.yaml.tmp-*"))
        os.unlink(disk / "filler")
        with open_store(out) as store:
            assert store.integrity_check() == "ok" and stored(out) == TINY_TOTAL
        assert cli("optimize", config, "--no-baseline").returncode == 0
    finally:
        shutil.rmtree(disk / "out", ignore_errors=True)
        umount(disk)
