"""How often collision: vamp calls a colliding state free: VAMP's verdicts against the meshes.

    python benchmarks/vamp_trust.py [MBM_DIR] [--every 5] [--states 1000] [--seed 0]
                                    [--vamp vamp=0:0,vamp+pad=0.005:0,vamp+pad+self=0.005:1]

VAMP's sphere models are not conservative. This counts, on the same states
for both checkers (native engine, one process):

* the states of ``benchmarks/collision.py`` (Fetch, Box scene);
* with MBM_DIR (sets imported by ``hyperplan problems import-mbm --robot
  fetch``, optionally with ``--robot-file robots/fetch_mbm.yaml``): for every
  ``--every``-th problem of each set, ``--states`` uniform states and as many
  near the meshes' collision boundary (the last free or first colliding state
  of a bisected free-colliding segment, so about half collide).

Each ``--vamp`` side is collision: vamp with its options (NAME=PADDING:SELF:
obstacles grown by PADDING metres; SELF 1 or all: every self-collision pair
checked again on our sphere model, confirmed on the meshes; link+link: the
pairs of those links; 0: none). Per group and side: states, mesh-colliding states, false frees (VAMP free, meshes
colliding; split into self-collisions and scene contacts, and the links
most often involved) and false collisions (VAMP colliding, meshes free).
False frees among paths are in ``benchmarks/planning_vamp.py``.
"""

from __future__ import annotations

import argparse
import collections
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from collision import draw_states  # noqa: E402


class Tally:
    def __init__(self):
        self.n = self.colliding = self.false_free = self.false_collision = self.self_ff = 0
        self.pairs: collections.Counter = collections.Counter()

    def add(self, mesh_world, mesh, vamp, states, scene_names: set[str]) -> None:
        self.n += len(states)
        self.colliding += int((~mesh).sum())
        ff = np.nonzero(vamp & ~mesh)[0]
        self.false_free += len(ff)
        self.false_collision += int((~vamp & mesh).sum())
        for i in ff:
            what = mesh_world.contact(np.ascontiguousarray(states[i])) or "?"
            parts = what.split(" touches ")
            if len(parts) == 2 and parts[1] not in scene_names:
                self.self_ff += 1
                self.pairs[what] += 1
            else:
                self.pairs[f"{parts[0]} touches the scene"] += 1

    def line(self, label: str) -> str:
        top = ", ".join(f"{k} {v}" for k, v in self.pairs.most_common(4))
        return (f"{label:34s} {self.n:7d} states, {self.colliding:6d} colliding on meshes; VAMP false free "
                f"{self.false_free:5d} ({self.false_free / max(1, self.colliding):6.2%} of the colliding; "
                f"{self.self_ff} self, {self.false_free - self.self_ff} scene), false collision "
                f"{self.false_collision:5d} ({self.false_collision / max(1, self.n - self.colliding):6.2%} of the "
                f"free){'; most: ' + top if top else ''}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mbm_dir", nargs="?")
    parser.add_argument("--every", type=int, default=5)
    parser.add_argument("--states", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--sets", default=None)
    parser.add_argument("--vamp", default="vamp=0:0,vamp+pad=0.005:0,vamp+pad+self=0.005:1",
                        help="the VAMP sides, NAME=PADDING:SELF,...")
    args = parser.parse_args()
    from planning_vamp import variants
    from hyperplan.engines.vamp import VampOptions

    sides = {k: VampOptions(p, o if isinstance(o, bool) else tuple(o)) for k, (p, o, _) in variants(args.vamp).items()}

    from hyperplan.engines.native import NativeEngine
    from hyperplan.engines.native.spheres import near_states
    from hyperplan.robot.model import RobotModel

    engine = NativeEngine()
    rng = np.random.default_rng(args.seed)

    box = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
    mesh = engine.prepare(box).world
    problem = engine.prepare(box).problem
    model = RobotModel(problem.robot)
    states = draw_states(model, model.checker(problem.scene.obstacles), 5000, np.random.default_rng(args.seed))
    m = mesh.is_valid_many(states)
    for side, opts in sides.items():
        vamp = engine.prepare(box, collision="vamp", vamp=opts).world
        t = Tally()
        t.add(mesh, m, vamp.is_valid_many(states), states, {o.name for o in problem.scene.obstacles})
        print(t.line(f"collision.py's states (Box), {side}"), flush=True)
    if not args.mbm_dir:
        return
    from mbm_sets import problem_sets

    kinds = [(kind, side) for kind in ("uniform", "near") for side in sides]
    overall = {k: Tally() for k in kinds}
    for name, files in problem_sets(args):
        per = {k: Tally() for k in kinds}
        for path in files:
            pm = engine.prepare(str(path))
            desc = pm.problem.robot
            names = {o.name for o in pm.problem.scene.obstacles}
            groups = {"uniform": rng.uniform(desc.lower, desc.upper, size=(args.states, desc.dof)),
                      "near": near_states(pm.world, desc.lower, desc.upper, args.states, rng)}
            for kind, qs in groups.items():
                qs = np.ascontiguousarray(qs)
                m = pm.world.is_valid_many(qs)
                for side, opts in sides.items():
                    v = engine.prepare(str(path), collision="vamp", vamp=opts).world.is_valid_many(qs)
                    per[kind, side].add(pm.world, m, v, qs, names)
                    overall[kind, side].add(pm.world, m, v, qs, names)
        for (kind, side), tally in per.items():
            print(tally.line(f"{name} ({len(files)}), {kind}, {side}"), flush=True)
    for (kind, side), tally in overall.items():
        print(tally.line(f"all MBM problems, {kind}, {side}"))


if __name__ == "__main__":
    main()
