"""Generating problem instances of a scene class (MotionBenchMaker's recipe, our code).

For attempt k = 0, 1, 2, ... (each with its own random stream seeded by
``(seed, k)``, so an attempt's outcome does not depend on earlier ones):

1. sample the class's variation and the target object
   (:meth:`~hyperplan.problems.classes.SceneClass.sample`), rounded to µm and
   read back exactly as the written scene file will be;
2. reject if the robot's home configuration (the start) collides;
3. solve collision-aware IK (:func:`hyperplan.problems.ik.solve_ik`, random restarts)
   for object · grasp offset · ee_offset⁻¹ within the class's tolerances;
   reject if none is found. A triage of 12 restarts without collision
   checking and with loose tolerances (5 cm, 0.35 rad) comes first: when it
   finds nothing the target is taken as out of reach (a failed full search
   costs ~15 s); its answer seeds the full search;
4. round the goal to 1e-6 rad and check it again (valid, within tolerance);
5. reject if the start or the goal collides with the scene's octomap at
   ``octomap_resolution`` (the octomap covers every obstacle and inflates
   it by less than a cell, so a state a few millimetres from an object can
   be valid on meshes and collide in the octomap; an instance tested in both
   representations must be valid in both);
6. reject if the start or the goal collides under one of the other
   collision models of ``valid_in`` (``spheres``, our conservative sphere
   model; ``vamp``, VAMP's spheres, which are not conservative and may call a
   mesh-free state colliding), checked on the native engine, and keep the
   instance. By default (``valid_in=None``) every model this machine can
   check the robot with; the manifest and its command name the models.

No planner decides which instances are kept (as in MotionBenchMaker): a
set holds hard instances as well as easy ones, so a baseline evaluated on it
is not favoured by the selection. An optional solvability check
(``check_planners``, off by default) keeps an instance only if at least one
of the named planners (Python engine) solves it within ``check_time``
seconds; the baseline planner (:data:`~hyperplan.study.baseline.BASELINE`) may not
be one of them, since it would then pick the problems it is measured on.

Kept instances are numbered 1, 2, ... in attempt order and written as
``sceneNNNN.yaml`` + ``problemNNNN.yaml`` (+ ``moveit/`` files on request),
with ``manifest.yaml`` and ``README.md`` recording the command, seed,
settings and what was rejected (counts by reason, and every rejected attempt
with its reason and detail). Same seed, same settings → the same files (the
optional solvability check is the only timing-dependent step). After
``max_attempts`` attempts without ``count`` instances the run stops with a
:class:`~hyperplan.errors.UserError` saying why attempts were rejected.
"""

from __future__ import annotations

import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..engines import get_engine, loaded_engine
from ..engines.vamp import VampOptions, robot_match, vamp_unavailable
from ..errors import UserError
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION, PlanningJob
from ..robot.model import RobotModel
from ..scene.octomap import scene_octree
from ..scene.scene import scene_from_dict
from ..study.baseline import BASELINE
from .classes import grasp_target, load_class, repo_root
from .export import dump_yaml, moveit_request, moveit_scene, path_ref, problem_dict
from .ik import pose_error, solve_ik
from .problem import cached_robot

TRIAGE_RESTARTS = 12
MODELS = ("spheres", "vamp")   # collision models besides the meshes a set can be checked in
REASONS = ("start_in_collision", "no_ik", "goal_after_rounding", "octomap_collision", "spheres_collision",
           "vamp_collision", "not_solvable")
GENERATED = ("problem*.yaml", "scene*.yaml", "manifest.yaml", "README.md")


