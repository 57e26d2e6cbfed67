"""Helper process for tests/engines/test_native_vamp.py (the native engine in a process of its own).

    python tests/engines/vamp_probe.py COMMAND '<json arguments>'

prints one JSON object on its last line of stdout. Commands:
- ``info``: what the engine says about collision: vamp;
- ``states``: VAMP's and the meshes' verdicts on given states of a problem;
- ``last_valid``: the lastValid overload against single-state checks along edges;
- ``plan``: planners with collision: vamp on one problem, each path checked again edge by edge;
- ``options``: verdicts on states and edges under collision: vamp's options (padding, self check);
- ``waypoints``: the tuned BKPIECE1's paths under collision: vamp's defaults, re-validated on the meshes;
- ``lazy``: one RRTConnect run per side (padding, self check, lazy), its path (exact or approximate)
  re-validated on the meshes, and how often the lazy self check planned again.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def _engine():
    from hyperplan.engines.native import NativeEngine
    return NativeEngine()


def info(args):
    return _engine().vamp_info()


def states(args):
    engine = _engine()
    rep = args.get("representation", "mesh")
    mesh = engine.prepare(args["problem"], rep, collision="mesh")
    vamp = engine.prepare(args["problem"], rep, collision="vamp")
    qs = [np.asarray(q, dtype=float) for q in args.get("states") or [mesh.problem.start]]
    return {"vamp": [bool(vamp.world.is_valid(q)) for q in qs], "mesh": [bool(mesh.world.is_valid(q)) for q in qs]}


def last_valid(args):
    from hyperplan.problems.problem import load_problem

    engine = _engine()
    problem = load_problem(args["problem"])
    checker = engine.vamp_checker(problem)
    robot = problem.robot
    rng = np.random.default_rng(args.get("seed", 0))
    out = {"colliding_edges": 0, "free_edges": 0, "rake_disagrees": 0, "last_not_free": 0, "next_not_colliding": 0,
           "earlier_collision": 0, "t_range": [1.0, 0.0], "free_t_not_1": 0}
    while out["colliding_edges"] < args["n"] or out["free_edges"] < 20:
        a = rng.uniform(robot.lower, robot.upper)
        if not checker.is_valid(a):
            continue
        # short edges, so that both free and colliding ones come up
        b = np.clip(a + rng.normal(0, 0.4, robot.dof), robot.lower, robot.upper)
        ok, t, _ = checker.check_motion_last_valid(a, b)
        rake_ok, _ = checker.check_motion(a, b)
        out["rake_disagrees"] += int(ok != rake_ok)
        if ok:
            out["free_edges"] += 1
            out["free_t_not_1"] += int(t != 1.0)
            continue
        out["colliding_edges"] += 1
        n = checker.edge_states(a, b)
        j = round(t * n)  # the last free state is state j of the edge (state 0 is a)
        out["t_range"] = [min(out["t_range"][0], t), max(out["t_range"][1], t)]
        out["last_not_free"] += int(not checker.is_valid(a + t * (b - a)))
        out["next_not_colliding"] += int(checker.is_valid(a + (j + 1) / n * (b - a)))
        out["earlier_collision"] += int(any(not checker.is_valid(a + k / n * (b - a)) for k in range(1, j + 1)))
    return out


def frames(args):
    """A small sphere at a link's origin (our forward kinematics) in free states: does VAMP hit it?"""
    import dataclasses

    from hyperplan.engines.native import _native
    from hyperplan.robot.description import load_robot
    from hyperplan.engines.vamp import robot_match

    engine = _engine()
    desc = dataclasses.replace(load_robot(ROOT / args["robot"]), end_effector=args["link"])
    name, qindex, held = robot_match(desc, {}, engine.vamp_info()["robots"])
    robot = engine.robot(desc)

    def none(k):
        return np.zeros((0, k))

    empty = _native.VampChecker(name, qindex, held, none(15), none(7), none(4), none(3))
    rng = np.random.default_rng(0)
    hit = n = 0
    while n < args["n"]:
        q = rng.uniform(desc.lower, desc.upper)
        if not empty.is_valid(q):
            continue
        centre = robot.end_effector(q)[0][:3, 3]
        ball = _native.VampChecker(name, qindex, held, none(15), none(7), np.array([[*centre, 0.02]]), none(3))
        n += 1
        hit += not ball.is_valid(q)
    return {"hit": hit, "n": n}


def plan(args):
    from hyperplan.planning.job import PlanningJob

    engine = _engine()
    prep = engine.prepare(args["problem"], collision="vamp")
    checker = engine.vamp_checker(prep.problem)
    out = {}
    for name in args["planners"]:
        job = PlanningJob(problems=[args["problem"]], planner=name, budget=args.get("budget", 10.0), max_runs=1,
                          collision="vamp", paths=True, seed=args.get("seed", 0))
        planned = list(engine.planned_runs(job))[-1]
        rec, path = planned.record, planned.path
        edges_ok = None
        if path is not None:
            raw = np.asarray(path.raw)
            edges_ok = all(checker.check_motion(raw[k], raw[k + 1])[0] for k in range(len(raw) - 1))
        out[name] = {"status": rec.status, "time": rec.time, "checks": rec.checks, "edges_valid": edges_ok}
    return out


