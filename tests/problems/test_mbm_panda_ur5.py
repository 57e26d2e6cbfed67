"""Panda and UR5, the other two robots VAMP has code for: robot files, import-mbm, a real plan."""

import json

import numpy as np
import pytest

from hyperplan.cli import main
from hyperplan.problems.problem import load_problem
from hyperplan.problems.check import ProblemChecker
from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from tests.conftest import ROOT

#: joint order of VAMP's generated models (vamp/robots/{panda,ur5}.hh in the vamp-planner 0.6.4 sdist)
VAMP_JOINTS = {
    "panda": ["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5",
              "panda_joint6", "panda_joint7"],
    "ur5": ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
            "wrist_2_joint", "wrist_3_joint"],
}


@pytest.mark.parametrize("robot", ["panda", "ur5"])
def test_robot_file_plans_vamps_joints_and_home_is_free(robot):
    desc = load_robot(ROOT / "robots" / f"{robot}.yaml")
    assert desc.joints == VAMP_JOINTS[robot]
    assert desc.in_bounds(desc.home)
    checker = RobotModel(desc, desc.other_joints).checker([])
    assert checker.contact(desc.home) is None
    # the SRDF's pairs are what makes home free: without them adjacent links touch
    assert len(desc.allowed_pairs) > 20


@pytest.mark.parametrize("robot, n_obstacles", [("panda", 7), ("ur5", 7)])
def test_box_problems_import_load_and_are_valid(tmp_path, capsys, robot, n_obstacles):
    out = tmp_path / "mbm"
    assert main(["problems", "import-mbm", "--robot", robot, "--class", "box", "--limit", "3",
                 "--output", str(out), "--check"]) == 0
    assert capsys.readouterr().out.strip() == f"box: 3 problems in {out / 'box'} (3 valid at start and goal for us)"
    files = sorted((out / "box").glob("problem*.yaml"))
    assert [f.name for f in files] == ["problem0001.yaml", "problem0002.yaml", "problem0003.yaml"]
    checker = ProblemChecker()
    for f in files:
        prob = load_problem(f)
        assert prob.robot.name == robot and prob.robot.joints == VAMP_JOINTS[robot]
        assert np.allclose(prob.start, prob.robot.home, atol=1e-3)   # MBM's box problems start at home
        assert len(prob.scene.obstacles) == n_obstacles               # Can1 + the box's six boards
        assert checker.check(prob) is None


def test_import_reports_the_valid_count(tmp_path, capsys):
    assert main(["problems", "import-mbm", "--robot", "ur5", "--class", "table", "--limit", "2",
                 "--output", str(tmp_path), "--check"]) == 0
    assert capsys.readouterr().out.strip() == (
        f"table: 2 problems in {tmp_path / 'table'} (2 valid at start and goal for us)")


def test_rrtconnect_solves_an_imported_panda_problem_on_meshes(tmp_path, capsys):
    out = tmp_path / "mbm"
    assert main(["problems", "import-mbm", "--robot", "panda", "--class", "box", "--limit", "1",
                 "--output", str(out)]) == 0
    capsys.readouterr()
    problem = out / "box" / "problem0001.yaml"
    assert main(["plan", str(problem), "--time", "10", "--once", "--validate", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["planner"] == "RRTConnect" and summary["collision"] == "mesh"
    s = summary["problems"]["mbm-panda-box-0001"]
    assert s["solved"] == 1 and s["statuses"] == {"exact": 1} and s["invalid_paths"] == 0
