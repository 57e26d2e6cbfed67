"""The shipped sets (scenes/generated/<robot>/<class>/): complete, valid, goals on their grasp targets."""

from pathlib import Path

import pytest

from hyperplan.problems.ik import pose_error
from hyperplan.problems.problem import load_problem
from hyperplan.problems.classes import grasp_target, load_class
from hyperplan.robot.model import RobotModel
from hyperplan.yamlio import load_yaml

ROOT = Path(__file__).resolve().parents[2]
GENERATED = ROOT / "scenes" / "generated"
ROBOTS = ("fetch", "baxter")
CLASSES = ("box", "shelf", "table", "tall", "narrow")
SETS = sorted(p.parent for p in GENERATED.glob("*/*/manifest.yaml"))


def test_every_robot_and_class_is_shipped():
    shipped = {(p.parent.name, p.name) for p in SETS}
    missing = [f"{r}/{c}" for r in ROBOTS for c in CLASSES if (r, c) not in shipped]
    assert not missing, f"no generated set for {', '.join(missing)}"


@pytest.mark.parametrize("folder", SETS, ids=[f"{p.parent.name}-{p.name}" for p in SETS])
def test_instances_are_valid_and_reach_the_target(folder):
    m = load_yaml(folder / "manifest.yaml")
    assert m["robot"] == folder.parent.name and m["class"] == folder.name
    assert len(m["instances"]) == m["count"] == 20
    assert "--seed" in m["command"] and (folder / "README.md").exists()
    cls = load_class(folder.name)
    placement = cls.placement(m["robot"])
    model = None
    for inst in m["instances"]:
        prob = load_problem(folder / inst["problem"])
        assert prob.robot.file == str(placement.robot) or Path(prob.robot.file).resolve() == placement.robot
        model = model or RobotModel(prob.robot)
        checker = model.checker(prob.scene.obstacles)
        assert checker.contact(prob.start) is None, f"{inst['problem']}: start: {checker.contact(prob.start)}"
        assert checker.contact(prob.goal) is None, f"{inst['problem']}: goal: {checker.contact(prob.goal)}"
        assert prob.robot.in_bounds(prob.start) and prob.robot.in_bounds(prob.goal)
        obj = next(o for o in prob.scene.obstacles if o.name == inst["target"])
        assert inst["target"] in placement.grasp_objects
        target = grasp_target(obj.pose, cls.grasp_offset, placement.ee_offset)
        dp, dr = pose_error(model.end_effector_pose(prob.goal)[0], target)
        assert dp <= cls.position_tolerance, f"{inst['problem']}: end effector {dp:.4f} m off"
        assert dr <= cls.orientation_tolerance, f"{inst['problem']}: end effector {dr:.4f} rad off"
