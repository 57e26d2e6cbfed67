"""The native engine: FK, collision checking and OMPL planning in our C++ extension.

The Python side parses robots, scenes and problems as the Python engine does
(:mod:`hyperplan.problems.problem`, :mod:`hyperplan.robot`) and hands the result over
as plain arrays: the compiled joint tree of
:class:`~hyperplan.robot.kinematics.Kinematics`, every link geometry (mesh
arrays or primitives) with its frame, the self-collision pairs left after the
allowed-collision matrix and rigid-pair pruning, and the scene's obstacles
(and optionally an octree). A planning run then happens entirely in C++,
with the GIL released: validity checks never touch Python.

Runs follow the Python engine exactly (:mod:`hyperplan.engines.python`):
``speed`` re-plans until the budget is used and keeps the cut-off run last,
``convergence`` makes ``runs`` runs of ``budget / runs`` and records the best
cost over time (OMPL's intermediate-solution callback, plus the planner's
"best cost" progress property polled every 5 ms for planners that do not
call it).
"""

from __future__ import annotations

from typing import Any, Iterator

import numpy as np

from ...constants import PROJECTION_CELLS
from ...errors import UserError
from ...planning import catalog as planner_catalog
from ...planning.job import DEFAULT_OCTOMAP_RESOLUTION, DETERMINISTIC_SLACK, PlanningJob
from ...planning.records import RunRecord
from ...planning.registry import DEFAULT_PROJECTION, PROJECTIONS, ParamSpec, PlannerSpec, Registry
from ...planning.seeding import run_seed
from ...problems.problem import Problem
from ...robot.collision import self_collision_pairs
from ...robot.description import RobotDescription
from ...robot.kinematics import Kinematics
from ...robot.links import LinkGeometry, link_geometries
from ...robot.reach import geometry_bodies, within_reach
from ...robot.reach import reach as robot_reach
from ...robot.spheres import robot_spheres
from ...scene.octomap import scene_octree_bytes
from ..base import (Engine, PlannedRun, Prepared, SolutionPath, finish_record, goal_distance, keeps_paths,
                    projection_of, records_costs, report_crash, schedule_runs)
from ..vamp import DEFAULT_VAMP_OPTIONS, VampOptions, fitted_padding, robot_match, scene_arrays, vamp_unavailable
from . import _native
from .spheres import sphere_arrays

#: OMPL's console levels (ompl::msg::LogLevel)
LOG_WARN = 4

_TYPES = {"bool": "bool", "int": "int", "uint": "int", "float": "float"}


def native_registry() -> Registry:
    """Every planner the extension allocates, as the catalogue describes it, with OMPL's live values.

    A planner's parameters are its ParamSet's (bool, integer, real; string
    parameters are left out), with the catalogue's bounds; the default is the
    value ParamSet reports for a planner just made, and OMPL's range
    suggestion is kept as a hint (``hyperplan planners``), not a limit. A
    parameter or planner the catalogue lacks (an OMPL release other than the
    one it was written from) keeps what OMPL says of it, unbounded but for
    unsigned ones; tests/planning/test_planner_catalog.py checks that on the installed
    OMPL the two agree exactly.
    """
    specs = []
    for name in _native.planner_names():
        info = _native.planner_info(name)
        entry = planner_catalog.entry(name)
        params: dict[str, ParamSpec] = {}
        for p in info["params"]:
            kind = _TYPES.get(p["type"])
            if kind is None:  # a string parameter (AnytimePathShortening's planners)
                continue
            known = entry.param(p["name"]) if entry else None
            low, high = (known.low, known.high) if known else (0.0 if p["type"] == "uint" else None, None)
            params[p["name"]] = ParamSpec(p["name"], kind, "", low=low, high=high,
                                          default=_default(p["default"], kind), suggested=p["range"],
                                          inert=bool(known and known.inert))
        projection = entry.projection if entry else bool(info["projection"])
        if projection:
            params["projection"] = ParamSpec("projection", "choice", "", choices=PROJECTIONS,
                                             default=DEFAULT_PROJECTION)
        specs.append(PlannerSpec(name, params, projection=projection,
                                 optimizing=entry.optimizing if entry else bool(info["optimizing"]),
                                 multithreaded=entry.multithreaded if entry else bool(info["multithreaded"])))
    return Registry("native", specs)