@dataclass
class Settings:
    robot: str
    class_name: str
    count: int
    seed: int
    out: Path
    ik_restarts: int = 100
    max_attempts: int | None = None
    moveit: bool = False
    check_planners: tuple[str, ...] = ()   # empty: no solvability check
    check_time: float = 10.0
    octomap_resolution: float | None = DEFAULT_OCTOMAP_RESOLUTION   # None: no octomap check
    valid_in: tuple[str, ...] | None = None   # other collision models; None: all this machine has

    def __post_init__(self):
        if self.count < 1:
            raise UserError(f"expected at least 1, got {self.count}", field="--count")
        if not self.check_time > 0:
            raise UserError(f"expected a positive number of seconds, got {self.check_time}", field="--check-time")
        self.check_planners = tuple(self.check_planners)
        if BASELINE["planner"] in self.check_planners:
            raise UserError(f"{BASELINE['planner']} is the baseline planner: letting it pick the problems "
                            "favours it in every comparison; name other planners", field="--check-solvable")
        if self.ik_restarts < 1:
            raise UserError(f"expected at least 1, got {self.ik_restarts}", field="--ik-restarts")
        if self.max_attempts is None:
            self.max_attempts = max(100, 25 * self.count)
        if self.max_attempts < 1:
            raise UserError(f"expected at least 1, got {self.max_attempts}", field="--max-attempts")
        if self.valid_in is not None:
            self.valid_in = tuple(self.valid_in)
            unknown = [m for m in self.valid_in if m not in MODELS]
            if unknown:
                raise UserError(f"unknown collision model {unknown[0]!r}; expected a comma-separated list of "
                                f"{', '.join(MODELS)}, or none", field="--valid-in")
            if self.valid_in and self.check_planners:
                raise UserError("the solvability check plans on the Python engine, the models of --valid-in "
                                "are checked on the native one, and one process cannot load both; give "
                                "--valid-in none with --check-solvable", field="--valid-in")
        if self.octomap_resolution is not None and not (self.octomap_resolution > 0):
            raise UserError(f"expected a positive resolution in metres, got {self.octomap_resolution}",
                            field="--octomap-resolution")

    def command(self, out_text: str) -> str:
        cmd = (f"hyperplan problems generate --robot {self.robot} --class {self.class_name} "
               f"--count {self.count} --seed {self.seed} "
               f"--ik-restarts {self.ik_restarts} --max-attempts {self.max_attempts}")
        if self.check_planners:
            cmd += f" --check-solvable {','.join(self.check_planners)} --check-time {self.check_time:g}"
        if self.octomap_resolution is None:
            cmd += " --no-octomap-check"
        elif self.octomap_resolution != DEFAULT_OCTOMAP_RESOLUTION:
            cmd += f" --octomap-resolution {self.octomap_resolution:g}"
        if self.valid_in is not None:
            cmd += f" --valid-in {','.join(self.valid_in) or 'none'}"
        if self.moveit:
            cmd += " --moveit"
        return f"{cmd} --output {out_text}"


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


def _octomap_contact(model: RobotModel, scene, resolution: float, start, goal) -> str | None:
    """Why the start or the goal collides with the scene's octomap at ``resolution``, or None."""
    octree_checker = model.checker([], scene_octree(scene, resolution))
    for which, q in (("start", start), ("goal", goal)):
        contact = octree_checker.contact(q)
        if contact is not None:
            return f"{which} at {resolution:g} m: {contact}"
    return None


def _model_checkers(s: Settings, desc) -> tuple[tuple[str, ...], object]:
    """The models of ``s.valid_in`` (all this machine has for the robot when None) and a function
    ``contact(model, scene, start, goal)``: why the start or goal collides under ``model``, or None."""
    if s.valid_in == () or (s.valid_in is None and s.check_planners):
        return (), None
    try:
        engine = get_engine("native")   # it checks the other models; it refuses a process holding the wheel
    except UserError as exc:
        if s.valid_in is None and loaded_engine() is None:
            return (), None   # not built: auto checks the meshes and the octomap only
        raise UserError(f"{exc.detail}; the native engine checks the models of --valid-in",
                        field="--valid-in") from None
    models = s.valid_in
    if models is None:
        models = ("spheres",)
        info = engine.vamp_info()
        if vamp_unavailable(info, engine.name) is None:
            try:
                robot_match(desc, None, info["robots"])
                models += ("vamp",)
            except UserError:
                pass   # VAMP has no model of this robot: nothing to check it in

    def contact(model: str, scene, start, goal) -> str | None:
        # VAMP's own verdict: a run fits its padding so that a start and goal VAMP frees stay free,
        # and its self check is confirmed on the meshes, which passed these states already
        world = engine.state_checker(desc, None, scene, model, vamp=VampOptions(padding=0.0, self_check=False))
        for which, q in (("start", start), ("goal", goal)):
            why = world.contact(np.ascontiguousarray(q, dtype=float))
            if why is not None:
                return f"{which}: {why}"
        return None

    return models, contact


