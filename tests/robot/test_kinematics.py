import numpy as np
import pytest
import yourdfpy

from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from tests.conftest import ROOT


@pytest.mark.parametrize("robot", ["fetch", "baxter_left", "baxter_right"])
def test_fk_matches_yourdfpy(robot):
    desc = load_robot(ROOT / "robots" / f"{robot}.yaml")
    model = RobotModel(desc)
    ref = yourdfpy.URDF.load(str(desc.urdf_path), load_meshes=False, build_scene_graph=True,
                             load_collision_meshes=False)
    rng = np.random.default_rng(7)
    links = [link.name for link in desc.urdf.robot.links]
    qs = rng.uniform(desc.lower, desc.upper, size=(25, desc.dof))
    worst = 0.0
    for q in qs:
        cfg = dict(zip(desc.joints, q))
        cfg.update(desc.other_joints)
        ref.update_cfg(cfg)
        ours = {link: model.kinematics.link_transform(q, link)[0] for link in links}
        for link in links:
            worst = max(worst, float(np.abs(ref.get_transform(link, ref.base_link) - ours[link]).max()))
    assert worst < 1e-9


def test_batched_fk_equals_one_by_one():
    desc = load_robot(ROOT / "robots" / "fetch.yaml")
    model = RobotModel(desc)
    qs = np.random.default_rng(1).uniform(desc.lower, desc.upper, size=(50, desc.dof))
    batch = model.end_effector_pose(qs)
    single = np.array([model.end_effector_pose(q)[0] for q in qs])
    np.testing.assert_allclose(batch, single, atol=1e-12)


def test_fetch_description():
    desc = load_robot(ROOT / "robots" / "fetch.yaml")
    assert desc.joints[0] == "torso_lift_joint" and desc.dof == 8
    # continuous roll joints get exactly +-pi, so published goals at +-pi are inside
    i = desc.joints.index("wrist_roll_joint")
    assert desc.upper[i] == np.pi and desc.lower[i] == -np.pi
    assert len(desc.allowed_pairs) > 100  # read from the SRDF
