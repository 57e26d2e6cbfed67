"""Helpers of the fault tests: the real CLI in a subprocess, a tiny real run, mounts, a stand-in worker."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from hyperplan.storage.store import open_store
from tests.conftest import ROOT

FETCH_BOX = ROOT / "scenes" / "problems" / "fetch_box.yaml"

# brackets s=1 (3 configs at 0.1 s, 1 promoted to 0.3 s) and s=0 (2 at 0.3 s): 6 evaluations
TINY = """
problems: [{problems}]
loss: L_q
budgets: {{min: {low}, max: {high}, eta: 3}}
optimizer: {{name: hyperband, seed: 3, brackets: 2, confirm: 1}}   # no repeats: an exact count
space: speed.yaml
workers: 1
output: {output}
"""
TINY_TOTAL = 6


def tiny_config(folder: Path, output: str | Path = "out", problems: list | None = None, extra: str = "",
                budgets: tuple[float, float] = (0.1, 0.3)) -> Path:
    """The tiny run's config; ``budgets`` (min, max) scales its length (6 evaluations, ~10 x max seconds)."""
    path = folder / "c.yaml"
    probs = ", ".join(str(p) for p in (problems or [FETCH_BOX]))
    path.write_text(TINY.format(problems=probs, output=output, low=budgets[0], high=budgets[1]) + extra)
    return path


def cli(*args, timeout: float = 600, **kw) -> subprocess.CompletedProcess:
    """``hyperplan ARGS`` as a user runs it; returns the finished process (text output)."""
    return subprocess.run([sys.executable, "-m", "hyperplan.cli", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, **kw)


def start_cli(*args) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "hyperplan.cli", *map(str, args)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def stored(out) -> int:
    """How many results the store in ``out`` holds (0 while it is not written yet); read-only, so a
    running writer is not disturbed."""
    try:
        with open_store(out) as store:
            return len(store.results(include_records=False))
    except Exception:  # noqa: BLE001 - not written yet
        return 0


def wait_for(predicate, timeout: float = 120, what: str = "condition", proc: subprocess.Popen | None = None):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        if proc is not None and proc.poll() is not None:
            out, err = proc.communicate()
            raise AssertionError(f"process ended (rc {proc.returncode}) before {what}: {err[-2000:]}")
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}")


def children(pid: int) -> list[int]:
    """Processes whose parent is ``pid`` (from /proc)."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        if ppid == pid:
            out.append(int(entry.name))
    return out


def alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def one_error_line(stderr: str) -> str:
    """The single ``hyperplan: error:`` line of ``stderr`` (no traceback)."""
    assert "Traceback" not in stderr, stderr
    lines = [line for line in stderr.splitlines() if line.startswith("hyperplan: error:")]
    assert len(lines) == 1, stderr
    return lines[0]


def mount(kind: str, target: Path, *options: str, source: str | None = None) -> None:
    """``mount -t tmpfs`` or ``mount --bind``; skips the test where this machine does not allow it."""
    target.mkdir(parents=True, exist_ok=True)
    if kind == "tmpfs":
        cmd = ["mount", "-t", "tmpfs", "-o", ",".join(options) or "size=1m", "tmpfs", str(target)]
    else:
        cmd = ["mount", "--bind", str(source), str(target)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except FileNotFoundError:
        pytest.skip("no mount command here")
    if proc.returncode != 0:
        pytest.skip(f"cannot mount here (needs root or CAP_SYS_ADMIN): {proc.stderr.strip()}")
    if kind == "bind" and options:
        proc = subprocess.run(["mount", "-o", "remount,bind," + ",".join(options), str(target)],
                              capture_output=True, text=True, timeout=30)
        if proc.returncode != 0:
            umount(target)
            pytest.skip(f"cannot remount the bind mount {','.join(options)}: {proc.stderr.strip()}")


def umount(target: Path) -> None:
    subprocess.run(["umount", "-l", str(target)], capture_output=True, timeout=30)


def killpg(proc: subprocess.Popen) -> None:
    import signal
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def fake_worker(after_record: str = "", record_extra: str = "{}") -> list[str]:
    """The command of a stand-in worker process speaking the worker protocol.

    It says ``ready``, then for each job: ``started``, one exact record
    (its message also carrying the fields of the dict expression
    ``record_extra``), runs the statements ``after_record`` (``job`` is the
    job), and says ``done``."""
    after = textwrap.indent(textwrap.dedent(after_record).strip(), " " * 4)
    script = f"""import json, os, signal, sys, time
print(json.dumps({{"type": "ready", "pid": os.getpid(), "engine": "fake"}}), flush=True)
for line in sys.stdin:
    job = json.loads(line)
    print(json.dumps({{"type": "started", "id": job["id"]}}), flush=True)
    rec = {{"problem": "p", "run": 0, "status": "exact", "time": 0.01, "length": 1.0,
           "simplified_length": None, "duration": 1.0, "goal_distance": 0.0,
           "cost_over_time": [], "checks": 3}}
    print(json.dumps({{"type": "record", "id": job["id"], "record": rec, **({record_extra})}}), flush=True)
{after}
    print(json.dumps({{"type": "done", "id": job["id"], "timings": {{}}}}), flush=True)
"""
    return [sys.executable, "-c", script]
