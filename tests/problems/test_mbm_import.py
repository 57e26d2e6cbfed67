"""import-mbm: the published MotionBenchMaker problems become loadable problem files."""

import numpy as np
import pytest

from hyperplan.cli import main
from hyperplan.problems.problem import load_problem
from hyperplan.robot.model import RobotModel
from hyperplan.yamlio import load_yaml


def test_fetch_box_problems_load_and_are_valid(tmp_path, capsys):
    out = tmp_path / "mbm"
    assert main(["problems", "import-mbm", "--robot", "fetch", "--class", "box", "--limit", "3",
                 "--output", str(out)]) == 0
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
                 "--limit", "2", "--output", str(out)]) == 0
    assert (out / "baxter_both_arms.yaml").exists()
    prob = load_problem(out / "bookshelf_tall_both_arms_easy" / "problem0001.yaml")
    assert prob.robot.group == "both_arms" and prob.robot.dof == 14


def test_unknown_set_is_a_user_error(tmp_path, capsys):
    assert main(["problems", "import-mbm", "--robot", "fetch", "--class", "kitchen", "--output", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "no published set 'kitchen'" in err and "box" in err


#: the published Fetch problems whose start or goal collides with the cached (VAMP) collision model
VAMP_INVALID = {"shelf": [38, 81, 84, 88], "table": [56, 70], "table_under_pick": [5, 8, 18],
                "tall": [3, 24, 29, 75, 82]}


def test_fetch_mbm_robot_file_matches_mbm_validity(tmp_path):
    from hyperplan.problems.check import ProblemChecker
    from hyperplan.problems.mbm_import import import_mbm
    from tests.conftest import ROOT
    vamp, mbm = ProblemChecker(), ProblemChecker()
    for name, bad in VAMP_INVALID.items():
        import_mbm("fetch", tmp_path, class_name=name)
        for i in [*bad, bad[0] + 1]:   # the known ones and a valid neighbour
            path = tmp_path / name / f"problem{i:04d}.yaml"
            invalid = vamp.check(load_problem(path))
            assert (invalid is not None) == (i in bad), (path, invalid)
            if invalid:
                assert "head_pan_link" in invalid.reason or "torso_lift_link_collision_2" in invalid.reason
            assert mbm.check(load_problem(path, robot_override=ROOT / "robots" / "fetch_mbm.yaml")) is None, path


@pytest.mark.slow
def test_all_700_published_fetch_problems_are_valid_for_fetch_mbm(tmp_path):
    from hyperplan.problems.mbm_import import import_mbm
    from tests.conftest import ROOT
    summary = import_mbm("fetch", tmp_path, robot_file=str(ROOT / "robots" / "fetch_mbm.yaml"), check=True)
    assert sum(v["count"] for v in summary.values()) == 700
    assert {k: v["valid"] for k, v in summary.items()} == {k: v["count"] for k, v in summary.items()}
