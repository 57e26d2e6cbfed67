"""The octomap representation: covers every obstacle, inflates it by less than a cell."""

import fcl
import numpy as np
import pytest

from hyperplan.errors import UserError
from hyperplan.geometry import Shape, pose_matrix
from hyperplan.robot.collision import Obstacle
from hyperplan.robot.description import load_robot
from hyperplan.robot.model import RobotModel
from hyperplan.scene import octomap as om
from hyperplan.scene.scene import Scene, scene_from_dict
from tests.conftest import ROOT

R = 0.02


@pytest.fixture(scope="module")
def fetch():
    return RobotModel(load_robot(ROOT / "robots" / "fetch.yaml"))


def _scene(*obstacles, octomap=None, offset=None):
    return Scene("t", "t.yaml", list(obstacles), octomap, np.eye(4) if offset is None else offset)


def _robot_distance(model, q, obstacle) -> float:
    """The smallest distance between the robot's link geometries at q and an obstacle."""
    checker = model.checker([])
    frames = checker.kin.frames(np.asarray(q, dtype=float)[None, :])[0]
    obj = fcl.CollisionObject(obstacle.shape.to_fcl(), fcl.Transform(obstacle.pose[:3, :3], obstacle.pose[:3, 3]))
    best = np.inf
    for g, t in zip(model.geometries, frames):
        link = fcl.CollisionObject(g.shape.to_fcl(), fcl.Transform(t[:3, :3], t[:3, 3]))
        best = min(best, fcl.distance(link, obj, fcl.DistanceRequest(), fcl.DistanceResult()))
    return best


def _box_at(centre, size=(0.2, 0.2, 0.2), quat=(0, 0, 0, 1)):
    return Obstacle("box", Shape("box", tuple(size)), pose_matrix(centre, quat))


def _bisect(pred, lo=0.0, hi=1.0):
    """The smallest x in [lo, hi] with pred(x) true (pred monotone: false then true)."""
    for _ in range(30):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if pred(mid) else (mid, hi)
    return hi


CASES = [((1, 0, 0), (0, 0, 0, 1)), ((0, 0, 1), (0, 0, 0, 1)),
         ((1, 0, 0), (0, 0, 0.383, 0.924)), ((0, -1, 0), (0.2, 0.3, 0.1, 0.93))]


@pytest.mark.parametrize("direction,quat", CASES)
def test_a_state_in_collision_with_a_box_collides_with_its_octomap(fetch, direction, quat):
    q = fetch.desc.home
    hand = fetch.end_effector_pose(q[None, :])[0][:3, 3]
    direction = np.asarray(direction, dtype=float)
    # a box moved in from `direction` until it just touches the arm, then 2 mm deeper: a shallow collision
    touch = _bisect(lambda x: fetch.checker([_box_at(hand + direction * x, quat=quat)]).contact(q) is None)
    box = _box_at(hand + direction * (touch - 0.002), quat=quat)
    contact = fetch.checker([box]).contact(q)
    assert contact is not None
    octree = om.scene_octree(_scene(box), R)
    assert fetch.checker([], octree).contact(q) is not None


@pytest.mark.parametrize("direction,quat", CASES)
def test_a_state_5cm_clear_of_a_box_stays_free_at_2cm(fetch, direction, quat):
    q = fetch.desc.home
    hand = fetch.end_effector_pose(q[None, :])[0][:3, 3]
    direction = np.asarray(direction, dtype=float)
    x = _bisect(lambda x: _robot_distance(fetch, q, _box_at(hand + direction * x, quat=quat)) >= 0.05)
    box = _box_at(hand + direction * x, quat=quat)
    assert 0.05 <= _robot_distance(fetch, q, box) < 0.0501
    assert fetch.checker([box]).contact(q) is None
    assert fetch.checker([], om.scene_octree(_scene(box), R)).contact(q) is None


def _cells_cover_points(cells, r, points):
    packed = set(map(tuple, cells.tolist()))
    return all(tuple(k) in packed for k in np.floor(points / r).astype(int).tolist())


@pytest.mark.parametrize("shape,quat", [
    (Shape("box", (0.31, 0.17, 0.05)), (0, 0, 0, 1)),
    (Shape("box", (0.31, 0.17, 0.05)), (0.2, 0.3, 0.1, 0.93)),
    (Shape("cylinder", (0.03, 0.14)), (0, 0.383, 0, 0.924)),
    (Shape("sphere", (0.07,)), (0, 0, 0, 1)),
])
def test_cells_cover_the_shape_and_inflate_it_by_less_than_a_cell(shape, quat):
    pose = pose_matrix([0.513, -0.207, 0.731], quat)
    cells = om.obstacle_cells(shape, pose, R)
    mesh = shape.to_trimesh()
    mesh.apply_transform(pose)
    inside = mesh.sample(4000)                       # surface points
    rng = np.random.default_rng(0)
    lo, hi = mesh.bounds
    cloud = rng.uniform(lo, hi, size=(20000, 3))
    inside = np.concatenate([inside, cloud[mesh.contains(cloud)]])
    assert _cells_cover_points(cells, R, inside)     # covers: every point of the solid is in a cell
    # inflates, by less than a cell: every cell centre is within half a cell diagonal of the shape
    obj = fcl.CollisionObject(shape.to_fcl(), fcl.Transform(pose[:3, :3], pose[:3, 3]))
    probe = fcl.CollisionObject(fcl.Sphere(1e-4), fcl.Transform())
    for k in cells[rng.choice(len(cells), size=min(300, len(cells)), replace=False)]:
        probe.setTranslation((k + 0.5) * R)
        d = fcl.distance(probe, obj, fcl.DistanceRequest(), fcl.DistanceResult())
        assert d <= R * np.sqrt(3) / 2 + 1e-4
    assert len(cells) * R ** 3 > mesh.volume        # slightly larger than the obstacle ...
    assert len(cells) * R ** 3 < 4 * mesh.volume + 1e-3  # ... not a lot


