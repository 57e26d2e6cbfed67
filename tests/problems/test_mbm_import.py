"""import-mbm: the published MotionBenchMaker problems become loadable problem files."""

import numpy as np
import pytest

from hyperplan.cli import main
from hyperplan.problem import load_problem
from hyperplan.robot.model import RobotModel
from hyperplan.yamlio import load_yaml


def test_fetch_box_problems_load_and_are_valid(tmp_path, capsys):
    out = tmp_path / "mbm"
    assert main(["problems", "import-mbm", "--robot", "fetch", "--class", "box", "--limit", "3",
                 "--out", str(out)]) == 0
    assert "box: 3 problems" in capsys.readouterr().out
    files = sorted((out / "box").glob("problem*.yaml"))
    assert [f.name for f in files] == ["problem0001.yaml", "problem0002.yaml", "problem0003.yaml"]
    for f in files:
        data = load_yaml(f)
        assert data["request"].startswith("request") and data["scene"].startswith("scene")
        prob = load_problem(f)
        assert prob.robot.name == "fetch" and prob.robot.dof == 8
        assert np.allclose(prob.start, prob.robot.home, atol=1e-3)  # MBM starts at home
        assert len(prob.scene.obstacles) == 7  # Can1 + the box's six boards
        checker = RobotModel(prob.robot, prob.other_joints).checker(prob.scene.obstacles)
        assert checker.is_valid(prob.start) and checker.is_valid(prob.goal)


def test_baxter_sets_plan_both_arms(tmp_path):
    out = tmp_path / "mbm"
    assert main(["problems", "import-mbm", "--robot", "baxter", "--class", "bookshelf_tall_both_arms_easy",
                 "--limit", "2", "--out", str(out)]) == 0
    assert (out / "baxter_both_arms.yaml").exists()
    prob = load_problem(out / "bookshelf_tall_both_arms_easy" / "problem0001.yaml")
    assert prob.robot.group == "both_arms" and prob.robot.dof == 14


def test_unknown_set_is_a_user_error(tmp_path, capsys):
    assert main(["problems", "import-mbm", "--robot", "fetch", "--class", "kitchen", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "no published set 'kitchen'" in err and "box" in err
