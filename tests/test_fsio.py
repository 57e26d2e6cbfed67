"""File-system faults: one line naming the path, exit 2 for a path the user gave, exit 4 mid-run; the store intact.

Also the atomic writes: the whole new file or the old one, never part of it.
"""

import errno
import os
import shutil
import subprocess
import sys

import pytest

from hyperplan.fsio import atomic_write_bytes, atomic_write_text
from hyperplan.storage.store import open_store
from tests.conftest import ROOT
from tests.faults import (TINY_TOTAL, cli, killpg, mount, one_error_line, start_cli, stored, tiny_config,
                          umount, wait_for)


def test_atomic_write_text_replaces_the_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "run.yaml"
    target.write_text("old\n")
    text = "".join(f"line {i}\n" for i in range(100_000))
    atomic_write_text(target, text)
    assert target.read_text() == text
    assert os.listdir(tmp_path) == ["run.yaml"]


def test_atomic_write_text_passes_encoding_and_newline(tmp_path):
    target = tmp_path / "t.csv"
    atomic_write_text(target, "a,é\r\nb\n", encoding="utf-8", newline="")
    assert target.read_bytes() == "a,é\r\nb\n".encode("utf-8")   # line ends as given


def test_atomic_write_bytes_replaces_the_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "k.npz"
    target.write_bytes(b"old")
    data = bytes(range(256)) * 4096
    atomic_write_bytes(str(target), data)
    assert target.read_bytes() == data
    assert os.listdir(tmp_path) == ["k.npz"]


# the file-size limit makes the write fail part way (EFBIG once 64 KiB are written)
FAILS_MID_WRITE = """
import resource, signal, sys
from hyperplan.fsio import atomic_write_text
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # EFBIG instead of being killed
resource.setrlimit(resource.RLIMIT_FSIZE, (65536, resource.getrlimit(resource.RLIMIT_FSIZE)[1]))
try:
    atomic_write_text(sys.argv[1], "new\\n" * 250_000)
except OSError as exc:
    print(exc.errno)
"""


def test_atomic_write_that_fails_mid_write_leaves_the_old_file(tmp_path):
    target = tmp_path / "run.yaml"
    target.write_text("old\n")
    proc = subprocess.run([sys.executable, "-c", FAILS_MID_WRITE, str(target)], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == str(errno.EFBIG)
    assert target.read_text() == "old\n"


@pytest.mark.parametrize("where, reason", [
    ("/proc/hyperplan-out", "cannot create the directory"),
    ("FILE", "a file is in the way"),
])
def test_unusable_output_path_is_one_line_and_exit_2(tmp_path, where, reason):
    if where == "FILE":
        (tmp_path / "taken").write_text("a file, not a directory")
        where = str(tmp_path / "taken")
    config = tiny_config(tmp_path, output=where)
    proc = cli("optimize", config, "--no-baseline")
    assert proc.returncode == 2, proc.stderr
    line = one_error_line(proc.stderr)
    assert where in line and reason in line


def test_read_only_file_system_output_and_report(tmp_path):
    # a finished tiny run, then its directory bind-mounted read-only
    config = tiny_config(tmp_path)
    done = cli("optimize", config, "--no-baseline")
    assert done.returncode == 0, done.stderr
    ro = tmp_path / "ro"
    mount("bind", ro, "ro", source=tmp_path / "out")
    try:
        assert (ro / "hyperplan.sqlite").is_file()
        with pytest.raises(OSError):
            (ro / "probe").write_text("x")
        report = cli("report", ro)
        assert report.returncode == 2, report.stderr
        line = one_error_line(report.stderr)
        assert str(ro / "report") in line and "Read-only file system" in line
        elsewhere = cli("report", ro, "--output", tmp_path / "report")   # reading from read-only media works
        assert elsewhere.returncode == 0, elsewhere.stderr
        again = cli("optimize", config, "--no-baseline", "--output", ro / "again")
        assert again.returncode == 2, again.stderr
        line = one_error_line(again.stderr)
        assert str(ro / "again") in line and "Read-only file system" in line
    finally:
        umount(ro)
    with open_store(tmp_path / "out") as store:
        assert store.integrity_check() == "ok" and len(store.results(include_records=False)) == TINY_TOTAL


@pytest.mark.slow
def test_full_disk_mid_run_keeps_the_store_and_the_run_resumes(tmp_path):
    disk = tmp_path / "disk"
    mount("tmpfs", disk, "size=3m")
    try:
        out = disk / "out"
        config = tiny_config(tmp_path, output=out, budgets=(0.5, 1.5))
        proc = start_cli("optimize", config, "--no-baseline")
        try:
            wait_for(lambda: stored(out) >= 1, what="a first stored result", proc=proc)
            with open(disk / "filler", "wb") as fh:   # fill the disk up
                try:
                    while True:
                        fh.write(b"\0" * 65536)
                        fh.flush()
                except OSError:
                    pass
            _out, err = proc.communicate(timeout=300)
        finally:
            if proc.poll() is None:
                killpg(proc)
        assert proc.returncode == 4, err
        line = one_error_line(err)
        assert str(out) in line and ("full" in line or "No space" in line), line
        os.unlink(disk / "filler")
        with open_store(out) as store:
            assert store.integrity_check() == "ok"
            before = {r["job_id"]: r["loss"] for r in store.results(include_records=False)}
        assert 1 <= len(before) < TINY_TOTAL
        resumed = cli("optimize", config, "--no-baseline")
        assert resumed.returncode == 0, resumed.stderr
        with open_store(out) as store:
            after = {r["job_id"]: r["loss"] for r in store.results(include_records=False)}
        assert len(after) == TINY_TOTAL and all(after[j] == loss for j, loss in before.items())
    finally:
        shutil.rmtree(disk / "out", ignore_errors=True)
        umount(disk)