def _default(text: str, kind: str) -> Any:
    """OMPL's default as ParamSet prints it ("0", "1e+06", "inf"), typed; None if it prints none."""
    try:
        if kind == "bool":
            return {"0": False, "1": True}[text]
        return int(text) if kind == "int" else float(text)
    except (KeyError, ValueError):
        return None


def _param_string(value: Any) -> str:
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return repr(float(value))


def _shape_dict(shape) -> dict:
    centre, radius = shape.bounding_sphere()
    aabb_c, aabb_h = shape.local_aabb()
    d = {"kind": shape.kind, "size": [float(v) for v in shape.size],
         "sphere_centre": np.asarray(centre, dtype=float), "sphere_radius": float(radius),
         "aabb_centre": np.asarray(aabb_c, dtype=float), "aabb_half": np.asarray(aabb_h, dtype=float)}
    if shape.kind == "mesh":
        d["vertices"] = np.ascontiguousarray(shape.vertices, dtype=float)
        d["faces"] = np.ascontiguousarray(shape.faces, dtype=np.int64)
    return d


def robot_arrays(desc: RobotDescription, other_joints: dict[str, float] | None = None,
                 geometries: list[LinkGeometry] | None = None) -> dict:
    """The keyword arguments of ``_native.Robot`` for one robot with its other joints held."""
    values = dict(desc.other_joints)
    values.update(other_joints or {})
    geoms = geometries if geometries is not None else link_geometries(desc)
    kin = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
    kin.set_frames([(g.link, g.origin) for g in geoms])
    tree = kin.compiled()
    tree["is_prismatic"] = tree["is_prismatic"].astype(np.int64)
    ee = Kinematics(desc.urdf_joints, desc.root_link, desc.joints, values)
    ee.set_frames([(desc.end_effector, np.eye(4))])
    ee_tree = ee.compiled()
    return {
        "tree": tree, "dof": desc.dof, "shapes": [_shape_dict(g.shape) for g in geoms],
        "names": [g.link for g in geoms],
        "self_pairs": self_collision_pairs(geoms, desc.allowed_pairs, tree["frame_anchor"])[0],
        "ee_anchor": int(ee_tree["frame_anchor"][0]), "ee_const": ee_tree["frame_const"][0],
    }


def obstacle_dicts(obstacles) -> list[dict]:
    return [{"name": o.name, "shape": _shape_dict(o.shape), "pose": np.asarray(o.pose, dtype=float)}
            for o in obstacles]


