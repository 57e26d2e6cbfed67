"""Class files: the five classes load, the placement convention, errors name file and field."""

import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.geometry import pose_matrix
from hyperplan.problems.classes import available_classes, grasp_target, load_class
from hyperplan.scene.scene import scene_from_dict

CLASSES = ["box", "narrow", "shelf", "table", "tall"]


def test_the_five_classes_load_with_both_robots():
    assert set(CLASSES) <= set(available_classes())
    for name in CLASSES:
        c = load_class(name)
        assert set(c.robots) == {"fetch", "baxter"}
        assert np.allclose(c.robots["fetch"].base_offset, np.eye(4))
        assert np.allclose(c.robots["fetch"].ee_offset, np.eye(4))
    assert load_class("box").robots["baxter"].robot.name == "baxter_right.yaml"
    assert all(load_class(n).robots["baxter"].robot.name == "baxter_left.yaml" for n in CLASSES if n != "box")


def test_baxter_front_grasp_matches_the_published_goals():
    # MBM's published Baxter goals put the gripper 0.05 m past and 0.05 m above the
    # can centre, gripper z pointing forward: object * grasp * ee_offset^-1.
    c = load_class("tall")
    can = pose_matrix([0.9, 0.1, 1.08])
    t = grasp_target(can, c.grasp_offset, c.robots["baxter"].ee_offset)
    assert np.allclose(t[:3, 3], [0.95, 0.1, 1.13], atol=1e-3)
    assert np.allclose(t[:3, 2], [1, 0, 0], atol=1e-3)
    # Baxter's box top-down grasp: gripper 0.10 m above the can, pointing down
    b = load_class("box")
    t = grasp_target(pose_matrix([0.8, 0, 0.55]), b.grasp_offset, b.robots["baxter"].ee_offset)
    assert np.allclose(t[:3, 3], [0.8, 0, 0.65], atol=1e-3)
    assert np.allclose(t[:3, 2], [0, 0, -1], atol=1e-3)


def test_sample_places_objects_in_the_robot_frame():
    c = load_class("shelf")
    p = c.placement("baxter")
    rng = np.random.default_rng(3)
    s = c.sample(rng, p)
    scene = scene_from_dict({"name": "x", "base_offset": s.base_offset, "objects": s.objects}, "x.yaml")
    shelf = next(o for o in scene.obstacles if o.name == "shelf_bottom")
    # whole-scene yaw turns about the robot's origin: distance to it is kept (x, y +-0.1 only)
    nominal = np.linalg.norm([1 + 0.4, 0])
    assert abs(np.linalg.norm(shelf.pose[:2, 3]) - nominal) <= 0.1 * np.sqrt(2) + 1e-6
    assert -0.7 + 1 - 0.4 - 1e-6 <= shelf.pose[2, 3] <= -0.7 + 1 + 0.4 + 1e-6
    assert s.target == "Can3"
    # same stream, same sample
    again = c.sample(np.random.default_rng(3), p)
    assert again.objects == s.objects and again.base_offset == s.base_offset


def _write(tmp_path, text):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    return p


BASE = """
name: t
objects:
  - {name: Can1, cylinder: {radius: 0.03, length: 0.14}, position: [0.8, 0, 0.55]}
grasp: {objects: [Can1]}
robots:
  fetch: {robot: ROBOT}
"""


@pytest.mark.parametrize("change, field", [
    (("grasp: {objects: [Can1]}", "grasp: {objects: [Can9]}"), "grasp.objects"),
    (("name: t", "name: t\nvariation: {objects: [{names: [Nope]}]}"), "variation.objects[0].names"),
    (("name: t", "name: t\nvariation: {scene: {position: [-1, 0, 0]}}"), "variation.scene.position"),
    (("fetch: {robot: ROBOT}", "fetch: {robot: missing.yaml}"), "robots.fetch.robot"),
    (("name: t", "name: t\ncolour: red"), None),
])
def test_errors_name_the_field(tmp_path, root, change, field):
    text = BASE.replace(*change).replace("ROBOT", str(root / "robots" / "fetch.yaml"))
    p = _write(tmp_path, text)
    with pytest.raises(UserError) as e:
        load_class(p)
    assert str(p) in str(e.value)
    if field:
        assert e.value.field == field


def test_unknown_class_lists_the_classes():
    with pytest.raises(UserError, match="box"):
        load_class("kitchen")
    with pytest.raises(UserError, match="no placement for robot 'panda'"):
        load_class("box").placement("panda")
