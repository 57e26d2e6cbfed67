"""Path files: our format and MoveIt's, timing as the D_q duration, and bad input."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from hyperplan.errors import UserError
from hyperplan.planning.paths import SolutionPath, moveit_trajectory, read_path, segment_durations, write_path
from hyperplan.problems.problem import load_problem

ROOT = Path(__file__).resolve().parents[2]
FETCH_BOX = ROOT / "scenes" / "problems" / "fetch_box.yaml"
BAXTER_BOX = ROOT / "scenes" / "generated" / "baxter" / "box" / "problem0001.yaml"


@pytest.fixture(scope="module")
def fetch():
    return load_problem(FETCH_BOX)


def a_path(problem, n: int = 5, kind: str = "raw") -> SolutionPath:
    r = problem.robot
    w = np.linspace(problem.start, problem.goal, n)
    return SolutionPath(r.name, list(r.joints), w, kind=kind, problem=problem.id, planner="RRTConnect",
                        engine="native", run=3)


def test_durations_are_the_run_records_duration():
    from hyperplan.planning.paths import path_duration
    rng = np.random.default_rng(1)
    states, v = rng.normal(size=(7, 4)), np.array([1.0, 2.0, 0.5, 3.0])
    d = segment_durations(states, v)
    assert d.shape == (6,) and np.isclose(d.sum(), path_duration(states, v))
    # the slowest joint decides each segment
    assert np.isclose(segment_durations(np.array([[0, 0], [1, 1]]), np.array([1.0, 2.0]))[0], 1.0)


@pytest.mark.parametrize("suffix", [".yaml", ".json"])
def test_our_format_round_trips(tmp_path, fetch, suffix):
    p = a_path(fetch, kind="simplified")
    out = write_path(p, tmp_path / f"p{suffix}", fetch.robot)
    data = json.loads(out.read_text()) if suffix == ".json" else yaml.safe_load(out.read_text())
    assert data["joints"] == fetch.robot.joints and data["robot"] == "fetch" and data["kind"] == "simplified"
    assert np.isclose(data["duration"], segment_durations(p.waypoints, fetch.robot.velocity_limits).sum())
    back = read_path(out, fetch.robot)
    assert np.allclose(back.waypoints, p.waypoints) and back.kind == "simplified" and back.run == 3


def test_moveit_trajectory_is_timed_by_the_velocity_limits(tmp_path, fetch):
    p = a_path(fetch)
    out = write_path(p, tmp_path / "traj.yaml", fetch.robot, fmt="moveit")
    msg = yaml.safe_load(out.read_text())
    jt = msg["joint_trajectory"]
    assert jt["joint_names"] == fetch.robot.joints and jt["header"]["frame_id"] == fetch.robot.root_link
    t = [pt["time_from_start"]["secs"] + pt["time_from_start"]["nsecs"] * 1e-9 for pt in jt["points"]]
    assert t[0] == 0 and np.all(np.diff(t) > 0)
    assert np.isclose(t[-1], segment_durations(p.waypoints, fetch.robot.velocity_limits).sum(), atol=1e-8)
    assert all(0 <= pt["time_from_start"]["nsecs"] < 1e9 for pt in jt["points"])
    assert msg["multi_dof_joint_trajectory"]["points"] == []
    # and it reads back, joints reordered into the robot's order
    jt["joint_names"] = jt["joint_names"][::-1]
    for pt in jt["points"]:
        pt["positions"] = pt["positions"][::-1]
    out.write_text(yaml.safe_dump(msg))
    assert np.allclose(read_path(out, fetch.robot).waypoints, p.waypoints)
    assert moveit_trajectory(p, fetch.robot.velocity_limits)["joint_trajectory"]["points"][0]["positions"] \
        == [float(v) for v in fetch.start]


def test_a_path_for_another_robot_is_refused(tmp_path, fetch):
    baxter = load_problem(BAXTER_BOX)
    out = write_path(a_path(baxter), tmp_path / "baxter.yaml", baxter.robot)
    with pytest.raises(UserError) as e:
        read_path(out, fetch.robot)
    assert e.value.file == str(out) and e.value.field == "robot"
    assert "'baxter" in str(e.value) and "'fetch'" in str(e.value)


def test_wrong_joint_names_are_named(tmp_path, fetch):
    out = write_path(a_path(fetch), tmp_path / "p.yaml", fetch.robot)
    data = yaml.safe_load(out.read_text())
    data["joints"][2] = "shoulder_lift"
    out.write_text(yaml.safe_dump(data))
    with pytest.raises(UserError) as e:
        read_path(out, fetch.robot)
    assert e.value.field == "joints" and "shoulder_lift" in str(e.value) and "shoulder_lift_joint" in str(e.value)


def test_a_waypoint_outside_the_limits_is_named(tmp_path, fetch):
    p = a_path(fetch)
    p.waypoints[2, 0] = fetch.robot.upper[0] + 0.1
    out = write_path(p, tmp_path / "p.yaml", fetch.robot)
    with pytest.raises(UserError) as e:
        read_path(out, fetch.robot)
    assert e.value.field == "waypoints[2]" and "torso_lift_joint" in str(e.value) and "limits" in str(e.value)


def test_show_with_a_bad_path_is_one_line_exit_2(tmp_path, fetch):
    p = a_path(fetch)
    p.waypoints[1, 4] = 9.0
    bad = write_path(p, tmp_path / "bad.yaml", fetch.robot)
    proc = subprocess.run([sys.executable, "-m", "hyperplan.cli", "show", str(FETCH_BOX), "--path", str(bad),
                           "--output", str(tmp_path / "m.png")], capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and str(bad) in lines[0] and "waypoints[1]" in lines[0] and "elbow_flex_joint" in lines[0]
    assert not (tmp_path / "m.png").exists()