def _solvable(engine, adir: Path, k: int, s: Settings, scene_data: dict, placement, desc, start, goal) -> str | None:
    """The first of ``s.check_planners`` that solves the attempt within ``s.check_time`` (e.g. ``PRM 1.2 s``)."""
    # the check reads the problem from files, as every engine does
    adir.mkdir()
    dump_yaml(adir / "scene.yaml", scene_data)
    dump_yaml(adir / "problem.yaml",
              problem_dict(f"attempt{k}", str(placement.robot), "scene.yaml", desc, start, goal))
    for planner in s.check_planners:
        job = PlanningJob(problems=[str(adir / "problem.yaml")], planner=planner, budget=s.check_time,
                          max_runs=1)
        t0 = time.time()
        records = list(engine.run(job))
        if records and records[0].status == "exact":
            return f"{planner} {time.time() - t0:.2f} s"
    return None


@dataclass
class _Kept:
    """An attempt that passed every check: what its instance files are made of."""

    scene_data: dict
    target: str
    goal: np.ndarray
    solved_by: str | None


@dataclass
class _Generation:
    """One ``generate`` call's fixed parts: the class, the robot, its start, the checks."""

    s: Settings
    out: Path
    tmp: Path
    engine: object = None          # the Python engine of the optional solvability check
    models: tuple[str, ...] = ()
    model_contact: object = None

    def __post_init__(self):
        s = self.s
        self.cls = load_class(s.class_name)
        self.placement = self.cls.placement(s.robot)
        self.desc = cached_robot(self.placement.robot)
        self.model = RobotModel(self.desc)
        self.start = self.desc.home.copy()
        self.robot_ref = path_ref(self.placement.robot, self.out)

    def attempt(self, k: int) -> _Kept | tuple[str, str]:
        """Attempt ``k`` kept, or (reason, detail) of its rejection; seeded by (seed, k) alone."""
        s, cls, model, start = self.s, self.cls, self.model, self.start
        rng = np.random.default_rng([s.seed, k])
        sample = cls.sample(rng, self.placement)
        scene_data = {"name": f"{cls.name}", "base_offset": sample.base_offset, "objects": sample.objects}
        scene = scene_from_dict(scene_data, self.out / "scene.yaml")
        checker = model.checker(scene.obstacles)
        contact = checker.contact(start)
        if contact is not None:
            return "start_in_collision", contact
        obj = next(o for o in scene.obstacles if o.name == sample.target)
        target = grasp_target(obj.pose, cls.grasp_offset, self.placement.ee_offset)
        # triage: a few restarts, no collisions, loose tolerances; most
        # unreachable targets are dropped here for a tenth of the cost
        near = solve_ik(model, target, rng, restarts=TRIAGE_RESTARTS, position_tolerance=0.05,
                        orientation_tolerance=0.35)
        q = None if near is None else solve_ik(
            model, target, rng, checker=checker, seed_q=near, restarts=s.ik_restarts,
            position_tolerance=cls.position_tolerance, orientation_tolerance=cls.orientation_tolerance)
        if q is None:
            return "no_ik", f"{sample.target}: " + (
                "out of reach (triage)" if near is None else
                f"no collision-free pose within {cls.position_tolerance:g} m, "
                f"{cls.orientation_tolerance:g} rad in {s.ik_restarts} restarts")
        goal = _round_inside(q, self.desc.lower, self.desc.upper)
        dp, dr = pose_error(model.end_effector_pose(goal)[0], target)
        if dp > cls.position_tolerance or dr > cls.orientation_tolerance or not checker.is_valid(goal):
            return "goal_after_rounding", f"{dp:.4g} m, {dr:.4g} rad off or in collision"
        if s.octomap_resolution is not None:
            contact = _octomap_contact(model, scene, s.octomap_resolution, start, goal)
            if contact is not None:
                return "octomap_collision", contact
        for m in self.models:
            contact = self.model_contact(m, scene, start, goal)
            if contact is not None:
                return f"{m}_collision", contact
        solved_by = None
        if self.engine is not None:
            solved_by = _solvable(self.engine, self.tmp / f"a{k}", k, s, scene_data, self.placement, self.desc,
                                  start, goal)
            if solved_by is None:
                return "not_solvable", f"none of {', '.join(s.check_planners)} within {s.check_time:g} s"
        return _Kept(scene_data, sample.target, goal, solved_by)

    def write(self, i: int, k: int, kept: _Kept) -> dict:
        """Instance ``i`` (attempt ``k``) written to the output folder; its manifest entry."""
        s, cls, desc, out = self.s, self.cls, self.desc, self.out
        pid = f"{s.robot}-{cls.name}-{i:04d}"
        scene_file, problem_file = f"scene{i:04d}.yaml", f"problem{i:04d}.yaml"
        header = (f"{cls.name} class, instance {i} for {s.robot}: made by `hyperplan problems generate`"
                  f" (seed {s.seed}, attempt {k}); see manifest.yaml")
        kept.scene_data["name"] = f"{cls.name}-{s.robot}-{i:04d}"
        dump_yaml(out / scene_file, kept.scene_data, header)
        pdata = problem_dict(pid, self.robot_ref, scene_file, desc, self.start, kept.goal)
        pdata["description"] = f"{cls.name}: grasp {kept.target} (start: home; goal: IK of the grasp pose)"
        dump_yaml(out / problem_file, pdata, header)
        entry = {"id": pid, "problem": problem_file, "scene": scene_file, "target": kept.target, "attempt": k}
        if kept.solved_by is not None:
            entry["solved_by"] = kept.solved_by
        if s.moveit:
            written = scene_from_dict(kept.scene_data, out / scene_file)
            dump_yaml(out / "moveit" / f"scene{i:04d}.yaml", moveit_scene(written, desc.root_link), header)
            dump_yaml(out / "moveit" / f"request{i:04d}.yaml",
                      moveit_request(desc, self.start, kept.goal, s.check_time), header)
            entry["moveit"] = [f"moveit/scene{i:04d}.yaml", f"moveit/request{i:04d}.yaml"]
        return entry

    def manifest(self, instances: list[dict], rejected: dict, rejections: list[dict]) -> dict:
        s = self.s
        attempts = (instances[-1]["attempt"] + 1) if len(instances) == s.count else s.max_attempts
        return {
            "command": replace(s, valid_in=self.models).command(_out_text(self.out)),
            "robot": s.robot,
            "robot_file": self.robot_ref,
            "class": self.cls.name,
            "class_file": path_ref(Path(self.cls.file), self.out),
            "seed": s.seed,
            "count": s.count,
            "solvability_check": ({"planners": list(s.check_planners), "time": float(s.check_time)}
                                  if s.check_planners else "none"),
            "ik_restarts": s.ik_restarts,
            "max_attempts": s.max_attempts,
            "octomap_check": s.octomap_resolution if s.octomap_resolution is not None else "none",
            "valid_in": ["mesh", *self.models],
            "attempts": attempts,
            "rejected": rejected,
            "instances": instances,
            "rejections": rejections,
        }


