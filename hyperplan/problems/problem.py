"""A planning problem: robot + scene + start + goal joint state.

Our problem YAML::

    id: fetch-box-0            # optional, defaults to the file name
    robot: ../robots/fetch.yaml
    scene: box.yaml            # our scene YAML or a MoveIt PlanningScene
    start: home                # or [values in the group's joint order] or {joint: value}
    goal: {torso_lift_joint: 0.3, ...}
    request: request0001.yaml  # instead of start/goal: a MoveIt MotionPlanRequest

Paths are relative to the problem file. Joint names are checked against the
robot: a joint the robot lacks is an error in our files; in MoveIt files,
joints outside the planning group that the robot lacks (wheels, head,
fingers) are ignored with a note, as MotionBenchMaker's files name them all.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..robot.description import RobotDescription, load_robot
from ..scene.moveit import read_request
from ..scene.scene import Scene, load_scene
from ..yamlio import Fields, load_yaml, short_repr

PROBLEM_FIELDS = {"id", "robot", "scene", "start", "goal", "request", "description"}


@dataclass
class Problem:
    id: str
    file: str
    robot: RobotDescription
    scene: Scene
    start: np.ndarray
    goal: np.ndarray
    other_joints: dict[str, float] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    #: start and goal came from a MoveIt request file (errors about them name ``request``)
    from_request: bool = False


class JointLimitError(UserError):
    """A start or goal outside the robot's joint limits: a problem nobody can plan, not a bad file.

    ``plan`` reports it and plans the other problems (as for a state in
    collision); ``which`` is ``start`` or ``goal``, ``problem_id`` the
    problem's id."""

    def __init__(self, message: str, *, file: str, field: str, which: str):
        super().__init__(message, file=file, field=field)
        self.which = which
        self.problem_id: str | None = None


_ROBOT_CACHE: dict[str, RobotDescription] = {}
_SCENE_CACHE: dict[str, Scene] = {}


def cached_robot(path: Path) -> RobotDescription:
    key = str(path.resolve())
    if key not in _ROBOT_CACHE:
        _ROBOT_CACHE[key] = load_robot(path)
    return _ROBOT_CACHE[key]


def cached_scene(path: Path) -> Scene:
    key = str(path.resolve())
    if key not in _SCENE_CACHE:
        _SCENE_CACHE[key] = load_scene(path)
    return _SCENE_CACHE[key]


def _joint_vector(value, robot: RobotDescription, f: Fields, key: str, *, lenient: bool,
                  notes: list[str], other: dict[str, float]) -> np.ndarray:
    """Group joint values from a list, a mapping or 'home', wrapped and bounds-checked."""
    if value == "home":
        return robot.home.copy()
    if isinstance(value, (list, tuple)):
        vec = f.floats(key, length=robot.dof)
        for i, v in enumerate(vec):
            if not math.isfinite(v):
                raise UserError("not a finite number", file=f.file, field=f"{f._field(key)}[{i}]")
        q = np.array(vec)
    elif isinstance(value, dict):
        q = np.full(robot.dof, np.nan)
        all_joints = {j.name: j for j in robot.urdf_joints}
        for name, v in value.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise f.error(key, f"{name}: expected a number, got {short_repr(v)}")
            if not math.isfinite(v):
                raise f.error(key, f"{name}: not a finite number")
            if name in robot.joints:
                q[robot.joints.index(name)] = float(v)
            elif name in all_joints and all_joints[name].type != "fixed":
                other[name] = float(v)
            elif lenient:
                if name not in all_joints:
                    notes.append(f"{f.file}: {key}: ignored joint {name!r}, which {robot.name} does not have")
            else:
                raise f.error(key, f"{name!r} is not a movable joint of {robot.name}; "
                                   f"planned joints: {', '.join(robot.joints)}")
        missing = [robot.joints[i] for i in np.nonzero(np.isnan(q))[0]]
        if missing:
            raise f.error(key, f"no value for planned joint(s) {', '.join(missing)}")
    else:
        raise f.error(key, "expected 'home', a list of joint values, or a mapping joint -> value")
    for i, cont in enumerate(robot.continuous):
        if cont:
            # same angle, inside the state space's [-pi, pi]
            q[i] = math.remainder(q[i], 2 * math.pi) if abs(q[i]) > math.pi else q[i]
    bad = np.nonzero((q < robot.lower - 1e-12) | (q > robot.upper + 1e-12))[0]
    if bad.size:
        i = int(bad[0])
        raise JointLimitError(f"{robot.joints[i]} = {q[i]:.6g} is outside its limits "
                              f"[{robot.lower[i]:.6g}, {robot.upper[i]:.6g}]", file=f.file, field=f._field(key),
                              which="start" if key.startswith("start") else "goal")
    return np.clip(q, robot.lower, robot.upper)


_PROBLEM_CACHE: dict[tuple, Problem] = {}


def load_problem(path: str | Path, robot_override: str | Path | None = None) -> Problem:
    """The problem at ``path``, read once per process while the file is unchanged.

    Why the cache: a run asks for its problems several times (ids, the start
    and goal check, jobs), and a big file takes seconds to parse. Each call
    gets its own copy of the joint vectors and lists.
    """
    path = Path(path)
    try:
        st = path.stat()
        key = (str(path.resolve()), st.st_mtime_ns, st.st_size, str(robot_override) if robot_override else None)
    except OSError:  # reported, with the file's name, by _read_problem
        key = None
    cached = _PROBLEM_CACHE.get(key) if key else None
    if cached is None:
        cached = _read_problem(path, robot_override)
        if key:
            _PROBLEM_CACHE[key] = cached
    return dataclasses.replace(cached, start=cached.start.copy(), goal=cached.goal.copy(),
                               other_joints=dict(cached.other_joints), notes=list(cached.notes))


def _read_problem(path: Path, robot_override: str | Path | None) -> Problem:
    f = Fields(load_yaml(path), path)
    f.reject_unknown(PROBLEM_FIELDS)
    base = path.parent
    robot_path = Path(robot_override) if robot_override else base / f.str("robot")
    robot = cached_robot(robot_path)
    scene_path = base / f.str("scene")
    scene = cached_scene(scene_path)
    notes: list[str] = []
    other: dict[str, float] = {}
    try:
        start, goal = _start_and_goal(f, base, robot, notes, other)
    except JointLimitError as exc:
        exc.problem_id = f.str("id", default=path.stem)
        raise
    return Problem(f.str("id", default=path.stem), str(path), robot, scene, start, goal, other, notes,
                   from_request=f.has("request"))


def _start_and_goal(f: Fields, base: Path, robot: RobotDescription, notes: list[str],
                    other: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
    if f.has("request"):
        if f.has("start") or f.has("goal"):
            raise f.error("request", "give either request or start/goal, not both")
        req_path = base / f.str("request")
        req = read_request(req_path)
        if req["group"] and robot.group and req["group"] != robot.group:
            raise UserError(f"group {req['group']!r} does not match the robot's {robot.group!r}",
                            file=str(req_path), field="group_name")
        rf = Fields({"start_state": req["start"] or "home", "goal_constraints": req["goal"]}, req_path)
        start = _joint_vector(req["start"] or "home", robot, rf, "start_state", lenient=True, notes=notes, other=other)
        goal = _joint_vector(req["goal"], robot, rf, "goal_constraints", lenient=True, notes=notes, other={})
    else:
        start = _joint_vector(f.require("start"), robot, f, "start", lenient=False, notes=notes, other=other)
        goal = _joint_vector(f.require("goal"), robot, f, "goal", lenient=False, notes=notes, other={})
    return start, goal
