"""Checks per CPU-second: collision: vamp against the native mesh checker and collision: spheres (Fetch, Box).

    python benchmarks/collision_vamp.py [--states 5000] [--edges 2000] [--seed 0]

The states are ``benchmarks/collision.py``'s (half uniform in the joint
limits, half on straight segments between valid states), drawn the same way,
and every checker checks the same ones in this one process:

* single states: the native engine's C++ loop over the states (as a
  planner's state validity checker calls it). VAMP checks one state per SIMD
  call there (OMPL 2.0's state validity checker does the same); a second
  VAMP line packs 8 distinct states into each call;
* inside edge validation: edges from the segment states, each to a state
  0.6 rad away in a random direction (a planner's extensions), checked by the
  motion validator a planner on that world uses (OMPL's discrete validator on
  meshes, our batch validator on spheres, VAMP's rake at its resolution on
  vamp), both overloads. VAMP's resolution is finer than ours (1/32 rad
  against 0.005 of the space's extent, about 0.066 rad for Fetch), so it checks
  more states per edge: states per CPU-second and edges per CPU-second both
  print.

Then VAMP's false frees on the single states: states VAMP calls free that
collide on the meshes (VAMP's spheres are not conservative), and its false
collisions. ``vamp+pad+self`` is collision: vamp as planned by default: the
obstacles padded by ``VAMP_PADDING``, and self-collisions checked again on
our sphere model (on an edge VAMP passes, at the states the meshes' validator
checks; those count among its states). Rates are per CPU-second of this process (``time.process_time``),
the best of 3 passes.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from collision import draw_states  # noqa: E402


def cpu_rate(fn, count: int, passes: int = 3) -> tuple[float, object]:
    best, out = 0.0, None
    for _ in range(passes):
        t0 = time.process_time()
        out = fn()
        dt = time.process_time() - t0
        best = max(best, count(out) / dt if dt > 0 else float("inf"))
    return best, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=5000)
    parser.add_argument("--edges", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from hyperplan.engines.native import NativeEngine, _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import sphere_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel
    from hyperplan.robot.spheres import robot_spheres
    from hyperplan.scene.scene import load_scene
    from hyperplan.constants import VAMP_PADDING
    from hyperplan.engines.vamp import robot_match, scene_arrays

    desc = load_robot(ROOT / "robots" / "fetch.yaml")
    model = RobotModel(desc)
    scene = load_scene(ROOT / "scenes" / "box.yaml")
    rng = np.random.default_rng(args.seed)
    states = draw_states(model, model.checker(scene.obstacles), args.states, rng)
    info = NativeEngine.vamp_info()
    if not (info["built"] and info["cpu"]):
        sys.exit(f"collision: vamp is not available here: {info}")
    robot = _native.Robot(**robot_arrays(desc, geometries=model.geometries))
    obstacles = obstacle_dicts(scene.obstacles)
    name, qindex, held = robot_match(desc, {}, info["robots"])
    vamp = _native.VampChecker(name, qindex, held, **scene_arrays(scene))
    own = sphere_arrays(desc, robot_spheres(desc))
    padded = _native.VampChecker(name, qindex, held, **scene_arrays(scene, padding=VAMP_PADDING))
    worlds = {"mesh": _native.World(robot, obstacles),
              "spheres": _native.World(robot, obstacles, spheres=own),
              "vamp": _native.World(robot, [], vamp=vamp),
              # collision: vamp's defaults: obstacles padded, self-collisions checked again on our spheres
              "vamp+pad+self": _native.World(robot, [], spheres=own, vamp=padded)}
    print(f"Fetch in the Box scene: {len(states)} states (collision.py's: half uniform, half on segments), "
          f"VAMP's {name} ({next(r for r in info['robots'] if r['name'] == name)['spheres']} spheres)")

    print("single states, checks per CPU-second (best of 3):")
    rates, verdicts = {}, {}
    for side, world in worlds.items():
        world.is_valid_many(states[:200])  # warm up
        rates[side], verdicts[side] = cpu_rate(lambda w=world: w.is_valid_many(states), len)
    rates["vamp, 8 states per call"], packed = cpu_rate(lambda: vamp.is_valid_many(states), len)
    for side, r in rates.items():
        print(f"  {side:26s} {r:12,.0f}   {r / rates['mesh']:6.1f}x mesh")
    mesh = verdicts["mesh"]
    for side in ("spheres", "vamp", "vamp+pad+self"):
        v = verdicts[side]
        print(f"  {side}: false free {int((v & ~mesh).sum())} (free for it, colliding on meshes), false collision "
              f"{int((~v & mesh).sum())}, of {int((~mesh).sum())} colliding and {int(mesh.sum())} free states")
    assert (packed == verdicts["vamp"]).all(), "VAMP's packed and single checks disagree"

    # edges a planner would try: from a state on a segment, 0.6 rad in a random direction
    seg = states[len(states) // 2:]
    a = seg[rng.integers(0, len(seg), args.edges)]
    d = rng.normal(size=a.shape)
    b = np.clip(a + 0.6 * d / np.linalg.norm(d, axis=1, keepdims=True), desc.lower, desc.upper)
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    lower, upper = [float(v) for v in desc.lower], [float(v) for v in desc.upper]
    for last_valid in (False, True):
        print(f"inside edge validation ({len(a)} edges of 0.6 rad, checkMotion(s1, s2"
              f"{', lastValid' if last_valid else ''})), per CPU-second:")
        per = {}
        for side, world in worlds.items():
            def run(w=world, last_valid=last_valid):
                return _native.check_motions(w, lower, upper, 0.005, a, b, last_valid)
            t0 = time.process_time()
            valid, checks = run()
            best = time.process_time() - t0
            for _ in range(2):
                t0 = time.process_time()
                run()
                best = min(best, time.process_time() - t0)
            per[side] = (checks / best, len(a) / best, float(np.mean(valid)), checks / len(a))
        for side, (sr, er, vf, spe) in per.items():
            print(f"  {side:13s} {sr:12,.0f} states ({sr / per['mesh'][0]:6.1f}x mesh), {er:10,.0f} edges "
                  f"({er / per['mesh'][1]:6.1f}x mesh); {spe:6.1f} states per edge, valid fraction {vf:.3f}")


if __name__ == "__main__":
    main()