class NativeEngine(Engine):
    name = "native"
    counts_checks = True
    ompl_version = _native.OMPL_VERSION

    def __init__(self):
        super().__init__()
        _native.set_log_level(LOG_WARN)
        self._registry = native_registry()
        self._robots: dict[tuple, Any] = {}

    def registry(self) -> Registry:
        return self._registry

    # -- problems -----------------------------------------------------------
    def robot(self, desc: RobotDescription, other_joints: dict[str, float] | None = None):
        """The native robot (FK + geometry), built once per robot file and held joints."""
        values = dict(desc.other_joints)
        values.update(other_joints or {})
        key = (str(desc.file), tuple(sorted(values.items())))
        if key not in self._robots:
            self._robots[key] = _native.Robot(**robot_arrays(desc, other_joints))
        return self._robots[key]

    def spheres(self, desc: RobotDescription, other_joints: dict[str, float] | None = None) -> dict:
        """The robot's sphere model (:mod:`hyperplan.robot.spheres`) as World takes it, once per robot."""
        key = ("spheres", str(desc.file), tuple(sorted((other_joints or {}).items())))
        if key not in self._robots:
            self._robots[key] = sphere_arrays(desc, robot_spheres(desc), other_joints)
        return self._robots[key]

    def reach(self, desc: RobotDescription, other_joints: dict[str, float] | None = None, *,
              spheres: bool = False) -> float:
        """The robot's reach (:mod:`hyperplan.robot.reach`) over its meshes, and its spheres when they
        are the collision model (they may stick out of the meshes), once per robot."""
        key = ("reach", spheres, str(desc.file), tuple(sorted((other_joints or {}).items())))
        if key not in self._robots:
            values = {**desc.other_joints, **(other_joints or {})}
            bodies = geometry_bodies(link_geometries(desc))
            if spheres:
                bodies += [(s.link, c, r) for s in robot_spheres(desc).links
                           for cs, rs in ((s.centres, s.radii), (s.fine_centres, s.fine_radii))
                           for c, r in zip(cs, rs)]
            self._robots[key] = robot_reach(desc, values, bodies)
        return self._robots[key]

    @staticmethod
    def vamp_info() -> dict:
        """What this build offers for collision: vamp (see :func:`hyperplan.engines.vamp.vamp_unavailable`)."""
        cpu = bool(_native.vamp_cpu())
        return {"built": bool(_native.VAMP_BUILT), "cpu": cpu,
                "robots": list(_native.vamp_robots()) if cpu else []}

    def vamp_checker(self, problem: Problem, representation: str = "mesh", resolution: float = DEFAULT_OCTOMAP_RESOLUTION,
                     padding: float = 0.0):
        """VAMP's robot and the problem's scene, obstacles grown by up to ``padding`` (collision: vamp;
        :func:`hyperplan.engines.vamp.fitted_padding`), raising UserError when it has none."""
        return self._vamp(problem.robot, problem.other_joints, problem.scene, representation, resolution, padding,
                          (problem.start, problem.goal))

    def _vamp(self, desc: RobotDescription, other_joints: dict[str, float] | None, scene,
              representation: str, resolution: float, padding: float = 0.0, ends=()):
        info = self.vamp_info()
        why = vamp_unavailable(info, self.name)
        if why:
            raise UserError(why)
        name, qindex, held = robot_match(desc, other_joints, info["robots"])
        ends = [np.asarray(q, dtype=float) for q in ends]

        def free(arrays: dict) -> bool:
            checker = _native.VampChecker(name, qindex, held, **arrays)
            return all(checker.is_valid(q) for q in ends)

        # without start and goal nothing to fit the pads to: none (start and goal get the same
        # verdicts either way, since fitted pads leave them as free as no pad does)
        pads = fitted_padding(scene, representation, resolution, padding, free) if ends else 0.0
        return _native.VampChecker(name, qindex, held, **scene_arrays(scene, representation, resolution, pads))

    def _vamp_self_model(self, desc: RobotDescription, other_joints: dict[str, float] | None,
                         vamp: VampOptions) -> dict:
        """Our sphere model with no obstacles, for the self-collisions VAMP's check is followed by:
        the pairs of :meth:`VampOptions.self_links`."""
        own = self.spheres(desc, other_joints)
        links = vamp.self_links()
        if links is None:
            return own
        unknown = sorted(set(links) - {g["link"] for g in own["groups"]})
        if unknown:
            raise UserError(f"collision: vamp: self_check: robot {desc.name} has no link(s) "
                            f"{', '.join(unknown)} with collision geometry")
        names = [g["link"] for g in own["groups"]]
        pairs = [p for p in own["self_pairs"] if names[p[0]] in links or names[p[1]] in links]
        return {**own, "self_pairs": pairs}

    def _world(self, problem: Problem, representation: str, resolution: float, collision: str = "mesh",
               vamp: VampOptions = DEFAULT_VAMP_OPTIONS):
        world = self.state_checker(problem.robot, problem.other_joints, problem.scene, collision,
                                   representation, resolution, vamp, (problem.start, problem.goal))
        # collision: vamp's lazy self check checks each solution path on our sphere model and the
        # scene, confirmed on the meshes (the meshes' verdicts), before the run hands it over
        lazy = collision == "vamp" and vamp.checks_lazily()
        path_world = self.state_checker(problem.robot, problem.other_joints, problem.scene, "spheres",
                                        representation, resolution) if lazy else None
        return world, path_world

    def state_checker(self, desc: RobotDescription, other_joints: dict[str, float] | None, scene,
                      collision: str = "mesh", representation: str = "mesh",
                      resolution: float = DEFAULT_OCTOMAP_RESOLUTION, vamp: VampOptions = DEFAULT_VAMP_OPTIONS,
                      ends=()):
        """The world a job with this robot, scene and collision model plans in (``is_valid(q)``,
        ``contact(q)``); also what ``problems generate`` checks a start and goal with. ``vamp``:
        collision: vamp's options, its padding fitted to ``ends`` (a problem's start and goal)."""
        robot = self.robot(desc, other_joints)
        if collision == "vamp":
            checker = self._vamp(desc, other_joints, scene, representation, resolution, vamp.padding, ends)
            own = self._vamp_self_model(desc, other_joints, vamp) if vamp.self_check else None
            return _native.World(robot, [], spheres=own, vamp=checker)
        spheres = self.spheres(desc, other_joints) if collision == "spheres" else None
        if representation == "octomap":
            octree = bytes(scene_octree_bytes(scene, resolution))
            return _native.World(robot, [], octree, resolution, spheres=spheres)
        obstacles = within_reach(scene.obstacles, self.reach(desc, other_joints, spheres=collision == "spheres"))
        return _native.World(robot, obstacle_dicts(obstacles), spheres=spheres)

    # -- planning -----------------------------------------------------------
    def _planning(self, prep: Prepared, job: PlanningJob, spec: PlannerSpec, params: dict):
        robot = prep.problem.robot
        native_params = [(k, _param_string(v)) for k, v in planner_catalog.application_order(params)]
        projection = projection_of(spec, params)
        try:
            return _native.Planning(
                prep.world, [float(v) for v in robot.lower], [float(v) for v in robot.upper],
                [float(v) for v in prep.problem.start], [float(v) for v in prep.problem.goal],
                [float(v) for v in robot.velocity_limits], float(job.segment_fraction),
                [int(j) for j in robot.projection_joints], float(PROJECTION_CELLS), spec.name, native_params,
                projection, job.mode == "speed",
                path_world=prep.model)
        except ValueError as exc:
            raise UserError(str(exc)) from None

    def _run_problem(self, prep: Prepared, job: PlanningJob, spec: PlannerSpec,
                     params: dict) -> Iterator[PlannedRun]:
        pid = prep.problem.id
        record_costs = records_costs(job, spec)

        def one_run(run: int, limit: float, _convergence: bool) -> PlannedRun:
            # a fresh planner after reseeding OMPL: the run draws the same numbers whenever it is re-run
            _native.set_seed(run_seed(job.seed, job.id, pid, run))
            planning = self._planning(prep, job, spec, params)
            planned = self._one_run(planning, pid, job, run, limit, record_costs=record_costs)
            return PlannedRun(finish_record(planned.record, job), planned.path)

        yield from schedule_runs(job, one_run)

    def _one_run(self, planning, pid: str, job: PlanningJob, run: int, limit: float, *,
                 record_costs: bool) -> PlannedRun:
        keep = keeps_paths(job)
        if job.check_rate:
            # work bounds the run; wall time only as a safety net (see PlanningJob.check_rate)
            r = planning.run(limit * DETERMINISTIC_SLACK, job.simplify, job.simplify_time * DETERMINISTIC_SLACK,
                             record_costs, keep, max(1, int(limit * job.check_rate)),
                             max(1, int(job.simplify_time * job.check_rate)))
            r["time"] = min(limit, r["checks"] / job.check_rate)
        else:
            r = planning.run(limit, job.simplify, job.simplify_time, record_costs, keep)
        solution = None
        if keep and r["raw_path"] is not None and r["status"] == "exact":
            solution = SolutionPath(r["raw_path"], r["simplified_path"])
        if r["status"] == "crash" and r["message"]:
            report_crash(job, pid, r["message"])
        return PlannedRun(RunRecord(pid, run, r["status"], float(r["time"]), r["length"], r["simplified_length"],
                                    r["duration"], goal_distance(r["goal_distance"]),
                                    tuple(tuple(p) for p in r["cost_over_time"]), int(r["checks"])), solution)
