"""Is the sphere model conservative? Spheres against meshes on the same states, per robot and scene.

    python benchmarks/spheres.py [--states 100000] [--robots fetch,baxter_left] [--seed 0]
                                 [--source auto|fitted|augmented] [--reach METRES]

For each robot and scene, half the states are uniform in the joint limits and
half lie near obstacles: on segments from a mesh-free to a mesh-colliding
uniform state, bisected (on meshes) to within 1/256 of the segment of the
boundary, then taken from either side of it. Every state is checked by the
native engine on meshes and on each sphere model:

- ``false free``: the spheres call a state free that collides on meshes (must be 0);
- ``false collision``: the spheres call a mesh-free state colliding (share of the mesh-free states);
- checks per CPU-second of each model, and the ratio to meshes.

Three sphere checkers:
- ``shipped``: the robot's spherized URDF as it is, sphere hits taken as collisions (as VAMP uses them);
- ``alone``: our conservative spheres (:mod:`hyperplan.robot.spheres`), sphere hits taken as collisions;
- ``spheres``: what ``collision: spheres`` runs: our spheres decide "free", a hit is confirmed on the meshes.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
SCENES = {"fetch": ["box", "shelf", "table"], "baxter_left": ["baxter_box", "baxter_shelf", "baxter_table"],
          "baxter_right": ["baxter_box", "baxter_shelf", "baxter_table"]}


def cpu_rate(world, states) -> tuple[float, np.ndarray]:
    t0 = time.process_time()
    verdicts = world.is_valid_many(states)
    return len(states) / max(time.process_time() - t0, 1e-9), verdicts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=100_000)
    parser.add_argument("--robots", default="fetch,baxter_left")
    parser.add_argument("--scenes", default=None, help="comma-separated scene names (default: the robot's three)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--source", default="auto", choices=["auto", "fitted", "augmented"],
                        help="where our spheres come from (hyperplan.robot.spheres.robot_spheres)")
    parser.add_argument("--reach", type=float, default=None,
                        help="the fit's REACH in metres (default: hyperplan.robot.spheres.REACH)")
    args = parser.parse_args()

    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import near_states, sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot import spheres as sphere_fit
    from hyperplan.robot.spheres import robot_spheres, shipped_file
    from hyperplan.scene.scene import load_scene

    if args.reach is not None:
        sphere_fit.REACH = args.reach   # read at fitting time, and part of the cache key
    total_ff = 0
    for name in args.robots.split(","):
        desc = load_robot(ROOT / "robots" / f"{name}.yaml")
        robot = _native.Robot(**robot_arrays(desc))
        ours = robot_spheres(desc, args.source)
        models = {}
        if shipped_file(desc) is not None:
            models["shipped"] = (robot_spheres(desc, "shipped"), False)
        models["alone"] = (ours, False)
        models["spheres"] = (ours, True)
        print(f"{name}: " + ", ".join(f"{k} = {m.source}, {m.count} spheres" for k, (m, _) in models.items()))
        scenes = args.scenes.split(",") if args.scenes else SCENES.get(name, ["box"])
        for scene_name in scenes:
            scene = load_scene(ROOT / "scenes" / f"{scene_name}.yaml")
            obstacles = obstacle_dicts(scene.obstacles)
            mesh = _native.World(robot, obstacles)
            if mesh.static_collisions:  # every state collides: nothing to compare
                print(f"  {scene_name:13s} skipped: {mesh.static_collisions[0]} (fixed parts touch the scene)")
                continue
            rng = np.random.default_rng(args.seed)
            uniform = rng.uniform(desc.lower, desc.upper, size=(args.states - args.states // 2, desc.dof))
            near = near_states(mesh, desc.lower, desc.upper, args.states // 2, rng)
            for label, states in (("uniform", uniform), ("near obstacles", near)):
                mesh_rate, truth = cpu_rate(mesh, states)
                line = [f"  {scene_name:13s} {label:15s} {len(states):7d} states, mesh-free {truth.mean():.3f}, "
                        f"mesh {mesh_rate:,.0f} checks/CPU-s"]
                for key, (model, confirm) in models.items():
                    world = _native.World(robot, obstacles, spheres=sphere_arrays(desc, model, confirm=confirm))
                    rate, verdict = cpu_rate(world, states)
                    ff = int((verdict & ~truth).sum())
                    fc = int((~verdict & truth).sum())
                    if key != "shipped":
                        total_ff += ff
                    line.append(f"{key}: false free {ff}, false collision {fc / max(1, truth.sum()):.2%}, "
                                f"{rate:,.0f} checks/CPU-s ({rate / mesh_rate:.1f}x)")
                print("; ".join(line), flush=True)
    print(f"false free of our spheres (alone and confirmed), all robots and scenes: {total_ff}")


if __name__ == "__main__":
    main()
