"""VAMP's own RRTC on MotionBenchMaker problems: the optional peer of the `collision: vamp` benchmark.

    python benchmarks/vamp_peer.py MBM_DIR [--every 5] [--time 10] [--sets box,cage] [--repeats 1]
                                   [--format jsonl|csv] [--problems]

MBM_DIR holds the sets that ``hyperplan problems import-mbm --robot fetch
--out MBM_DIR`` wrote (Panda and UR5 sets work the same way). The problems
are chosen exactly as in the other MBM benchmarks (``mbm_sets.problem_sets``:
every ``--every``-th problem file of each set, in name order). They are read
with our own loader, so VAMP gets the same start, goal and obstacles that our
planner gets. The obstacles become a VAMP environment through VAMP's own
``problem_dict_to_vamp``, which makes the choices VAMP's ``evaluate_mbm.py``
makes (capsules for cylinders, except in the box set). The planner is VAMP's
RRTC at its defaults (``configure_robot_and_planner_with_kwargs``), with the
Halton sampler reset for each problem. As in that script, a problem whose
start or goal VAMP finds in collision is counted as invalid and is not
planned.

Output is machine-readable, one line per set and one line for all sets
(``--problems`` adds a line per problem). The fields are:

- ``valid``: problems VAMP accepts; ``solved``: how many of those it solved.
- ``median_ms``: the median planning time over solved problems, in
  milliseconds, from VAMP's own clock (VAMP's convention).
- ``median_ms_limit``: the median over all valid problems, counting an
  unsolved one as ``--time``. This is the convention of ``mbm_sets.solve_time``.

The ``vamp`` module is not a dependency of HyperPlan. It is VAMP's Python
package (``pip install vamp-planner==0.6.4`` on a machine with internet).
Offline, build it into a separate virtual environment, as
``../shared/reference/vamp.md`` ("Building vamp-planner offline") says, and
run this script with that environment's Python. Our package must also be
importable there, e.g. through ``PYTHONPATH=.``.
"""

from __future__ import annotations

import argparse
import csv
import json
import re
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from mbm_sets import add_arguments, problem_sets  # noqa: E402 (after the path insert)

#: our set folder -> MBM's set name (problem_dict_to_vamp treats "box" specially)
MBM_SET = {"shelf": "bookshelf_small", "table": "table_pick", "tall": "bookshelf_tall", "narrow": "bookshelf_thin"}
_INDEX = re.compile(r"(\d+)")


def import_vamp():
    try:
        import vamp
    except ImportError:
        sys.exit("vamp_peer.py: the `vamp` module (VAMP's Python package, vamp-planner 0.6.4) is not installed "
                 "in this Python; install it with `pip install vamp-planner==0.6.4`, or build it offline into "
                 "a separate venv as ../shared/reference/vamp.md says (\"Building vamp-planner offline\")")
    return vamp


def vamp_robot(vamp, joints: list[str]) -> tuple[str, list[int]]:
    """The VAMP robot whose joints are ours (matched by name), and our index of each of its joints."""
    for name in vamp.robots:
        theirs = list(getattr(vamp, name).joint_names())
        if sorted(theirs) == sorted(joints):
            return name, [joints.index(j) for j in theirs]
    sys.exit(f"vamp_peer.py: VAMP has no robot with the joints {', '.join(joints)} (it has {', '.join(vamp.robots)})")


def problem_dict(vamp, obstacles, set_name: str) -> dict:
    """Our obstacles (robot base frame) in the layout VAMP's problem_dict_to_vamp reads."""
    from vamp.transformations import euler_from_matrix
    out = {"problem": MBM_SET.get(set_name, set_name), "sphere": [], "cylinder": [], "box": []}
    for ob in obstacles:
        entry = {"name": ob.name, "position": [float(v) for v in ob.pose[:3, 3]],
                 "orientation_euler_xyz": [float(v) for v in euler_from_matrix(ob.pose)]}
        kind, size = ob.shape.kind, ob.shape.size
        if kind == "sphere":
            entry["radius"] = float(size[0])
        elif kind == "cylinder":
            entry["radius"], entry["length"] = float(size[0]), float(size[1])
        elif kind == "box":
            entry["half_extents"] = [float(v) / 2 for v in size]
        else:
            sys.exit(f"vamp_peer.py: obstacle {ob.name!r} is a {kind}; VAMP's environment has no meshes")
        out[kind].append(entry)
    return out


