"""Do our imported MBM problems equal VAMP's own? A check for the optional VAMP peer (vamp_peer.py).

    python benchmarks/vamp_peer_problems.py MBM_DIR PROBLEMS_PKL [--states 50] [--seed 0]

MBM_DIR holds the sets that ``hyperplan problems import-mbm --robot R --out
MBM_DIR`` wrote. PROBLEMS_PKL is the ``resources/R/problems.pkl`` that VAMP's
own converter writes from the same archive; it comes with VAMP's sources, and
is made by ``python resources/problem_tar_to_pkl_json.py --robot R`` in the
vamp-planner sdist. This check compares every problem of the pickle with
ours:

- the start and the goal, in VAMP's joint order;
- VAMP's validity flag, against ``validate`` on our start and goal in the
  environment that vamp_peer.py builds from our obstacles;
- the verdicts of ``--states`` configurations near the start, in our
  environment and in VAMP's.

It prints one JSON line and exits with status 1 if any of these differ. It
needs the ``vamp`` module, as vamp_peer.py does.
"""

from __future__ import annotations

import argparse
import json
import pickle
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from vamp_peer import MBM_SET, import_vamp, problem_dict  # noqa: E402 (after the path insert)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mbm_dir")
    parser.add_argument("problems_pkl")
    parser.add_argument("--states", type=int, default=50, help="configurations near each start to compare")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    vamp = import_vamp()
    from hyperplan.problems.problem import load_problem

    data = pickle.loads(Path(args.problems_pkl).read_bytes())
    robot = data["robot"]
    module = getattr(vamp, robot)
    folder = {mbm: ours for ours, mbm in MBM_SET.items()}
    rng = np.random.default_rng(args.seed)
    out = {"robot": robot, "problems": 0, "valid_ours": 0, "valid_vamp": 0, "valid_differ": [],
           "max_state_difference": 0.0, "states": 0, "verdicts_differ": 0}
    for mbm_name, problems in data["problems"].items():
        ours = folder.get(mbm_name, mbm_name)
        for d in problems:
            p = load_problem(Path(args.mbm_dir) / ours / f"problem{d['index']:04d}.yaml")
            order = [p.robot.joints.index(j) for j in module.joint_names()]
            start, goal = p.start[order], p.goal[order]
            out["max_state_difference"] = max(out["max_state_difference"],
                                              float(np.abs(start - d["start"]).max()),
                                              float(np.abs(goal - d["goals"][0]).max()))
            env = vamp.problem_dict_to_vamp(problem_dict(vamp, p.scene.obstacles, ours))
            theirs = vamp.problem_dict_to_vamp(d)
            valid = bool(module.validate(list(start), env) and module.validate(list(goal), env))
            out["problems"] += 1
            out["valid_ours"] += valid
            out["valid_vamp"] += bool(d["valid"])
            if valid != bool(d["valid"]):
                out["valid_differ"].append(f"{ours}/{d['index']}")
            for q in np.asarray(d["start"]) + rng.uniform(-0.5, 0.5, size=(args.states, len(order))):
                out["states"] += 1
                out["verdicts_differ"] += module.validate(list(q), env) != module.validate(list(q), theirs)
    print(json.dumps(out))
    if out["valid_differ"] or out["verdicts_differ"] or out["max_state_difference"] > 1e-9:
        sys.exit(1)


if __name__ == "__main__":
    main()
