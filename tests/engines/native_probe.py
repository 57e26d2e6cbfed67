"""Helper process for tests/engines/test_native.py: one engine per process.

    python tests/engines/native_probe.py COMMAND '<json arguments>'

prints one JSON object on its last line of stdout. The test process itself
never loads the native extension, because other tests load the ``ompl``
wheel there and the two libompl builds must not meet in one process.

Commands:
- ``available``: whether the extension imports (and why not);
- ``validity``: native vs :class:`~hyperplan.robot.collision.CollisionChecker`
  (python-fcl, which can share a process with the native engine's libfcl)
  on random configurations: verdicts, FK, self pairs;
- ``registry``: planners and parameters, and the errors for bad ones;
- ``plan``: run a job with an engine chosen by name, return its records;
- ``catalog``: the live ParamSet of every planner (tests/planning/test_planner_catalog.py);
- ``durations``: the C++ path durations of exact runs, with their waypoints.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def available(_args):
    try:
        from hyperplan.engines.native import _native
    except ImportError as exc:
        return {"available": False, "reason": str(exc)}
    return {"available": True, "ompl": _native.OMPL_VERSION}


def validity(args):
    """``cases``: [[robot yaml, scene yaml], ...]; ``n`` random configurations each."""
    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.engines.native.engine import obstacle_dicts
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel
    from hyperplan.scene.scene import load_scene

    out = []
    models = {}
    for robot_file, scene_file in args["cases"]:
        if robot_file not in models:
            desc = load_robot(ROOT / robot_file)
            model = RobotModel(desc)
            arrays = robot_arrays(desc, geometries=model.geometries)
            models[robot_file] = (desc, model, arrays, _native.Robot(**arrays))
        desc, model, arrays, robot = models[robot_file]
        scene = load_scene(ROOT / scene_file)
        checker = model.checker(scene.obstacles)
        world = _native.World(robot, obstacle_dicts(scene.obstacles))
        rng = np.random.default_rng(args.get("seed", 0))
        q = rng.uniform(desc.lower, desc.upper, size=(args["n"], desc.dof))
        t0 = time.perf_counter()
        native = world.is_valid_many(q)
        t1 = time.perf_counter()
        python = np.array([checker.is_valid(x) for x in q])
        t2 = time.perf_counter()
        bad = np.nonzero(native != python)[0]
        fk = float(np.abs(robot.frames(q[:2000]) - checker.kin.frames(q[:2000])).max())
        ee = float(np.abs(robot.end_effector(q[:2000]) - model.end_effector_pose(q[:2000])).max())
        single = [bool(world.is_valid(x)) for x in q[:200]]
        contacts = [world.contact(x) for x in q[:200]]
        out.append({
            "robot": robot_file, "scene": scene_file,
            "n": int(len(q)), "mismatches": int(len(bad)),
            "first_mismatch": q[bad[0]].tolist() if len(bad) else None,
            "valid_fraction": float(native.mean()), "python_valid_fraction": float(python.mean()),
            "fk_max_diff": fk, "ee_max_diff": ee,
            "same_self_pairs": bool(np.array_equal(arrays["self_pairs"], checker._self_pairs)),
            "single_matches_batch": single == native[:200].tolist(),
            "contact_matches_verdict": [c is None for c in contacts] == native[:200].tolist(),
            "native_rate": len(q) / (t1 - t0), "python_rate": len(q) / (t2 - t1),
            "static_collisions": list(world.static_collisions), "python_static": list(checker.static_collisions),
        })
    return {"cases": out}


def octree_data(points, resolution: float, depth: int = 12, tree_depth: int = 16):
    """OctoMap binary data (what ``fcl.OcTree(resolution, data)`` reads) for occupied cubes.

    Each point occupies the cube of the depth-``depth`` node containing it
    (side ``resolution * 2 ** (tree_depth - depth)``). Written by hand from
    OctoMap's format: per inner node two bytes, two bits per child (01
    occupied leaf, 11 inner), children in depth-first order. Returns the
    data and the number of nodes (the ``size`` of a .bt header).
    """
    half = 1 << (tree_depth - 1)
    tree: dict = {}
    for p in points:
        key = [int(np.floor(c / resolution)) + half for c in p]
        node = tree
        for level in range(depth):
            bit = tree_depth - 1 - level
            child = sum(((key[j] >> bit) & 1) << j for j in range(3))
            if level == depth - 1:
                node[child] = "occupied"
            else:
                node = node.setdefault(child, {})
                if node == "occupied":
                    break
    out = bytearray()
    count = [1]

    def write(node: dict):
        b = [0, 0]
        for child, sub in node.items():
            code = 1 if sub == "occupied" else 3
            b[child // 4] |= code << (2 * (child % 4)) if code == 3 else 1 << (2 * (child % 4) + 1)
            count[0] += 1
        out.extend(bytes(b))
        for child in range(8):
            if isinstance(node.get(child), dict):
                write(node[child])

    write(tree)
    return bytes(out), count[0]


def octree(args):
    """Native vs python-fcl against the same octree: verdicts on random configurations."""
    import fcl

    from hyperplan.engines.native import _native, robot_arrays
    from hyperplan.robot.description import load_robot
    from hyperplan.robot.model import RobotModel

    desc = load_robot(ROOT / args["robot"])
    model = RobotModel(desc)
    res = args["resolution"]
    rng = np.random.default_rng(args.get("seed", 0))
    # a slab of cubes in front of the robot and a column beside it
    pts = [(x, y, 0.7) for x in np.arange(0.5, 1.0, 0.08) for y in np.arange(-0.4, 0.4, 0.08)]
    pts += [(0.4, -0.5, z) for z in np.arange(0.2, 1.4, 0.08)]
    data, size = octree_data(pts, res, depth=args.get("depth", 12))
    # python-fcl converts the data to a vector of (signed) char
    checker = model.checker([], fcl.OcTree(res, [v - 256 if v > 127 else v for v in data]))
    robot = _native.Robot(**robot_arrays(desc, geometries=model.geometries))
    bare = _native.World(robot, [], data, res)
    header = (f"# Octomap OcTree binary file\nid OcTree\nsize {size}\nres {res}\ndata\n").encode() + data
    with_header = _native.World(robot, [], header, 0.0)
    q = rng.uniform(desc.lower, desc.upper, size=(args["n"], desc.dof))
    a = bare.is_valid_many(q)
    b = with_header.is_valid_many(q)
    py = np.array([checker.is_valid(x) for x in q])
    contact = next((bare.contact(x) for x in q if bare.contact(x) and "octomap" in bare.contact(x)), None)
    return {"n": int(len(q)), "mismatches": int((a != py).sum()), "header_mismatches": int((a != b).sum()),
            "valid_fraction": float(a.mean()), "octomap_contact": contact, "has_octree": bare.has_octree}


def registry(_args):
    from hyperplan.engines.native import NativeEngine
    from hyperplan.errors import UserError
    from hyperplan.planning.job import PlanningJob

    engine = NativeEngine()
    reg = engine.registry()
    out = {"planners": {n: {"params": sorted(reg.get(n).params), "projection": reg.get(n).projection,
                             "optimizing": reg.get(n).optimizing} for n in reg.names()}}
    problem = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
    errors = {}
    for key, job in {
        "unknown_param": PlanningJob(problems=[problem], planner="RRTConnect", params={"rnage": 1.0}),
        "bad_value": PlanningJob(problems=[problem], planner="RRT", params={"goal_bias": "lots"}),
        "bad_projection": PlanningJob(problems=[problem], planner="KPIECE1", params={"projection": "elbow"}),
        "unknown_planner": PlanningJob(problems=[problem], planner="RRTConect"),
    }.items():
        try:
            list(engine.run(job))
            errors[key] = None
        except UserError as exc:
            errors[key] = str(exc)
    # the shoulder projection's cells come with the job: the extension has no default of its own
    import hyperplan.engines.native.engine as engine_module

    prep = engine.prepare(problem)
    kpiece, cells = engine.registry().get("KPIECE1"), engine_module.PROJECTION_CELLS
    engine_module.PROJECTION_CELLS = 0
    try:
        engine._planning(prep, PlanningJob(problems=[problem], planner="KPIECE1"), kpiece,
                         kpiece.parse_params({"projection": "shoulder"}))
        errors["no_cells"] = None
    except UserError as exc:
        errors["no_cells"] = str(exc)
    finally:
        engine_module.PROJECTION_CELLS = cells
    out["errors"] = errors
    # values set by name come back from OMPL's ParamSet
    values = {}
    for planner, params in {"RRT": {"range": 1.25, "goal_bias": 0.3, "intermediate_states": True},
                            "RRTXstatic": {"rejection_variant": 2, "use_k_nearest": False},
                            "AITstar": {"samples_per_batch": 1347, "use_k_nearest": True},
                            "SST": {"selection_radius": 0.7, "pruning_radius": 0.05},
                            "KPIECE1": {"border_fraction": 0.8, "range": 1.17}}.items():
        spec = engine.registry().get(planner)
        job = PlanningJob(problems=[problem], planner=planner, params=params)
        planning = engine._planning(prep, job, spec, spec.parse_params(params))
        got = planning.param_values()
        values[planner] = {k: got[k] for k in params}
    out["values"] = values
    return out


def catalog(args):
    """The live registry for tests/planning/test_planner_catalog.py: every planner's ParamSet as OMPL reports it,
    and what the engine says of each job in ``args["refused"]`` ([planner, params] pairs)."""
    from hyperplan.engines.native import NativeEngine, _native
    from hyperplan.errors import UserError
    from hyperplan.planning.job import PlanningJob

    live = {n: _native.planner_info(n) for n in _native.planner_names()}
    engine = NativeEngine()
    problem = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
    refused = []
    for planner, params in args.get("refused", []):
        try:
            list(engine.run(PlanningJob(problems=[problem], planner=planner, params=params, budget=0.01)))
            refused.append(None)
        except UserError as exc:
            refused.append(str(exc))
    prep = engine.prepare(problem)
    inert = []
    for planner, name, value in args.get("inert", []):
        spec = engine.registry().get(planner)
        job = PlanningJob(problems=[problem], planner=planner, params={name: value})
        inert.append(engine._planning(prep, job, spec, spec.parse_params({name: value})).param_values()[name])
    return {"ompl": _native.OMPL_VERSION, "live": live, "refused": refused, "inert": inert}


def durations(args):
    """Each exact run's duration (C++) and its waypoints, raw and simplified (to time in Python)."""
    from hyperplan.engines import get_engine
    from hyperplan.planning.job import PlanningJob
    from hyperplan.problems.problem import load_problem

    engine = get_engine("native")
    out = []
    for job in args["jobs"]:
        job = dict(job, problems=[str(ROOT / p) for p in job["problems"]], paths=True)
        for planned in engine.planned_runs(PlanningJob(**job)):
            rec, kept = planned.record, planned.path
            if rec.status != "exact" or kept is None:
                continue
            problem = load_problem(job["problems"][0])
            out.append({"duration": rec.duration, "raw": np.asarray(kept.raw).tolist(),
                        "simplified": None if kept.simplified is None else np.asarray(kept.simplified).tolist(),
                        "velocity": [float(v) for v in problem.robot.velocity_limits]})
    return {"runs": out}


