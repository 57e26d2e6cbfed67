"""Generating problem instances of a scene class (MotionBenchMaker's recipe, our code).

For attempt k = 0, 1, 2, ... (each with its own random stream seeded by
``(seed, k)``, so an attempt's outcome does not depend on earlier ones):

1. sample the class's variation and the target object
   (:meth:`~hyperplan.problems.classes.SceneClass.sample`), rounded to µm and
   read back exactly as the written scene file will be;
2. reject if the robot's home configuration (the start) collides;
3. solve collision-aware IK (:func:`hyperplan.ik.solve_ik`, random restarts)
   for object · grasp offset · ee_offset⁻¹ within the class's tolerances;
   reject if none is found. A triage of 12 restarts without collision
   checking and with loose tolerances (5 cm, 0.35 rad) comes first: when it
   finds nothing the target is taken as out of reach (a failed full search
   costs ~15 s); its answer seeds the full search;
4. round the goal to 1e-6 rad and check it again (valid, within tolerance);
5. keep the instance only if default RRTConnect (Python engine) solves it
   within ``solve_time`` seconds.

Kept instances are numbered 1, 2, ... in attempt order and written as
``sceneNNNN.yaml`` + ``problemNNNN.yaml`` (+ ``moveit/`` files on request),
with ``manifest.yaml`` and ``README.md`` recording the command, seed,
settings and what was rejected. Same seed, same settings → the same files
(the solve check is the only timing-dependent step; an instance RRTConnect
solves in a fraction of ``solve_time`` passes either way). After
``max_attempts`` attempts without ``count`` instances the run stops with a
:class:`~hyperplan.errors.UserError` saying why attempts were rejected.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..ik import pose_error, solve_ik
from ..job import PlanningJob
from ..problem import cached_robot
from ..robot.model import RobotModel
from ..scene.scene import scene_from_dict
from .classes import grasp_target, load_class, repo_root
from .export import dump_yaml, moveit_request, moveit_scene, path_ref, problem_dict

TRIAGE_RESTARTS = 12
REASONS = ("start_in_collision", "no_ik", "goal_after_rounding", "not_solved")
GENERATED = ("problem*.yaml", "scene*.yaml", "manifest.yaml", "README.md")


@dataclass
class Settings:
    robot: str
    class_name: str
    count: int
    seed: int
    out: Path
    solve_time: float = 10.0
    ik_restarts: int = 100
    max_attempts: int | None = None
    moveit: bool = False

    def __post_init__(self):
        if self.count < 1:
            raise UserError(f"expected at least 1, got {self.count}", field="--count")
        if not self.solve_time > 0:
            raise UserError(f"expected a positive number of seconds, got {self.solve_time}", field="--solve-time")
        if self.ik_restarts < 1:
            raise UserError(f"expected at least 1, got {self.ik_restarts}", field="--ik-restarts")
        if self.max_attempts is None:
            self.max_attempts = max(100, 25 * self.count)
        if self.max_attempts < 1:
            raise UserError(f"expected at least 1, got {self.max_attempts}", field="--max-attempts")

    def command(self, out_text: str) -> str:
        cmd = (f"hyperplan problems generate --robot {self.robot} --class {self.class_name} "
               f"--count {self.count} --seed {self.seed} --solve-time {self.solve_time:g} "
               f"--ik-restarts {self.ik_restarts} --max-attempts {self.max_attempts}")
        if self.moveit:
            cmd += " --moveit"
        return f"{cmd} --out {out_text}"


def _round_inside(q: np.ndarray, lo: np.ndarray, hi: np.ndarray, digits: int = 6) -> np.ndarray:
    """``q`` rounded to ``digits`` decimals, never outside [lo, hi] (IK solutions often sit on a bound)."""
    scale = 10.0 ** digits
    lo_in = np.ceil(np.asarray(lo) * scale - 1e-6) / scale
    hi_in = np.floor(np.asarray(hi) * scale + 1e-6) / scale
    lo_in = np.where(lo_in < lo, lo_in + 1 / scale, lo_in)
    hi_in = np.where(hi_in > hi, hi_in - 1 / scale, hi_in)
    return np.round(np.clip(np.round(q, digits), lo_in, hi_in), digits)


def _prepare_out(out: Path) -> None:
    """Create ``out``, or clear a previous generated set there; refuse to mix with other files."""
    out.mkdir(parents=True, exist_ok=True)
    ours = set()
    for pattern in GENERATED:
        ours.update(out.glob(pattern))
    others = [p for p in out.iterdir() if p not in ours and p.name != "moveit"]
    if others:
        raise UserError(f"{out} holds files that are not a generated set (e.g. {others[0].name}); "
                        f"choose an empty or new folder", field="--out")
    for p in ours:
        p.unlink()
    if (out / "moveit").is_dir():
        shutil.rmtree(out / "moveit")


def _out_text(out: Path) -> str:
    try:
        return str(out.resolve().relative_to(repo_root()))
    except ValueError:
        return out.name


def _seed_ompl(seed: int) -> None:
    try:
        from ompl import util as ou
        ou.RNG.setSeed(int(seed) + 1)  # OMPL wants a positive seed
    except Exception:  # noqa: BLE001 - only makes planner runs repeatable; never fatal
        pass


def generate(s: Settings, log=None) -> dict:
    """Generate ``s.count`` instances into ``s.out``; returns the manifest written there."""
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    cls = load_class(s.class_name)
    placement = cls.placement(s.robot)
    desc = cached_robot(placement.robot)
    model = RobotModel(desc)
    start = desc.home.copy()
    out = Path(s.out)
    _prepare_out(out)
    if s.moveit:
        (out / "moveit").mkdir()
    robot_ref = path_ref(placement.robot, out)

    # the ompl wheel is loaded only by the command that generates problems, never on import
    from ..engines.python import PythonEngine
    _seed_ompl(s.seed)
    engine = PythonEngine()

    rejected = {r: 0 for r in REASONS}
    instances = []
    started = time.time()
    with tempfile.TemporaryDirectory(prefix="hyperplan-gen-") as tmp:
        tmp = Path(tmp)
        for k in range(s.max_attempts):
            rng = np.random.default_rng([s.seed, k])
            sample = cls.sample(rng, placement)
            scene_data = {"name": f"{cls.name}", "base_offset": sample.base_offset, "objects": sample.objects}
            scene = scene_from_dict(scene_data, out / "scene.yaml")
            checker = model.checker(scene.obstacles)
            if checker.contact(start) is not None:
                rejected["start_in_collision"] += 1
                continue
            obj = next(o for o in scene.obstacles if o.name == sample.target)
            target = grasp_target(obj.pose, cls.grasp_offset, placement.ee_offset)
            # triage: a few restarts, no collisions, loose tolerances; most
            # unreachable targets are dropped here for a tenth of the cost
            near = solve_ik(model, target, rng, restarts=TRIAGE_RESTARTS, position_tolerance=0.05,
                            orientation_tolerance=0.35)
            q = None if near is None else solve_ik(
                model, target, rng, checker=checker, seed_q=near, restarts=s.ik_restarts,
                position_tolerance=cls.position_tolerance, orientation_tolerance=cls.orientation_tolerance)
            if q is None:
                rejected["no_ik"] += 1
                log(f"attempt {k}: no IK for {sample.target}")
                continue
            goal = _round_inside(q, desc.lower, desc.upper)
            dp, dr = pose_error(model.end_effector_pose(goal)[0], target)
            if dp > cls.position_tolerance or dr > cls.orientation_tolerance or not checker.is_valid(goal):
                rejected["goal_after_rounding"] += 1
                continue
            # the solve check reads the problem from files, as every engine does
            adir = tmp / f"a{k}"
            adir.mkdir()
            dump_yaml(adir / "scene.yaml", scene_data)
            dump_yaml(adir / "problem.yaml",
                      problem_dict(f"attempt{k}", str(placement.robot), "scene.yaml", desc, start, goal))
            job = PlanningJob(problems=[str(adir / "problem.yaml")], planner="RRTConnect",
                              budget=s.solve_time, max_runs=1)
            t0 = time.time()
            records = list(engine.run(job))
            solve = time.time() - t0
            status = records[0].status if records else "none"
            if status != "exact":
                rejected["not_solved"] += 1
                log(f"attempt {k}: RRTConnect {status} within {s.solve_time:g} s")
                continue
            i = len(instances) + 1
            pid = f"{s.robot}-{cls.name}-{i:04d}"
            scene_file, problem_file = f"scene{i:04d}.yaml", f"problem{i:04d}.yaml"
            header = (f"{cls.name} class, instance {i} for {s.robot}: made by `hyperplan problems generate`"
                      f" (seed {s.seed}, attempt {k}); see manifest.yaml")
            scene_data["name"] = f"{cls.name}-{s.robot}-{i:04d}"
            dump_yaml(out / scene_file, scene_data, header)
            pdata = problem_dict(pid, robot_ref, scene_file, desc, start, goal)
            pdata["description"] = (f"{cls.name}: grasp {sample.target} "
                                    f"(start: home; goal: IK of the grasp pose)")
            dump_yaml(out / problem_file, pdata, header)
            entry = {"id": pid, "problem": problem_file, "scene": scene_file, "target": sample.target,
                     "attempt": k}
            if s.moveit:
                written = scene_from_dict(scene_data, out / scene_file)
                dump_yaml(out / "moveit" / f"scene{i:04d}.yaml", moveit_scene(written, desc.root_link), header)
                dump_yaml(out / "moveit" / f"request{i:04d}.yaml",
                          moveit_request(desc, start, goal, s.solve_time), header)
                entry["moveit"] = [f"moveit/scene{i:04d}.yaml", f"moveit/request{i:04d}.yaml"]
            instances.append(entry)
            log(f"attempt {k}: kept as {pid} (target {sample.target}, RRTConnect {solve:.2f} s); "
                f"{i}/{s.count} after {time.time() - started:.0f} s")
            if i == s.count:
                break
    attempts = (instances[-1]["attempt"] + 1) if len(instances) == s.count else s.max_attempts
    manifest = {
        "command": s.command(_out_text(out)),
        "robot": s.robot,
        "robot_file": robot_ref,
        "class": cls.name,
        "class_file": path_ref(Path(cls.file), out),
        "seed": s.seed,
        "count": s.count,
        "solve_time": float(s.solve_time),
        "ik_restarts": s.ik_restarts,
        "max_attempts": s.max_attempts,
        "attempts": attempts,
        "rejected": rejected,
        "instances": instances,
    }
    dump_yaml(out / "manifest.yaml", manifest, "Written by `hyperplan problems generate`; see README.md.")
    (out / "README.md").write_text(_readme(manifest, cls, placement))
    if len(instances) < s.count:
        why = ", ".join(f"{n} {r.replace('_', ' ')}" for r, n in rejected.items() if n)
        raise UserError(
            f"class {cls.name!r}, robot {s.robot!r}: only {len(instances)} of {s.count} instances after "
            f"{s.max_attempts} attempts (rejected: {why or 'none'}); the target may be out of reach or "
            f"the solve time too short; raise --max-attempts, --ik-restarts or --solve-time",
            field="--max-attempts")
    return manifest


def _readme(m: dict, cls, placement) -> str:
    rej = ", ".join(f"{n} {r.replace('_', ' ')}" for r, n in m["rejected"].items()) or "none"
    targets = sorted({e["target"] for e in m["instances"]})
    return f"""# {m['class']} × {m['robot']}: {len(m['instances'])} generated problems

Made with

    {m['command']}

(seed {m['seed']}; class file `{m['class_file']}`, robot `{m['robot_file']}`).
Start: the robot's home configuration. Goal: collision-aware IK of the grasp
pose of {', '.join(targets)} (object · grasp offset · ee_offset⁻¹, position
tolerance {cls.position_tolerance:g} m, orientation tolerance
{cls.orientation_tolerance:g} rad, {m['ik_restarts']} random restarts). Kept only
if default RRTConnect (Python engine) solved it within {m['solve_time']:g} s.

{m['attempts']} attempts; rejected: {rej}.

Each `problemNNNN.yaml` references its `sceneNNNN.yaml`; `manifest.yaml`
lists the target object and attempt of every instance. Regenerating with the
command above rewrites this folder with the same files.
"""