def waypoints(args):
    """BKPIECE1 (the quickstart's tuned one) with collision: vamp's defaults on each problem; each path
    re-validated on the meshes: whether it passes, and what touches what where it does not."""
    from hyperplan.study.best_config import read_planner_config
    from hyperplan.planning.job import PlanningJob
    from hyperplan.planning.validation import PathValidator

    planner, params = read_planner_config(ROOT / "configs" / "tuned" / "quickstart_bkpiece1.yaml")
    engine = _engine()
    validator = PathValidator("native", 1.0)
    out = {}
    for problem in args["problems"]:
        job = PlanningJob(problems=[problem], planner=planner, params=dict(params), budget=10.0, max_runs=1,
                          collision="vamp", paths=True, seed=args.get("seed", 0))
        planned = list(engine.planned_runs(job))[-1]
        rec, path = planned.record, planned.path
        verdict = validator.check(problem, path.raw) if rec.status == "exact" and path is not None else None
        out[Path(problem).name] = {"status": rec.status, "valid": None if verdict is None else verdict.valid,
                                   "contact": None if verdict is None or verdict.valid else verdict.contact}
    validator.close()
    return out


def lazy(args):
    from hyperplan.engines.native import _native
    from hyperplan.engines.vamp import VampOptions
    from hyperplan.planning.job import PlanningJob
    from hyperplan.planning.seeding import run_seed
    from hyperplan.planning.validation import PathValidator

    engine = _engine()
    validator = PathValidator("native", 1.0)
    spec = engine.registry().get("RRTConnect")
    out = {}
    for side, (pad, own, lazy) in args["sides"].items():
        vamp = VampOptions(pad, own, lazy)
        job = PlanningJob(problems=[args["problem"]], planner="RRTConnect", budget=args.get("budget", 5.0),
                          max_runs=1, collision="vamp", paths=True, vamp_padding=pad, vamp_self_check=own,
                          vamp_lazy=lazy)
        prep = engine.prepare(args["problem"], collision="vamp", vamp=vamp)
        _native.set_seed(run_seed(job.seed, job.id, prep.problem.id, 0))  # as planned_runs seeds run 0
        r = engine._planning(prep, job, spec, {}).run(job.budget, keep_path=True,
                                                       check_limit=args.get("check_limit", 0))
        path = r["raw_path"]
        valid = validator.check(args["problem"], path).valid if path is not None else None
        out[side] = {"status": r["status"], "valid": valid, "replans": r["replans"], "checks": r["checks"],
                     "path": None if path is None else np.asarray(path).tolist(),
                     "goal_distance": r["goal_distance"], "goal": [float(x) for x in prep.problem.goal]}
    validator.close()
    return out


def options(args):
    """Per side (NAME: [padding, self check]): verdicts on ``states``, contacts, and the edges
    ``edges`` ([a, b] pairs) as the planner's motion validator checks them."""
    from hyperplan.engines.native import _native
    from hyperplan.engines.vamp import VampOptions

    engine = _engine()
    mesh = engine.prepare(args["problem"])
    robot = mesh.problem.robot
    qs = [np.asarray(q, dtype=float) for q in args.get("states", [])]
    out = {"mesh": [bool(mesh.world.is_valid(q)) for q in qs], "mesh_contact": [mesh.world.contact(q) for q in qs]}
    for side, (pad, own) in args["sides"].items():
        own = own if isinstance(own, bool) else tuple(own)
        world = engine.prepare(args["problem"], collision="vamp", vamp=VampOptions(pad, own)).world
        out[side] = [bool(world.is_valid(q)) for q in qs]
        out[side + "_contact"] = [world.contact(q) for q in qs]
        if args.get("edges"):
            a = np.array([e[0] for e in args["edges"]], dtype=float)
            b = np.array([e[1] for e in args["edges"]], dtype=float)
            for lv in (False, True):
                valid, _ = _native.check_motions(world, list(robot.lower), list(robot.upper), 0.005, a, b, lv)
                out[side + ("_edges_last_valid" if lv else "_edges")] = [bool(v) for v in valid]
    return out


def scene_false_frees(args):
    """States near the meshes' obstacles (the box scene) that VAMP unpadded calls free and the
    meshes colliding, and how many of them a padded VAMP refuses; and whether padding ever frees
    a state the unpadded VAMP refuses."""
    from hyperplan.engines.native.spheres import near_states
    from hyperplan.engines.vamp import VampOptions

    engine = _engine()
    mesh = engine.prepare(args["problem"])
    robot = mesh.problem.robot
    names = {o.name for o in mesh.problem.scene.obstacles}
    plain = engine.prepare(args["problem"], collision="vamp", vamp=VampOptions(0.0, False)).world
    padded = engine.prepare(args["problem"], collision="vamp", vamp=VampOptions(args["padding"], False)).world
    qs = near_states(mesh.world, robot.lower, robot.upper, args["n"], np.random.default_rng(0))
    m, v, p = (w.is_valid_many(np.ascontiguousarray(qs)) for w in (mesh.world, plain, padded))
    scene = [i for i in np.nonzero(v & ~m)[0] if (mesh.world.contact(qs[i]) or "").split(" touches ")[-1] in names]
    return {"scene_false_free": len(scene), "refused_padded": int(sum(not p[i] for i in scene)),
            "padding_frees": int((p & ~v).sum())}


if __name__ == "__main__":
    command, raw = sys.argv[1], sys.argv[2]
    result = globals()[command](json.loads(raw))
    sys.stdout.write(json.dumps(result) + "\n")
    sys.stdout.flush()
    import os
    os._exit(0)
