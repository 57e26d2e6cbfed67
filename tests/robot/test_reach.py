"""The robot's reach bound, and obstacles beyond it culled from every checker (real FCL, real plans).

The pytest process never loads the native extension: the native engine is
exercised through ``hyperplan plan`` in a subprocess.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from hyperplan.geometry import Shape
from hyperplan.robot.collision import CollisionChecker, Obstacle
from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from hyperplan.robot.reach import MARGIN, geometry_bodies, within_reach
from hyperplan.scene.scene import load_scene
from tests.conftest import ROOT
from tests.faults import FETCH_BOX, cli

ROBOTS = sorted((ROOT / "robots").glob("*.yaml"))


def box_at(name: str, position, size: float = 0.2) -> Obstacle:
    pose = np.eye(4)
    pose[:3, 3] = position
    return Obstacle(name, Shape("box", (size, size, size)), pose)


def far_boxes(n: int, seed: int = 0) -> list[Obstacle]:
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return [box_at(f"far{i}", v * rng.uniform(3.0, 30.0)) for i, v in enumerate(d)]


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda p: p.stem)
def test_the_reach_bound_holds_over_sampled_states(robot):
    model = RobotModel(load_robot(robot))
    bodies = geometry_bodies(model.geometries)
    model.kinematics.set_frames([(link, np.eye(4)) for link, _, _ in bodies])
    q = np.random.default_rng(1).uniform(model.desc.lower, model.desc.upper, size=(3000, model.desc.dof))
    frames = model.kinematics.frames(q)
    farthest = max(float((np.linalg.norm(frames[:, k, :3, :3] @ c + frames[:, k, :3, 3], axis=1) + r).max())
                   for k, (_, c, r) in enumerate(bodies))
    assert farthest <= model.reach
    assert model.reach < farthest * 1.5            # a bound, not a wild one


def test_only_obstacles_wholly_beyond_the_reach_are_dropped():
    reach = RobotModel(load_robot(ROOT / "robots" / "fetch.yaml")).reach
    half_diagonal = np.sqrt(3) * 0.1
    near = box_at("near", [0.8, 0, 0.8])
    grazing = box_at("grazing", [reach + MARGIN + half_diagonal - 1e-6, 0, 0])   # its sphere still reaches
    beyond = box_at("beyond", [reach + MARGIN + half_diagonal + 1e-3, 0, 0])
    # a wall past the reach whose bounding sphere still overlaps it: kept (the bound is conservative)
    big = Obstacle("wall", Shape("box", (1.0, 40.0, 40.0)), box_at("w", [reach + 1.0, 0, 0]).pose)
    assert [o.name for o in within_reach([near, grazing, beyond, big], reach)] == ["near", "grazing", "wall"]


def test_the_python_checker_gives_the_same_verdicts_without_the_far_boxes():
    model = RobotModel(load_robot(ROOT / "robots" / "fetch.yaml"))
    scene = load_scene(ROOT / "scenes" / "box.yaml").obstacles
    crowded = scene + far_boxes(2000)
    culled = model.checker(crowded)
    assert [o.name for o in culled.obstacles] == [o.name for o in scene]
    uncut = CollisionChecker(model.kinematics, model.geometries, model.desc.allowed_pairs, crowded)
    qs = np.random.default_rng(2).uniform(model.desc.lower, model.desc.upper, size=(150, model.desc.dof))
    assert [culled.is_valid(q) for q in qs] == [uncut.is_valid(q) for q in qs]
    # a far box that the robot can reach after all would be kept: the wall at the gripper
    wall = box_at("wall", [0.9, 0.0, 0.9], size=0.3)
    assert "wall" in [o.name for o in model.checker(crowded + [wall]).obstacles]


def _native_built() -> bool:
    return subprocess.run([sys.executable, "-c", "import hyperplan.engines.native.engine"],
                          capture_output=True).returncode == 0


@pytest.mark.parametrize("engine", [pytest.param("native", marks=pytest.mark.skipif(
    not _native_built(), reason="native engine not built")), pytest.param("python", marks=pytest.mark.slow)])
def test_ten_thousand_boxes_out_of_reach_plan_the_same_path_at_the_same_speed(tmp_path, engine):
    lines = ["name: crowded", f"include: {ROOT / 'scenes' / 'box.yaml'}", "objects:"]
    for o in far_boxes(10_000):
        x, y, z = o.pose[:3, 3]
        lines.append(f"  - {{name: {o.name}, box: [0.2, 0.2, 0.2], position: [{x:.4f}, {y:.4f}, {z:.4f}]}}")
    (tmp_path / "crowded.yaml").write_text("\n".join(lines) + "\n")
    text = FETCH_BOX.read_text().replace("../../robots/fetch.yaml", str(ROOT / "robots" / "fetch.yaml"))
    (tmp_path / "crowd.yaml").write_text(text.replace("../box.yaml", "crowded.yaml"))
    results = {}
    for name, path in (("base", FETCH_BOX), ("crowd", tmp_path / "crowd.yaml")):
        proc = cli("plan", path, "--once", "--time", "30", "--json", "--seed", "0", "--engine", engine)
        assert proc.returncode == 0, proc.stderr
        results[name] = json.loads(proc.stdout)
    base, crowd = results["base"], results["crowd"]
    assert crowd["solved"] and crowd["length"] == pytest.approx(base["length"], rel=1e-9)   # the same path
    # before culling: 2.2 s against 0.01 s on the native engine (~235x); now within noise of the base
    assert crowd["time"] < 5 * base["time"] + 0.5, (crowd["time"], base["time"])
