"""Validity checks per second for Fetch in the Box scene (real meshes, self-collision included), one core.

    python benchmarks/collision.py [--states 5000] [--seed 0]

States are drawn once (uniform in the joint limits, plus states on straight
segments between valid ones, which is what a planner's motion checks ask
about) and every engine checks the same ones in this one process. Also
prints where the Python engine's time goes, then the native engine's rate on
the same states (when it is built) and the ratio, and the native engine's
sphere model of the robot (``collision: spheres``) on the same states:
checks per CPU-second, the ratio to the native mesh checks of this run, and
how many states the spheres call free that collide on meshes (false free),
each with and without confirmation on the meshes, and with and without the
fine spheres; and how many colliding states the inner spheres settle
without a mesh test.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def draw_states(model, checker, n: int, rng: np.random.Generator) -> np.ndarray:
    desc = model.desc
    uniform = rng.uniform(desc.lower, desc.upper, size=(n // 2, desc.dof))
    valid = [q for q in uniform if checker.is_valid(q)][:50]
    segs = []
    while len(segs) < n - len(uniform):
        a, b = rng.choice(len(valid), 2, replace=False)
        for s in np.linspace(0, 1, 20):
            segs.append((1 - s) * valid[a] + s * valid[b])
    return np.vstack([uniform, np.array(segs[: n - len(uniform)])])


def rate(fn, states) -> tuple[float, float]:
    t0 = time.perf_counter()
    verdicts = [fn(q) for q in states]
    dt = time.perf_counter() - t0
    return len(states) / dt, float(np.mean(verdicts))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--states", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel
    from hyperplan.scene.scene import load_scene

    model = RobotModel(load_robot(ROOT / "robots" / "fetch.yaml"))
    scene = load_scene(ROOT / "scenes" / "box.yaml")
    checker = model.checker(scene.obstacles)
    states = draw_states(model, checker, args.states, np.random.default_rng(args.seed))
    py_rate, py_valid = rate(checker.is_valid, states)
    print(f"states: {len(states)} (half uniform, half on segments between valid states)")
    print(f"python engine: {py_rate:,.0f} checks/s (valid fraction {py_valid:.3f})")

    # where the time goes
    t0 = time.perf_counter()
    for q in states:
        model.kinematics.frames(q[None])
    fk = (time.perf_counter() - t0) / len(states)
    total = 1.0 / py_rate
    print(f"  forward kinematics of {len(model.geometries)} link geometries: {fk * 1e6:.1f} us "
          f"({fk / total:.0%} of a check); broad phase + FCL: {(total - fk) * 1e6:.1f} us")
    print(f"  {len(checker._self_pairs)} self pairs and {len(checker._moving)}x{len(checker._obs_objs)} "
          f"link-obstacle pairs, pre-filtered by bounding spheres / oriented boxes")

    native_rates(model, scene, checker, states, py_rate)


def native_rates(model, scene, checker, states, py_rate: float) -> None:
    """The native engine on the same states, in this process (python-fcl and its libfcl coexist).

    ``is_valid_many`` loops in C++ as a planner's checks do (one thread);
    the per-call figure adds Python's call overhead on top.
    """
    try:
        from hyperplan.engines.native import _native, robot_arrays
        from hyperplan.engines.native.engine import obstacle_dicts
    except ImportError as exc:
        print(f"native engine: not built ({exc})")
        return
    robot = _native.Robot(**robot_arrays(model.desc, geometries=model.geometries))
    world = _native.World(robot, obstacle_dicts(scene.obstacles))
    world.is_valid_many(states[:200])  # warm up
    best = 0.0
    for _ in range(3):
        t0 = time.perf_counter()
        verdicts = world.is_valid_many(states)
        best = max(best, len(states) / (time.perf_counter() - t0))
    per_call, _ = rate(world.is_valid, states)
    # CPU time as well: on a machine shared with other work, wall-clock rates sink with the load
    t0 = time.process_time()
    python_verdicts = np.array([checker.is_valid(q) for q in states])
    py_cpu = len(states) / (time.process_time() - t0)
    t0 = time.process_time()
    for _ in range(3):
        world.is_valid_many(states)
    native_cpu = 3 * len(states) / (time.process_time() - t0)
    agree = int((verdicts == python_verdicts).sum())
    print(f"native engine: {best:,.0f} checks/s (best of 3; valid fraction {verdicts.mean():.3f}); "
          f"{per_call:,.0f} checks/s called one by one from Python")
    print(f"  same verdict on {agree}/{len(states)} states")
    print(f"ratio native / python: {best / py_rate:.1f}x")
    print(f"per CPU second: python {py_cpu:,.0f}, native {native_cpu:,.0f} checks, ratio {native_cpu / py_cpu:.1f}x")
    sphere_rate(model, scene, robot, states, verdicts, native_cpu)


def sphere_rate(model, scene, robot, states, mesh_verdicts, mesh_cpu: float) -> None:
    """The sphere model (``collision: spheres``) on the same states, against the native mesh checks."""
    from hyperplan.engines.native import _native
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import sphere_arrays
    from hyperplan.robot.spheres import LinkSpheres, SphereModel, robot_spheres

    spheres = robot_spheres(model.desc, geometries=model.geometries)
    coarse = SphereModel([replace(s, fine_centres=np.zeros((0, 3)), fine_radii=np.zeros(0)) for s in spheres.links],
                         spheres.source, spheres.file)
    n_fine = sum(len(s.fine_radii) for s in spheres.links)
    for label, confirm, model_ in (("sphere model", True, spheres),
                                   ("  spheres alone (hits not confirmed)", False, spheres),
                                   ("  without the fine spheres", True, coarse),
                                   ("  without the fine spheres, alone", False, coarse)):
        arrays = sphere_arrays(model.desc, model_, confirm=confirm)
        world = _native.World(robot, obstacle_dicts(scene.obstacles), spheres=arrays)
        world.is_valid_many(states[:200])  # warm up
        t0 = time.process_time()
        for _ in range(3):
            verdicts = world.is_valid_many(states)
        cpu = 3 * len(states) / (time.process_time() - t0)
        false_free = int((verdicts & ~mesh_verdicts).sum())
        false_collision = int((~verdicts & mesh_verdicts).sum())
        fine = f" + {n_fine} fine" if model_ is spheres else ""
        print(f"{label} ({spheres.source}, {spheres.count} spheres{fine}): {cpu:,.0f} checks per CPU second, "
              f"{cpu / mesh_cpu:.1f}x native mesh; false free {false_free}, false collision {false_collision} "
              f"({false_collision / max(1, int(mesh_verdicts.sum())):.1%} of mesh-free states)")
    # the inner spheres alone, as a model of their own: a collision there needs no mesh test
    inner = SphereModel([LinkSpheres(s.link, s.inner_centres, s.inner_radii) for s in spheres.links
                         if len(s.inner_radii)], "inner")
    world = _native.World(robot, obstacle_dicts(scene.obstacles), spheres=sphere_arrays(model.desc, inner,
                                                                                          confirm=False))
    hit = ~world.is_valid_many(states)
    print(f"  inner spheres ({inner.count}): touch something in {int((hit & ~mesh_verdicts).sum())} of the "
          f"{int((~mesh_verdicts).sum())} mesh-colliding states (settled without a mesh test), "
          f"in {int((hit & mesh_verdicts).sum())} mesh-free ones")


if __name__ == "__main__":
    main()
