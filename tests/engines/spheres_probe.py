"""Helper process for tests/engines/test_native_spheres.py (one engine per process, as native_probe.py).

    python tests/engines/spheres_probe.py COMMAND '<json arguments>'

prints one JSON object on its last line of stdout. Commands:
- ``agreement``: spheres against meshes on uniform and near-boundary states
  of one robot and scene: false free, false collision, the home state;
- ``octree``: the same against an octree (sphere robot vs mesh robot, same octree);
- ``oracle``: pure-sphere verdicts (hits not confirmed) against the same
  spheres tested one by one in NumPy, so the engine's culling (link bounds,
  clusters, bounding boxes) is checked to drop no touching pair;
- ``plan``: jobs with ``collision: spheres`` through the native engine.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def _compare(mesh, spheres, states) -> dict:
    truth = mesh.is_valid_many(states)
    verdict = spheres.is_valid_many(states)
    return {"n": int(len(states)), "mesh_free": int(truth.sum()),
            "false_free": int((verdict & ~truth).sum()), "false_collision": int((~verdict & truth).sum())}


def agreement(args):
    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import near_states, sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.spheres import robot_spheres
    from hyperplan.scene.scene import load_scene

    desc = load_robot(ROOT / args["robot"])
    robot = _native.Robot(**robot_arrays(desc))
    obstacles = obstacle_dicts(load_scene(ROOT / args["scene"]).obstacles)
    mesh = _native.World(robot, obstacles)
    model = robot_spheres(desc, args.get("source", "auto"))
    confirm = args.get("confirm", True)
    spheres = _native.World(robot, obstacles, spheres=sphere_arrays(desc, model, confirm=confirm))
    rng = np.random.default_rng(args.get("seed", 0))
    uniform = rng.uniform(desc.lower, desc.upper, size=(args["n"], desc.dof))
    near = near_states(mesh, desc.lower, desc.upper, args["n"], rng)
    return {"source": model.source, "n_spheres": spheres.n_spheres, "uniform": _compare(mesh, spheres, uniform),
            "near": _compare(mesh, spheres, near), "home": spheres.contact(desc.home),
            "home_mesh": mesh.contact(desc.home), "static": list(spheres.static_collisions)}


def octree(args):
    from native_probe import octree_data

    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.spheres import near_states, sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.spheres import robot_spheres

    desc = load_robot(ROOT / args["robot"])
    res = args["resolution"]
    pts = [(x, y, 0.7) for x in np.arange(0.5, 1.0, 0.04) for y in np.arange(-0.4, 0.4, 0.04)]
    pts += [(0.4, -0.5, z) for z in np.arange(0.2, 1.4, 0.04)]
    data, _ = octree_data(pts, res, depth=args.get("depth", 16))
    robot = _native.Robot(**robot_arrays(desc))
    mesh = _native.World(robot, [], data, res)
    spheres = _native.World(robot, [], data, res,
                            spheres=sphere_arrays(desc, robot_spheres(desc), confirm=args.get("confirm", True)))
    rng = np.random.default_rng(args.get("seed", 0))
    uniform = rng.uniform(desc.lower, desc.upper, size=(args["n"], desc.dof))
    near = near_states(mesh, desc.lower, desc.upper, args["n"], rng)
    contact = next((spheres.contact(q) for q in uniform if spheres.contact(q) and "octomap" in spheres.contact(q)),
                   None)
    return {"uniform": _compare(mesh, spheres, uniform), "near": _compare(mesh, spheres, near),
            "octomap_contact": contact}


def _sphere_verdicts(arrays: dict, kin, obstacles, states: np.ndarray) -> np.ndarray:
    """Free (True) or not per state, as the engine decides without confirmation, every sphere tested:
    a link touches an obstacle (or another link) when its spheres do and, if it has fine spheres,
    those do too (each side of a pair its fine spheres where it has them, else its spheres); or
    a moving link touches an obstacle when its inner spheres do, and another link when its spheres
    and its inner spheres do (sure collisions)."""
    from scipy.spatial.distance import cdist

    anchors = kin.anchors(states)                       # (N, J + 1, 4, 4), the last the root
    groups = arrays["groups"]

    def world(g, key):
        m = anchors[:, g["anchor"]]                     # anchor -1: the root (the last entry)
        c = np.asarray(g.get(key, np.zeros((0, 3))), dtype=float).reshape(-1, 3)
        return np.einsum("nij,sj->nsi", m[:, :3, :3], c) + m[:, None, :3, 3]

    def radii(g, key):
        return np.asarray(g.get(key, np.zeros(0)), dtype=float)

    def has_fine(g):
        return len(radii(g, "fine_radii")) > 0

    hit = np.zeros(len(states), dtype=bool)

    def obstacle_hit(o, g, key, rkey):
        inv = np.linalg.inv(o.pose)
        size = np.asarray(o.shape.size, dtype=float)
        p = world(g, key) @ inv[:3, :3].T + inv[:3, 3]  # obstacle frame
        if o.shape.kind == "box":
            d = np.linalg.norm(np.maximum(np.abs(p) - size / 2, 0.0), axis=-1)
        elif o.shape.kind == "cylinder":
            dr = np.maximum(np.linalg.norm(p[..., :2], axis=-1) - size[0], 0.0)
            dz = np.maximum(np.abs(p[..., 2]) - size[1] / 2, 0.0)
            d = np.hypot(dr, dz)
        elif o.shape.kind == "sphere":
            d = np.maximum(np.linalg.norm(p, axis=-1) - size[0], 0.0)
        else:
            raise ValueError(f"oracle: no closed form for {o.shape.kind}")
        return np.any(d <= radii(g, rkey), axis=1)

    def pair_hit(a, ka, b, kb, only=None):
        """Do the spheres ka of link a touch the spheres kb of link b? In the states ``only`` (a mask;
        the others False) one state at a time, as the fine sets are too big for one array."""
        ra, rb = radii(a, ka.replace("centres", "radii")), radii(b, kb.replace("centres", "radii"))
        wa, wb = world(a, ka), world(b, kb)
        if only is None:
            d = np.linalg.norm(wa[:, :, None, :] - wb[:, None, :, :], axis=-1)
            return np.any(d <= ra[:, None] + rb[None, :], axis=(1, 2))
        out = np.zeros(len(states), dtype=bool)
        for i in np.flatnonzero(only):
            out[i] = (cdist(wa[i], wb[i]) <= ra[:, None] + rb[None, :]).any()
        return out

    for o in obstacles:
        for g in groups:
            touch = obstacle_hit(o, g, "centres", "radii")
            if has_fine(g):
                touch &= obstacle_hit(o, g, "fine_centres", "fine_radii")
            if g["anchor"] >= 0:  # (a link on the root's body is decided once, by its spheres)
                touch |= obstacle_hit(o, g, "inner_centres", "inner_radii")
            hit |= touch
    for a, b in arrays["self_pairs"]:
        ga, gb = groups[a], groups[b]
        touch = pair_hit(ga, "centres", gb, "centres")
        settled = pair_hit(ga, "inner_centres", gb, "inner_centres")
        if has_fine(ga) or has_fine(gb):
            settled |= pair_hit(ga, "fine_centres" if has_fine(ga) else "centres",
                                gb, "fine_centres" if has_fine(gb) else "centres", only=touch & ~settled)
        else:
            settled[:] = True
        hit |= touch & settled
    return ~hit


def oracle(args):
    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import near_states, sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.kinematics import Kinematics
    from hyperplan.robot.spheres import robot_spheres
    from hyperplan.scene.scene import load_scene

    desc = load_robot(ROOT / args["robot"])
    robot = _native.Robot(**robot_arrays(desc))
    obstacles = load_scene(ROOT / args["scene"]).obstacles
    arrays = sphere_arrays(desc, robot_spheres(desc), confirm=False)
    spheres = _native.World(robot, obstacle_dicts(obstacles), spheres=arrays)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, dict(desc.other_joints))
    rng = np.random.default_rng(args.get("seed", 0))
    uniform = rng.uniform(desc.lower, desc.upper, size=(args["n"], desc.dof))
    near = near_states(spheres, desc.lower, desc.upper, args["n"], rng)  # the spheres' own boundary
    out = {}
    for kind, states in (("uniform", uniform), ("near", near)):
        mine = spheres.is_valid_many(states)
        ref = np.concatenate([_sphere_verdicts(arrays, kin, obstacles, states[i:i + 200])
                              for i in range(0, len(states), 200)])
        out[kind] = {"n": int(len(states)), "free": int(ref.sum()), "disagree": int((mine != ref).sum())}
    return out


def plan(args):
    from hyperplan.engines.native import NativeEngine
    from hyperplan.planning.job import PlanningJob

    engine = NativeEngine()
    out = []
    for job in args["jobs"]:
        job = dict(job)
        job["problems"] = [str(ROOT / p) for p in job["problems"]]
        out.append([r.to_dict() for r in engine.run(PlanningJob(**job))])
    return {"jobs": out}


COMMANDS = {"agreement": agreement, "octree": octree, "oracle": oracle, "plan": plan}

if __name__ == "__main__":
    result = COMMANDS[sys.argv[1]](json.loads(sys.argv[2]) if len(sys.argv) > 2 else {})
    sys.stdout.write("\n" + json.dumps(result) + "\n")
    sys.stdout.flush()
