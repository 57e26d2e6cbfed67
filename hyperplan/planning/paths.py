"""Solution paths: joint waypoints with joint names, in our YAML/JSON or as a MoveIt trajectory.

Our format (``.yaml`` or ``.json``, the same fields)::

    robot: fetch                     # the robot's name (robots/*.yaml ``name``)
    problem: fetch-box-0001          # where the path came from (informative)
    planner: RRTConnect
    engine: native
    run: 0
    kind: simplified                 # raw (the planner's) or simplified
    joints: [torso_lift_joint, ...]  # the planned joints, in the order of each waypoint
    waypoints:                       # one row per waypoint, radians / metres
      - [0.1, 1.32, ...]
    duration: 3.41                   # seconds, under the robot's velocity limits

The MoveIt format is a ``moveit_msgs/RobotTrajectory`` message in YAML
(ROS 1 field names, as MotionBenchMaker's files use): a
``joint_trajectory`` with ``joint_names`` and one point per waypoint whose
``time_from_start`` comes from :func:`segment_durations`, the same timing
as the ``duration`` of a run record (and so of the ``D_q`` loss): each
segment takes as long as its slowest joint needs at its velocity limit.
Velocities and accelerations are left empty (that timing has infinite
acceleration, so the velocity is undefined at a waypoint); MoveIt's time
parameterisation fills them in when a controller needs them.

:func:`read_path` reads either format back and checks it against a
problem's robot: robot name, joint names, joint limits. A mismatch is a
:class:`~hyperplan.errors.UserError` naming the file and the field.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from ..errors import UserError
from ..robot.description import RobotDescription
from ..yamlio import load_yaml

RAW = "raw"
SIMPLIFIED = "simplified"
KINDS = (RAW, SIMPLIFIED)
FORMATS = ("hyperplan", "moveit")
#: slack on joint limits when reading a file: values are printed with finite precision
LIMIT_TOLERANCE = 1e-6


def segment_durations(states: np.ndarray, velocity_limits: np.ndarray) -> np.ndarray:
    """Seconds per segment of a piecewise-linear joint path: the slowest joint at its velocity limit.

    Their sum is a run record's ``duration`` (both engines time paths this way).
    """
    states = np.asarray(states, dtype=float)
    if len(states) < 2:
        return np.zeros(0)
    return (np.abs(np.diff(states, axis=0)) / np.asarray(velocity_limits, dtype=float)).max(axis=1)


def path_duration(states: np.ndarray, velocity_limits: np.ndarray) -> float:
    """A run record's ``duration``: the time to follow the path with every joint within its velocity limit.

    Infinite acceleration; a time parameterisation with acceleration limits
    would only add to it. The Python engine calls this; the native engine's
    C++ (``pathDuration`` in planning.cpp) computes the same, and
    tests/engines/test_native.py checks it against this on its own paths.
    """
    return float(segment_durations(states, velocity_limits).sum())


@dataclass
class SolutionPath:
    """The waypoints of one solution, with the joint names they are in."""

    robot: str
    joints: list[str]
    waypoints: np.ndarray  # (N, dof)
    kind: str = RAW
    problem: str = ""
    planner: str = ""
    engine: str = ""
    run: int = 0
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        self.waypoints = np.asarray(self.waypoints, dtype=float).reshape(-1, len(self.joints))
        if self.kind not in KINDS:
            raise ValueError(f"kind: expected one of {KINDS}, got {self.kind!r}")

    def length(self) -> float:
        """Joint-space (Euclidean) length, as OMPL measures a path in a real vector space."""
        return float(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1).sum())

    def times(self, velocity_limits: np.ndarray) -> np.ndarray:
        """``time_from_start`` of every waypoint (seconds)."""
        return np.concatenate([[0.0], np.cumsum(segment_durations(self.waypoints, velocity_limits))])

    def to_dict(self, velocity_limits: np.ndarray | None = None) -> dict[str, Any]:
        d: dict[str, Any] = {"robot": self.robot, "problem": self.problem, "planner": self.planner,
                             "engine": self.engine, "run": int(self.run), "kind": self.kind,
                             "joints": list(self.joints),
                             "waypoints": [[float(v) for v in row] for row in self.waypoints]}
        if velocity_limits is not None:
            d["duration"] = float(self.times(velocity_limits)[-1])
        d.update(self.extra)
        return d


def moveit_trajectory(path: SolutionPath, velocity_limits: np.ndarray, frame_id: str = "") -> dict[str, Any]:
    """A ``moveit_msgs/RobotTrajectory`` as a dict (ROS 1 ``secs``/``nsecs`` durations)."""
    points = []
    for q, t in zip(path.waypoints, path.times(velocity_limits)):
        secs = int(math.floor(t))
        nsecs = int(round((t - secs) * 1e9))
        if nsecs >= 1_000_000_000:
            secs, nsecs = secs + 1, nsecs - 1_000_000_000
        points.append({"positions": [float(v) for v in q], "velocities": [], "accelerations": [],
                       "effort": [], "time_from_start": {"secs": secs, "nsecs": nsecs}})
    header = {"seq": 0, "stamp": {"secs": 0, "nsecs": 0}, "frame_id": frame_id}
    return {"joint_trajectory": {"header": header, "joint_names": list(path.joints), "points": points},
            "multi_dof_joint_trajectory": {"header": dict(header), "joint_names": [], "points": []}}


def write_path(path: SolutionPath, out: str | Path, robot: RobotDescription, fmt: str = "hyperplan") -> Path:
    """Write ``path`` to ``out``: ``.json`` or YAML in our format, or a MoveIt trajectory YAML."""
    out = Path(out)
    if fmt not in FORMATS:
        raise UserError(f"expected one of {', '.join(FORMATS)}, got {fmt!r}", field="--format")
    if fmt == "moveit":
        if out.suffix.lower() == ".json":
            raise UserError("a MoveIt trajectory is written as YAML; use a .yaml file name", field="--path")
        data = moveit_trajectory(path, robot.velocity_limits, frame_id=robot.root_link)
    else:
        data = path.to_dict(robot.velocity_limits)
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix.lower() == ".json":
        out.write_text(json.dumps(data, indent=1) + "\n")
    else:
        out.write_text(yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=120))
    return out


def _waypoint_rows(raw: Any, dof: int, file: str, where: str) -> np.ndarray:
    if not isinstance(raw, list) or len(raw) < 2:
        raise UserError("expected a list of at least two waypoints", file=file, field=where)
    rows = []
    for k, row in enumerate(raw):
        if not isinstance(row, list) or len(row) != dof:
            raise UserError(f"expected {dof} joint values, got {row!r:.80}", file=file, field=f"{where}[{k}]")
        for v in row:
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise UserError(f"expected finite numbers, got {v!r}", file=file, field=f"{where}[{k}]")
        rows.append([float(v) for v in row])
    return np.array(rows)


def read_path(file: str | Path, robot: RobotDescription) -> SolutionPath:
    """Read a path file (our format or a MoveIt RobotTrajectory/JointTrajectory) for ``robot``.

    Waypoints come back in the robot's joint order. Checked: the robot name
    (our format), that the joint names are exactly the robot's planned
    joints, and that every waypoint is inside the joint limits.
    """
    file = str(file)
    data = load_yaml(file)
    if not isinstance(data, dict):
        raise UserError(f"expected a mapping, got {type(data).__name__}", file=file)
    if "joint_trajectory" in data or "joint_names" in data:
        traj = data.get("joint_trajectory", data)
        prefix = "joint_trajectory." if "joint_trajectory" in data else ""
        if not isinstance(traj, dict):
            raise UserError("expected a mapping", file=file, field="joint_trajectory")
        names = traj.get("joint_names")
        names_field = prefix + "joint_names"
        points = traj.get("points")
        if not isinstance(points, list):
            raise UserError("expected a list of trajectory points", file=file, field=prefix + "points")
        raw = []
        for k, p in enumerate(points):
            if not isinstance(p, dict) or "positions" not in p:
                raise UserError("expected a point with positions", file=file, field=f"{prefix}points[{k}]")
            raw.append(p["positions"])
        where = prefix + "points"
        meta: dict[str, Any] = {}
    else:
        for key in ("joints", "waypoints"):
            if key not in data:
                raise UserError("missing field (a path file has joints and waypoints)", file=file, field=key)
        name = data.get("robot")
        if name is not None and name != robot.name:
            raise UserError(f"the path is for robot {name!r}, the problem's robot is {robot.name!r}",
                            file=file, field="robot")
        names, names_field, raw, where = data["joints"], "joints", data["waypoints"], "waypoints"
        meta = {k: data[k] for k in ("problem", "planner", "engine", "run") if k in data}
        if data.get("kind", RAW) not in KINDS:
            raise UserError(f"expected one of {', '.join(KINDS)}, got {data.get('kind')!r}", file=file, field="kind")
        meta["kind"] = data.get("kind", RAW)
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise UserError("expected a list of joint names", file=file, field=names_field)
    unknown = [n for n in names if n not in robot.joints]
    missing = [n for n in robot.joints if n not in names]
    if unknown or missing or len(names) != len(set(names)):
        what = []
        if unknown:
            what.append(f"not planned joints of {robot.name}: {', '.join(unknown)}")
        if missing:
            what.append(f"missing: {', '.join(missing)}")
        if len(names) != len(set(names)):
            what.append("a joint is named twice")
        raise UserError(f"{'; '.join(what)} (expected {', '.join(robot.joints)})", file=file, field=names_field)
    rows = _waypoint_rows(raw, len(names), file, where)
    order = [names.index(j) for j in robot.joints]
    rows = rows[:, order]
    low = rows < robot.lower - LIMIT_TOLERANCE
    high = rows > robot.upper + LIMIT_TOLERANCE
    bad = np.argwhere(low | high)
    if len(bad):
        k, i = (int(v) for v in bad[0])
        raise UserError(f"{robot.joints[i]} = {rows[k, i]:.6g} is outside its limits "
                        f"[{robot.lower[i]:.6g}, {robot.upper[i]:.6g}]", file=file, field=f"{where}[{k}]")
    rows = np.clip(rows, robot.lower, robot.upper)
    return SolutionPath(robot.name, list(robot.joints), rows, **meta)