def plan(args):
    from hyperplan.engines import get_engine
    from hyperplan.planning.job import PlanningJob

    engine = get_engine(args["engine"])
    if "kd_trees" in args:  # the native engine's nearest neighbours: its k-d tree or OMPL's GNAT
        from hyperplan.engines.native import _native

        _native.use_kd_trees(args["kd_trees"])
    loaded = {"ompl_wheel": "ompl" in sys.modules,
              "native": "hyperplan.engines.native._native" in sys.modules}
    records = []
    for job in args["jobs"]:
        job = dict(job)
        job["problems"] = [str(ROOT / p) for p in job["problems"]]
        t0 = time.perf_counter()
        recs = [r.to_dict() for r in engine.run(PlanningJob(**job))]
        records.append({"planner": job["planner"], "records": recs, "wall": time.perf_counter() - t0})
    return {"engine": engine.name, "loaded": loaded, "jobs": records}


def gil(_args):
    """A 1-second solve in a thread while this thread counts: the GIL must be free meanwhile."""
    import threading

    from hyperplan.engines.native import NativeEngine
    from hyperplan.planning.job import PlanningJob

    engine = NativeEngine()
    problem = str(ROOT / "scenes" / "problems" / "fetch_box.yaml")
    prep = engine.prepare(problem)
    spec = engine.registry().get("RRTstar")
    job = PlanningJob(problems=[problem], planner="RRTstar", mode="convergence", budget=1.0, runs=1)
    planning = engine._planning(prep, job, spec, {})
    result = {}
    thread = threading.Thread(target=lambda: result.update(planning.run(1.0, False, 0.0, True)))
    t0 = time.perf_counter()
    thread.start()
    ticks = 0
    while thread.is_alive():
        ticks += 1
        time.sleep(0.001)
    return {"ticks": ticks, "wall": time.perf_counter() - t0, "status": result.get("status"),
            "checks": result.get("checks")}