def test_resolution_is_configurable_and_coarser_inflates_more():
    box = _box_at([0.61, 0.03, 0.52], size=(0.3, 0.2, 0.1))
    fine, coarse = om.occupied_cells(_scene(box), 0.01), om.occupied_cells(_scene(box), 0.05)
    assert len(fine) * 0.01 ** 3 < len(coarse) * 0.05 ** 3
    tree = om.scene_octree(_scene(box), 0.05)
    assert isinstance(tree, fcl.OcTree)


def test_grid_aligned_faces_add_no_extra_layer():
    # the box spans exactly 10 x 5 x 2 cells: no cell that merely touches it is occupied
    box = _box_at([0.1, 0.05, 0.02], size=(0.2, 0.1, 0.04))
    assert len(om.occupied_cells(_scene(box), R)) == 10 * 5 * 2


def test_bt_file_named_by_a_scene_is_loaded(tmp_path):
    scene = scene_from_dict({"name": "two", "objects": [
        {"name": "a", "box": [0.3, 0.2, 0.04], "position": [0.7, 0.1, 0.5], "orientation": [0, 0, 0.383, 0.924]},
        {"name": "can", "cylinder": {"radius": 0.03, "length": 0.14}, "position": [0.8, 0, 0.6]}]},
        tmp_path / "two.yaml")
    bt = om.write_bt(scene, R, tmp_path / "box.bt")
    assert bt.read_bytes().startswith(om.BT_HEADER)
    cells = om.occupied_cells(scene, R)
    only_bt = scene_from_dict({"name": "bt", "octomap": "box.bt"}, tmp_path / "s.yaml")
    assert only_bt.octomap is not None and not only_bt.obstacles
    assert np.array_equal(om.occupied_cells(only_bt, R), cells)
    # the .bt is in the scene frame: a base offset moves it
    moved = scene_from_dict({"name": "bt", "octomap": "box.bt",
                             "base_offset": {"position": [0.2, 0.0, -0.1]}}, tmp_path / "s.yaml")
    assert np.array_equal(om.occupied_cells(moved, R), cells + [10, 0, -5])
    # a quarter turn about z maps the grid onto itself: (x, y) -> (-y - 1, x)
    turned = scene_from_dict({"name": "bt", "octomap": "box.bt",
                              "base_offset": {"orientation": [0, 0, 0.7071067811865476, 0.7071067811865476]}},
                             tmp_path / "s.yaml")
    expected = np.stack([-cells[:, 1] - 1, cells[:, 0], cells[:, 2]], axis=1)
    got = om.occupied_cells(turned, R)
    assert {tuple(k) for k in got.tolist()} == {tuple(k) for k in expected.tolist()}
    # mesh objects and the .bt together: the union
    both = scene_from_dict({"name": "bt", "octomap": "box.bt",
                            "objects": [{"name": "b", "box": [0.1, 0.1, 0.1], "position": [2, 2, 2]}]},
                           tmp_path / "s.yaml")
    assert len(om.occupied_cells(both, R)) == len(cells) + 6 ** 3


def test_octomap_of_the_box_scene_keeps_the_problem_solvable_state_free(fetch):
    from hyperplan.engines.python import PythonEngine
    engine = PythonEngine()
    prep = engine.prepare(str(ROOT / "scenes" / "problems" / "fetch_box.yaml"), "octomap", R)
    assert prep.start_contact is None and prep.goal_contact is None
    mesh = engine.prepare(str(ROOT / "scenes" / "problems" / "fetch_box.yaml"), "mesh", R)
    rng = np.random.default_rng(1)
    desc = prep.problem.robot
    qs = rng.uniform(desc.lower, desc.upper, size=(150, desc.dof))
    for q in qs:   # the octomap never frees a state the meshes block
        if not mesh.world.is_valid(q):
            assert not prep.world.is_valid(q)


def test_bad_inputs_are_user_errors(tmp_path):
    with pytest.raises(UserError, match="octomap_resolution"):
        om.scene_octree(_scene(), 0.0)
    bad = tmp_path / "x.bt"
    bad.write_bytes(b"not an octomap")
    with pytest.raises(UserError, match="x.bt"):
        om.occupied_cells(_scene(octomap=bad), R)