def run_problem(vamp, module, planner, settings, sampler, problem, order, set_name, repeats) -> dict:
    env = vamp.problem_dict_to_vamp(problem_dict(vamp, problem.scene.obstacles, set_name))
    start = [float(problem.start[i]) for i in order]
    goal = [float(problem.goal[i]) for i in order]
    index = int(_INDEX.findall(Path(problem.file).stem)[-1])
    row = {"kind": "problem", "set": set_name, "index": index, "id": problem.id,
           "valid": bool(module.validate(start, env) and module.validate(goal, env))}
    if not row["valid"]:
        return row
    sampler.reset()
    times, iterations, solved = [], [], True
    for _ in range(repeats):
        result = planner(start, [goal], env, settings, sampler)
        if not result.solved:
            solved = False
            row["failed_ms"] = result.nanoseconds / 1e6   # spent before it gave up (max_iterations)
            break
        times.append(result.nanoseconds / 1e6)
        iterations.append(int(result.iterations))
    row["solved"] = solved
    if solved:
        row["ms"] = float(np.median(times))
        row["iterations"] = int(np.median(iterations))
    return row


def summary(rows: list[dict], name: str, limit_s: float) -> dict:
    valid = [r for r in rows if r["valid"]]
    solved = [r["ms"] for r in valid if r["solved"]]
    with_limit = [r["ms"] if r["solved"] else limit_s * 1e3 for r in valid]
    return {"kind": "set" if name != "all" else "all", "set": name, "problems": len(rows), "valid": len(valid),
            "solved": len(solved), "median_ms": float(np.median(solved)) if solved else None,
            "median_ms_limit": float(np.median(with_limit)) if with_limit else None,
            "invalid": [r["index"] for r in rows if not r["valid"]],
            "unsolved": [r["index"] for r in valid if not r["solved"]]}


def emit(rows: list[dict], fmt: str) -> None:
    if fmt == "jsonl":
        for r in rows:
            print(json.dumps(r), flush=True)
        return
    fields = ["kind", "set", "index", "id", "problems", "valid", "solved", "ms", "iterations", "failed_ms", "median_ms",
              "median_ms_limit", "invalid", "unsolved"]
    w = csv.DictWriter(sys.stdout, fieldnames=fields, extrasaction="ignore")
    w.writeheader()
    for r in rows:
        w.writerow({k: (" ".join(map(str, v)) if isinstance(v, list) else v) for k, v in r.items()})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(parser, every=5)
    parser.add_argument("--repeats", type=int, default=1,
                        help="plans per problem (default 1); as in VAMP's evaluate_mbm.py a problem is "
                             "unsolved if one of them fails, else its time is the median of its plans")
    parser.add_argument("--format", choices=["jsonl", "csv"], default="jsonl")
    parser.add_argument("--problems", action="store_true", help="also print a line per problem")
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error("--repeats: expected at least 1")

    vamp = import_vamp()
    from hyperplan.problems.problem import load_problem

    sets = problem_sets(args)
    first = load_problem(sets[0][1][0])
    robot, order = vamp_robot(vamp, first.robot.joints)
    module, planner, settings, _ = vamp.configure_robot_and_planner_with_kwargs(robot, "rrtc")
    sampler = module.halton()
    per_problem, per_set = [], []
    tick = time.perf_counter()
    for set_name, files in sets:
        rows = [run_problem(vamp, module, planner, settings, sampler, load_problem(f), order, set_name, args.repeats)
                for f in files]
        per_problem += rows
        per_set.append(summary(rows, set_name, args.time))
    total = summary(per_problem, "all", args.time)
    total.update({"robot": robot, "planner": "vamp-rrtc", "every": args.every, "repeats": args.repeats,
                  "wall_s": round(time.perf_counter() - tick, 3)})
    emit((per_problem if args.problems else []) + per_set + [total], args.format)


if __name__ == "__main__":
    main()
