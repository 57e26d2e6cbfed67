import textwrap

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.problems.problem import load_problem
from hyperplan.scene.moveit import read_request
from hyperplan.scene.scene import load_scene
from tests.conftest import ROOT

SCENE = """
name: ''
world:
  collision_objects:
    - header: {frame_id: base_link}
      id: Can1
      primitives:
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - position: [0.8, 0.1, 0.6]
          orientation: [0, 0, 0.7071068, 0.7071068]
    - header: {frame_id: base_link}
      id: base
      primitives:
        - {type: box, dimensions: [0.7, 0.7, 0.04]}
      primitive_poses:
        - {position: [0.8, 0, 0.44], orientation: [0, 0, 0, 1]}
"""

REQUEST = """
group_name: arm_with_torso
start_state:
  joint_state:
    name: [l_wheel_joint, torso_lift_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint,
           elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint]
    position: [0, 0.1, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05]
goal_constraints:
  - joint_constraints:
      - {joint_name: torso_lift_joint, position: 0.3}
      - {joint_name: shoulder_pan_joint, position: 0.5}
      - {joint_name: shoulder_lift_joint, position: -0.1}
      - {joint_name: upperarm_roll_joint, position: -3.141592653589793}
      - {joint_name: elbow_flex_joint, position: -0.5}
      - {joint_name: forearm_roll_joint, position: 0.0}
      - {joint_name: wrist_flex_joint, position: -1.1}
      - {joint_name: wrist_roll_joint, position: 3.141592653589793}
"""


def test_planning_scene(tmp_path):
    p = tmp_path / "scene.yaml"
    p.write_text(SCENE)
    scene = load_scene(p)
    names = [o.name for o in scene.obstacles]
    assert names == ["Can1", "base"]
    can = scene.obstacles[0]
    # MoveIt cylinders are [height, radius]; ours (radius, length)
    assert can.shape.kind == "cylinder" and can.shape.size == (0.03, 0.14)
    np.testing.assert_allclose(can.pose[:3, 3], [0.8, 0.1, 0.6])
    np.testing.assert_allclose(can.pose[:3, 0], [0, 1, 0], atol=1e-6)  # 90 degrees about z


def test_request_and_problem(tmp_path):
    (tmp_path / "scene.yaml").write_text(SCENE)
    (tmp_path / "request.yaml").write_text(REQUEST)
    (tmp_path / "problem.yaml").write_text(
        f"robot: {ROOT / 'robots' / 'fetch.yaml'}\nscene: scene.yaml\nrequest: request.yaml\n")
    req = read_request(tmp_path / "request.yaml")
    assert req["goal"]["torso_lift_joint"] == 0.3
    problem = load_problem(tmp_path / "problem.yaml")
    np.testing.assert_allclose(problem.start, [0.1, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0])
    # goals at exactly +-pi on continuous joints are inside the bounds (the published-problem trap)
    assert problem.goal[3] == pytest.approx(-np.pi) and problem.goal[7] == pytest.approx(np.pi)
    # wheels are movable joints of the real robot but not of this URDF: ignored with a note
    assert any("l_wheel_joint" in n for n in problem.notes)


def test_bad_primitive_is_named(tmp_path):
    p = tmp_path / "scene.yaml"
    p.write_text(SCENE.replace("dimensions: [0.7, 0.7, 0.04]", "dimensions: [0.7, 0.7]"))
    with pytest.raises(UserError, match=r"world.collision_objects\[1\].primitives\[0\].dimensions: a box needs 3"):
        load_scene(p)


def test_our_scene_errors(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("objects:\n  - {name: a, box: [1, 1], position: [0, 0, 0]}\n")
    with pytest.raises(UserError, match=r"objects\[0\].box: expected 3 numbers, got 2"):
        load_scene(p)
    p.write_text("objects:\n  - {name: a, position: [0, 0, 0]}\n")
    with pytest.raises(UserError, match=r"give exactly one of box, cylinder, sphere, mesh"):
        load_scene(p)
    p.write_text("objects: [\n")
    with pytest.raises(UserError, match=r"s.yaml: not valid YAML"):
        load_scene(p)


def test_problem_joint_errors(tmp_path):
    (tmp_path / "p.yaml").write_text(textwrap.dedent(f"""
        robot: {ROOT / 'robots' / 'fetch.yaml'}
        scene: {ROOT / 'scenes' / 'empty.yaml'}
        start: home
        goal: {{torso_lift_joint: 0.1, elbow_joint: 1.0}}
    """))
    with pytest.raises(UserError, match=r"goal: 'elbow_joint' is not a movable joint of fetch"):
        load_problem(tmp_path / "p.yaml")
    (tmp_path / "p.yaml").write_text(textwrap.dedent(f"""
        robot: {ROOT / 'robots' / 'fetch.yaml'}
        scene: {ROOT / 'scenes' / 'empty.yaml'}
        start: home
        goal: [0.5, 0, 0, 0, 0, 0, 0, 0]
    """))
    with pytest.raises(UserError, match=r"goal: torso_lift_joint = 0.5 is outside its limits \[0, 0.38615\]"):
        load_problem(tmp_path / "p.yaml")