def _check_engine(s: Settings):
    """The Python engine of the optional solvability check, its planner names checked; None without one."""
    if not s.check_planners:
        return None
    # the ompl wheel is loaded only when a check asks for it, never on import
    from ..engines.python import PythonEngine
    _seed_ompl(s.seed)
    engine = PythonEngine()
    for name in s.check_planners:
        engine.registry().get(name)   # an unknown name is an error listing the valid ones
    return engine


def generate(s: Settings, log=None) -> dict:
    """Generate ``s.count`` instances into ``s.out``; returns the manifest written there."""
    log = log or (lambda msg: print(msg, file=sys.stderr, flush=True))
    out = Path(s.out)
    with tempfile.TemporaryDirectory(prefix="hyperplan-gen-") as tmp:
        gen = _Generation(s, out, Path(tmp))
        _prepare_out(out)
        if s.moveit:
            (out / "moveit").mkdir()
        gen.engine = _check_engine(s)
        gen.models, gen.model_contact = _model_checkers(s, gen.desc)
        rejected = {r: 0 for r in REASONS}
        rejections: list[dict] = []
        instances: list[dict] = []
        started = time.time()
        for k in range(s.max_attempts):
            result = gen.attempt(k)
            if not isinstance(result, _Kept):
                reason, detail = result
                rejected[reason] += 1
                rejections.append({"attempt": k, "reason": reason, "detail": detail})
                log(f"attempt {k}: {reason.replace('_', ' ')}: {detail}")
                continue
            instances.append(gen.write(len(instances) + 1, k, result))
            note = f", {result.solved_by}" if result.solved_by else ""
            log(f"attempt {k}: kept as {instances[-1]['id']} (target {result.target}{note}); "
                f"{len(instances)}/{s.count} after {time.time() - started:.0f} s")
            if len(instances) == s.count:
                break
    manifest = gen.manifest(instances, rejected, rejections)
    dump_yaml(out / "manifest.yaml", manifest, "Written by `hyperplan problems generate`; see README.md.")
    (out / "README.md").write_text(_readme(manifest, gen.cls, gen.placement))
    if len(instances) < s.count:
        why = ", ".join(f"{n} {r.replace('_', ' ')}" for r, n in rejected.items() if n)
        raise UserError(
            f"class {gen.cls.name!r}, robot {s.robot!r}: only {len(instances)} of {s.count} instances after "
            f"{s.max_attempts} attempts (rejected: {why or 'none'}); the target may be out of reach or "
            f"the check too strict; raise --max-attempts or --ik-restarts"
            f"{' or --check-time' if s.check_planners else ''}",
            field="--max-attempts")
    return manifest


