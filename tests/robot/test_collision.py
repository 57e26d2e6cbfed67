import numpy as np
import pytest

from hyperplan.problems.problem import load_problem
from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from hyperplan.scene.scene import load_scene
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def fetch():
    return RobotModel(load_robot(ROOT / "robots" / "fetch.yaml"))


def test_home_valid_in_empty_scene(fetch):
    checker = fetch.checker(load_scene(ROOT / "scenes" / "empty.yaml").obstacles)
    assert checker.is_valid(fetch.desc.home)


def test_arm_through_box_wall_is_invalid(fetch):
    scene = load_scene(ROOT / "scenes" / "box.yaml")
    checker = fetch.checker(scene.obstacles)
    # arm stretched straight ahead at box height: passes through side_front and the can
    q = np.array([0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    assert not fetch.checker([]).contact(q)
    assert checker.contact(q) is not None
    assert "side_front" in checker.contact(q) or "Can1" in checker.contact(q)


def test_self_collision_detected(fetch):
    checker = fetch.checker([])
    # elbow folded fully back brings the forearm into the upper arm / shoulder
    rng = np.random.default_rng(0)
    qs = rng.uniform(fetch.desc.lower, fetch.desc.upper, size=(300, fetch.desc.dof))
    verdicts = [checker.is_valid(q) for q in qs]
    assert 0.3 < np.mean(verdicts) < 0.99  # some random states self-collide, most do not


def test_sphere_broadphase_never_misses(fetch):
    """The NumPy pre-filter must not change any verdict: compare with all pairs through FCL."""
    import fcl
    scene = load_scene(ROOT / "scenes" / "box.yaml")
    checker = fetch.checker(scene.obstacles)
    desc = fetch.desc
    rng = np.random.default_rng(3)
    req = fcl.CollisionRequest()
    for q in rng.uniform(desc.lower, desc.upper, size=(150, desc.dof)):
        frames = checker.kin.frames(q[None])[0]
        for obj, t in zip(checker._robot_objs, frames):
            obj.setTransform(fcl.Transform(t[:3, :3], t[:3, 3]))
        brute = any(fcl.collide(checker._robot_objs[i], o, req, fcl.CollisionResult())
                    for i in checker._moving for o in checker._obs_objs)
        brute = brute or any(fcl.collide(checker._robot_objs[i], checker._robot_objs[j], req, fcl.CollisionResult())
                             for i, j in checker._self_pairs)
        assert checker.is_valid(q) == (not brute)


@pytest.mark.parametrize("name", ["fetch_box", "fetch_table", "fetch_shelf", "baxter_table"])
def test_shipped_problems_valid(name):
    problem = load_problem(ROOT / "scenes" / "problems" / f"{name}.yaml")
    checker = RobotModel(problem.robot, problem.other_joints).checker(problem.scene.obstacles)
    assert checker.contact(problem.start) is None
    assert checker.contact(problem.goal) is None
