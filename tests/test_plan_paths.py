"""``hyperplan plan --path/--path-all/--format/--validate/--with-path`` through the real CLI."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from hyperplan.planning.paths import read_path, segment_durations
from hyperplan.problems.problem import load_problem

ROOT = Path(__file__).resolve().parent.parent
FETCH_BOX = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "hyperplan.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=600)


@pytest.mark.slow
def test_plan_writes_the_best_path_every_path_and_a_moveit_trajectory(tmp_path):
    best, every, traj = tmp_path / "best.yaml", tmp_path / "all", tmp_path / "traj.yaml"
    proc = cli("plan", FETCH_BOX, "--time", "1", "--simplify", "--validate", "--validation-factor", "2",
               "--path", str(best),
               "--path-all", str(every), "--json", "--records", "--with-path")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    s = summary["problems"]["fetch-box-nominal"]
    assert s["solved"] >= 1 and "invalid_paths" in s
    prob = load_problem(FETCH_BOX)
    p = read_path(best, prob.robot)
    assert p.kind == "simplified" and np.allclose(p.waypoints[0], prob.start)
    assert s["path"]["waypoints"] == yaml.safe_load(best.read_text())["waypoints"]
    solved = {r["run"]: r for r in s["records"] if r["status"] == "exact"}
    assert p.run in solved
    assert np.isclose(segment_durations(p.waypoints, prob.robot.velocity_limits).sum(), solved[p.run]["duration"])
    files = sorted(every.glob("*.yaml"))
    assert len(files) == s["solved"] + s["invalid_paths"]
    statuses = [yaml.safe_load(f.read_text())["status"] for f in files]
    assert statuses.count("invalid_path") == s["invalid_paths"]
    # the same run again as a MoveIt trajectory, raw this time, and --json without --with-path
    proc = cli("plan", FETCH_BOX, "--time", "2", "--once", "--path", str(traj), "--format", "moveit", "--json")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.strip().splitlines()[-1])
    assert "path" not in summary["problems"]["fetch-box-nominal"]
    if summary["solved"]:
        jt = yaml.safe_load(traj.read_text())["joint_trajectory"]
        assert jt["joint_names"] == prob.robot.joints and len(jt["points"]) >= 2


def test_path_options_are_checked_before_planning(tmp_path):
    other = str(ROOT / "scenes" / "generated" / "fetch" / "box" / "problem0001.yaml")
    proc = cli("plan", FETCH_BOX, other, "--path", str(tmp_path / "p.yaml"))
    assert proc.returncode == 2 and "--path" in proc.stderr and "--path-all" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
    proc = cli("plan", FETCH_BOX, "--path", str(tmp_path / "p.json"), "--format", "moveit")
    assert proc.returncode == 2 and "YAML" in proc.stderr
