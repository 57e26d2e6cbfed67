"""Would fine coverings on the links that never move pay? Side by side in one process.

    python benchmarks/static_fine.py [--robot baxter_left] [--scene baxter_table] [--states 20000]
                                     [--reach 0.008] [--cell 0.016] [--rounds 6]

`collision: spheres` gives a fine covering (hyperplan.robot.spheres.fine_spheres)
only to the links that move. This fits one for the others too (the torso, the
pedestal, the head, a held arm; FINE_REACH and FINE_CELL overridden by
--reach and --cell), and checks uniform states with both models, alternating
between them, spheres alone (hits not confirmed) and confirmed. Prints per
model the checks per CPU-second and the ratio to the model without, the
false collisions (mesh-free states the spheres call colliding, as a share
of the mesh-free ones) and the false free states (must be 0); first, which
link pairs the false collisions of spheres alone come from.

The coverings are fitted once and cached like the others; the fit's
CPU time is printed.
"""

from __future__ import annotations

import argparse
import collections
import re
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="baxter_left")
    parser.add_argument("--scene", default="baxter_table")
    parser.add_argument("--states", type=int, default=20_000)
    parser.add_argument("--reach", type=float, default=0.008)
    parser.add_argument("--cell", type=float, default=0.016)
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    from native_ab import alternating

    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.engines.native.spheres import sphere_arrays
    from hyperplan.robot import spheres as S
    from hyperplan.robot.description import load_robot
    from hyperplan.scene.scene import load_scene

    desc = load_robot(ROOT / "robots" / f"{args.robot}.yaml")
    robot = _native.Robot(**robot_arrays(desc))
    obstacles = obstacle_dicts(load_scene(ROOT / "scenes" / f"{args.scene}.yaml").obstacles)
    mesh = _native.World(robot, obstacles)
    model = S.robot_spheres(desc)
    by_link: dict[str, list] = {}
    for g in S.link_geometries(desc):
        by_link.setdefault(g.link, []).append(g)
    moving = S.moving_links(desc)
    started = time.process_time()
    links, added = [], 0
    for s in model.links:
        if s.link not in moving:
            c, r = S.fine_spheres(by_link[s.link], reach=args.reach, cell=args.cell)
            s = replace(s, fine_centres=c, fine_radii=r)
            added += len(r)
        links.append(s)
    fit = time.process_time() - started
    models = {"moving only": model, "all links": S.SphereModel(links, model.source, model.file)}
    still = sum(s.link not in moving for s in model.links)
    print(f"{args.robot}, {args.scene}: fine coverings on the {still} "
          f"links that never move: {added:,} spheres (reach {args.reach * 1e3:g} mm, cells {args.cell * 1e3:g} mm), "
          f"fitted in {fit:.0f} CPU-s (0 when cached)")

    rng = np.random.default_rng(args.seed)
    states = rng.uniform(desc.lower, desc.upper, size=(args.states, desc.dof))
    truth = mesh.is_valid_many(states)
    for confirm in (False, True):
        worlds = {k: _native.World(robot, obstacles, spheres=sphere_arrays(desc, m, confirm=confirm))
                  for k, m in models.items()}
        if not confirm:
            alone = worlds["moving only"]
            pairs = collections.Counter(re.sub(r" \(sphere \d+\)", "", alone.contact(q))
                                        for q in states[truth & ~alone.is_valid_many(states)])
            print("  false collisions of spheres alone, moving only, by pair: " + "; ".join(
                f"{k} {n}" for k, n in pairs.most_common(5)))
        cpu, verdicts = alternating(worlds, states, args.rounds)
        first = next(iter(worlds))
        parts = []
        for k, v in verdicts.items():
            parts.append(f"{k}: {args.rounds * len(states) / cpu[k]:,.0f} checks/CPU-s ({cpu[first] / cpu[k]:.2f}x), "
                         f"false collisions {(truth & ~v).sum() / truth.sum():.2%}, false free {int((v & ~truth).sum())}")
        print(f"  {'confirmed' if confirm else 'alone'}: " + "; ".join(parts), flush=True)


if __name__ == "__main__":
    main()