def nearest(args):
    """The planners' k-d tree against a brute-force search, on ``n`` points in ``dim`` dimensions.

    A seventh of the points sit on a coarse grid, so that splits meet equal coordinates, and the
    last hundred are one point (more than a leaf holds)."""
    import numpy as np

    from hyperplan.engines.native import _native

    rng = np.random.default_rng(args["seed"])
    n, dim, k, radius, every = args["n"], args["dim"], args["k"], args["radius"], args["remove_every"]
    points = rng.uniform(-3, 3, (n, dim))
    points[::7] = np.round(points[::7])
    points[-100:] = points[1]
    queries = rng.uniform(-3, 3, (args["queries"], dim))
    nearest_k, nearest_1, within, size = _native.kd_nearest(points, queries, k, radius, every)
    alive = np.ones(n, bool)
    if every:
        alive[::every] = False
    d2 = ((queries[:, None, :] - points[None, :, :]) ** 2).sum(-1)
    d2[:, ~alive] = np.inf
    order = np.argsort(d2, axis=1, kind="stable")
    wrong_k = sum(not np.array_equal(d2[j, nearest_k[j]], d2[j, order[j, :k]]) for j in range(len(queries)))
    wrong_1 = int(np.sum(d2[np.arange(len(queries)), nearest_1] != d2[np.arange(len(queries)), order[:, 0]]))
    wrong_r = sum(sorted(within[j]) != sorted(np.flatnonzero(d2[j] <= radius * radius).tolist())
                  or not np.all(np.diff(d2[j, within[j]]) >= 0) for j in range(len(queries)))
    return {"size": int(size), "alive": int(alive.sum()), "wrong_k": int(wrong_k), "wrong_1": wrong_1, "wrong_r": int(wrong_r),
            "mean_within": float(np.mean([len(w) for w in within]))}