def _readme(m: dict, cls, placement) -> str:
    rej = ", ".join(f"{n} {r.replace('_', ' ')}" for r, n in m["rejected"].items()) or "none"
    targets = sorted({e["target"] for e in m["instances"]})
    sc = m["solvability_check"]
    octo = ("Start and goal are also valid in the scene's octomap at "
            f"{m['octomap_check']:g} m (the octomap columns test them there)."
            if m.get("octomap_check", "none") != "none" else "Not checked in the octomap.")
    others = [v for v in m.get("valid_in", ["mesh"]) if v != "mesh"]
    if others:
        octo += f" Also valid under the collision model(s) {', '.join(others)} (`collision:` in run configs)."
    check = ("Kept when start and goal are valid and the goal meets the tolerances; no planner decided "
             "(no solvability check)." if sc == "none" else
             f"Kept only if one of {', '.join(sc['planners'])} (Python engine) solved it within {sc['time']:g} s.")
    return f"""# {m['class']} × {m['robot']}: {len(m['instances'])} generated problems

Made with

    {m['command']}

(seed {m['seed']}; class file `{m['class_file']}`, robot `{m['robot_file']}`).
Start: the robot's home configuration. Goal: collision-aware IK of the grasp
pose of {', '.join(targets)} (object · grasp offset · ee_offset⁻¹, position
tolerance {cls.position_tolerance:g} m, orientation tolerance
{cls.orientation_tolerance:g} rad, {m['ik_restarts']} random restarts). {check}
{octo}

{m['attempts']} attempts; rejected: {rej}.

Each `problemNNNN.yaml` references its `sceneNNNN.yaml`; `manifest.yaml`
lists the target object and attempt of every instance, and the reason for
every rejected attempt. Regenerating with the
command above rewrites this folder with the same files.
"""
