"""Validity checks per second for Fetch in the Box scene plus N boxes out of its reach, with and without
culling the obstacles by the robot's reach (hyperplan/robot/reach.py), in this one process.

    python benchmarks/scene_reach.py [--boxes 10000] [--states 4000] [--seed 0]

The boxes (0.2 m cubes) lie 3 to 30 m from the base, beyond Fetch's reach
bound (2.3 m): no state touches them. Three worlds of the native engine
check the same states (uniform in the joint limits, and on straight
segments between valid ones): the Box scene alone (the reference), the Box
scene plus the boxes with every obstacle kept (as before culling), and the
same scene as the engine now builds it (culled). It prints each rate, the
ratio culled / uncut and culled / reference, and checks that all three give
the same verdicts. The Python engine (python-fcl) is measured the same way
on fewer states (``--python-states``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from collision import draw_states  # noqa: E402  (the states collision.py measures, drawn the same way)


def far_boxes(n: int, rng: np.random.Generator):
    from hyperplan.geometry import Shape
    from hyperplan.robot.collision import Obstacle
    out = []
    for i in range(n):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        pose = np.eye(4)
        pose[:3, 3] = d * rng.uniform(3.0, 30.0)
        out.append(Obstacle(f"far{i}", Shape("box", (0.2, 0.2, 0.2)), pose))
    return out


def timed(fn, qs) -> tuple[float, np.ndarray]:
    t0 = time.perf_counter()
    verdicts = fn(qs)
    return len(qs) / (time.perf_counter() - t0), np.asarray(verdicts, dtype=bool)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--boxes", type=int, default=10_000)
    parser.add_argument("--states", type=int, default=4000)
    parser.add_argument("--python-states", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from hyperplan.robot.collision import CollisionChecker
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel
    from hyperplan.robot.reach import within_reach
    from hyperplan.scene.scene import load_scene

    rng = np.random.default_rng(args.seed)
    desc = load_robot(ROOT / "robots" / "fetch.yaml")
    model = RobotModel(desc)
    scene = load_scene(ROOT / "scenes" / "box.yaml")
    crowded = scene.obstacles + far_boxes(args.boxes, rng)
    kept = within_reach(crowded, model.reach)
    print(f"Fetch reach bound {model.reach:.3f} m; Box scene {len(scene.obstacles)} obstacles, "
          f"+ {args.boxes} far boxes; culling keeps {len(kept)}")
    qs = draw_states(model, model.checker(scene.obstacles), args.states, rng)

    try:
        from hyperplan.engines.native import _native
        from hyperplan.engines.native.engine import obstacle_dicts, robot_arrays
    except ImportError:
        _native = None
    if _native is not None:
        robot = _native.Robot(**robot_arrays(desc))
        worlds = {"reference (Box scene)": _native.World(robot, obstacle_dicts(scene.obstacles)),
                  "uncut (every obstacle)": _native.World(robot, obstacle_dicts(crowded)),
                  "culled (as built now)": _native.World(robot, obstacle_dicts(kept))}
        rates, verdicts = {}, {}
        for name, w in worlds.items():
            w.is_valid_many(qs[:100])   # warm up
            rates[name], verdicts[name] = timed(w.is_valid_many, qs)
            print(f"native {name:24s} {rates[name]:12,.0f} checks/s")
        same = all(np.array_equal(v, verdicts["reference (Box scene)"]) for v in verdicts.values())
        print(f"native culled / uncut: {rates['culled (as built now)'] / rates['uncut (every obstacle)']:.1f}x; "
              f"culled / reference: {rates['culled (as built now)'] / rates['reference (Box scene)']:.2f}; "
              f"same verdicts: {same}")

    few = qs[: args.python_states]
    checkers = {"reference (Box scene)": model.checker(scene.obstacles),
                "uncut (every obstacle)": CollisionChecker(model.kinematics, model.geometries,
                                                           desc.allowed_pairs, crowded),
                "culled (as built now)": model.checker(crowded)}
    rates, verdicts = {}, {}
    for name, c in checkers.items():
        rates[name], verdicts[name] = timed(lambda q, c=c: [c.is_valid(x) for x in q], few)
        print(f"python {name:24s} {rates[name]:12,.1f} checks/s")
    same = all(np.array_equal(v, verdicts["reference (Box scene)"]) for v in verdicts.values())
    print(f"python culled / uncut: {rates['culled (as built now)'] / rates['uncut (every obstacle)']:.1f}x; "
          f"same verdicts: {same}")


if __name__ == "__main__":
    main()