def nearest_growing(args):
    """The k-d tree's nearest of one query after each point added (and some removed), as RRTConnect
    asks it, against a brute-force search over the points present at each step."""
    import numpy as np

    from hyperplan.engines.native import _native

    rng = np.random.default_rng(args["seed"])
    n, dim, every = args["n"], args["dim"], args["remove_every"]
    points = rng.uniform(-3, 3, (n, dim))
    # points walk towards the query, as a tree grows towards its target
    query = rng.uniform(-1, 1, dim)
    points[n // 2:] = query + (points[n // 2:] - query) * np.linspace(1, 0.01, n - n // 2)[:, None]
    found = _native.kd_nearest_growing(points, query, every)
    alive = np.zeros(n, bool)
    d2 = ((points - query) ** 2).sum(-1)
    wrong = 0
    for i in range(n):
        alive[i] = True
        if every and i > 0 and i % every == 0:
            alive[i - 1] = False
        wrong += d2[found[i]] != d2[alive].min() or not alive[found[i]]
    return {"wrong": int(wrong), "changes": int(np.count_nonzero(np.diff(found)))}


def sin_cos(args):
    """Forward kinematics' vectorized sines and cosines against NumPy's (libm), on uniform angles,
    angles next to every quadrant boundary (where the reduction picks the quadrant) and large ones."""
    import numpy as np

    from hyperplan.engines.native import _native

    rng = np.random.default_rng(args["seed"])
    boundaries = np.arange(-64, 65) * (np.pi / 4)
    near = (boundaries[:, None] + np.array([-1e-12, -1e-15, 0.0, 1e-15, 1e-12])).ravel()
    cases = {"uniform": rng.uniform(-20, 20, args["n"]), "boundaries": near,
             "large": rng.uniform(-1e5, 1e5, args["n"]), "zero": np.array([0.0, -0.0])}
    out = {}
    for name, x in cases.items():
        s, c = _native.sin_cos(x)
        out[name] = {"sin": float(np.abs(s - np.sin(x)).max()), "cos": float(np.abs(c - np.cos(x)).max())}
    out["zero_exact"] = s.tolist() == [0.0, 0.0] and c.tolist() == [1.0, 1.0]  # (the last case: the zeros)
    return out


def timers(args):
    """Whether this build times its collision checks (only benchmark builds should)."""
    from hyperplan.engines.native import _native

    return {"check_timers": bool(_native.CHECK_TIMERS), "check_seconds": float(_native.check_seconds())}


COMMANDS = {"catalog": catalog, "durations": durations, "timers": timers, "sin_cos": sin_cos, "nearest_growing": nearest_growing, "nearest": nearest, "gil": gil, "available": available, "validity": validity, "octree": octree, "registry": registry, "plan": plan}

if __name__ == "__main__":
    command = sys.argv[1]
    arguments = json.loads(sys.argv[2]) if len(sys.argv) > 2 else {}
    result = COMMANDS[command](arguments)
    sys.stdout.write("\n" + json.dumps(result) + "\n")
    sys.stdout.flush()
