"""Independent re-validation of solution paths: finer interpolation, the other engine's checker.

A planner only checks a motion at OMPL's resolution: the state space's
longest valid segment is ``segment_fraction`` (default 0.005, MoveIt's
default too) times the space's maximum extent (for our real vector spaces
the diagonal of the joint-limit box, ``|upper - lower|``), and the discrete
motion validator checks a segment at that spacing. A link can pass through
a thin obstacle between two checked states.

:class:`PathValidator` re-checks a path independently:

* every segment is cut into pieces ``factor`` times shorter than that
  spacing (default :data:`DEFAULT_FACTOR` = 10) and every piece's end state
  is checked, the waypoints included;
* with the *other* engine's collision checker (:func:`other_checker`):
  python-fcl (:mod:`hyperplan.robot.collision`) for paths of the native
  engine, the native FCL checker for paths of the Python engine;
* every state must also be inside the joint limits.

Paths planned with ``collision: vamp`` (VAMP's spheres, which are not
conservative) are re-validated on the meshes by the native engine's own FCL
checker, in the worker itself: a checker independent of the one that planned,
and fast enough to check every solution by default. By default at
:data:`VAMP_FACTOR` (1): the meshes at the motion validator's resolution, the
check a path planned on meshes gets (``docs/vamp.md``).

The two engines' OMPL builds must not share a process, and the native
checker is part of the native extension: in a process that loaded the
``ompl`` wheel (a Python-engine worker) the native checker runs in a child
process of its own (``python -m hyperplan.planning.validation``, one JSON request
per line on stdin, one :class:`Verdict` per line on stdout). python-fcl
needs no OMPL and runs in any process, the native worker's included.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from abc import ABC, abstractmethod
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from .. import constants
from ..engines import loaded_engine
from ..problems.problem import load_problem
from ..robot.model import RobotModel
from ..scene.octomap import scene_octree

DEFAULT_FACTOR = constants.VALIDATION_FACTOR
#: the default factor for paths planned with collision: vamp
VAMP_FACTOR = constants.VAMP_VALIDATION_FACTOR
DEFAULT_SEGMENT_FRACTION = constants.SEGMENT_FRACTION
CHECKERS = ("fcl", "native")
#: slack on the joint limits (a path's end states are clipped to them, interpolation is exact)
LIMIT_TOLERANCE = 1e-9


def other_checker(engine: str, collision: str = "mesh") -> str:
    """The checker that validates ``engine``'s paths: the one the engine does not plan with
    (for collision: vamp, the native engine's meshes)."""
    if engine == "native" and collision == "vamp":
        return "native"
    if engine == "native":
        return "fcl"
    if engine == "python":
        return "native"
    raise ValueError(f"no checker for engine {engine!r}")


def motion_resolution(lower: np.ndarray, upper: np.ndarray, segment_fraction: float) -> float:
    """OMPL's longest valid segment of a bounded real vector space: fraction x maximum extent."""
    return float(np.linalg.norm(np.asarray(upper, float) - np.asarray(lower, float))) * segment_fraction


def densify(states: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """States every ``step`` (or closer) along a piecewise-linear path, waypoints included.

    Returns ``(dense, segment, fraction)``: ``dense[m]`` lies on segment
    ``segment[m]`` (from waypoint k to k+1) at ``fraction[m]`` of its length;
    the last waypoint is segment K-1 at fraction 1.
    """
    states = np.asarray(states, dtype=float)
    if len(states) < 2:
        return states.copy(), np.zeros(len(states), dtype=int), np.zeros(len(states))
    delta = np.diff(states, axis=0)
    # A segment a whole number of steps long is cut into that many pieces, as OMPL's motion
    # validator cuts it: RRTConnect's extensions are exactly `range` long, 40 steps at the
    # defaults, and a rounding error in the norm made one piece more here, whose states the
    # planner never checked (MotionBenchMaker shelf 66 under collision: vamp).
    pieces = np.maximum(1, np.ceil(np.linalg.norm(delta, axis=1) / step - 1e-9)).astype(int)
    segment = np.repeat(np.arange(len(delta)), pieces)
    offsets = np.concatenate([[0], np.cumsum(pieces)[:-1]])
    fraction = (np.arange(len(segment)) - offsets[segment]) / pieces[segment]
    dense = states[segment] + fraction[:, None] * delta[segment]
    return (np.vstack([dense, states[-1:]]), np.concatenate([segment, [len(delta) - 1]]),
            np.concatenate([fraction, [1.0]]))


@dataclass
class Verdict:
    """The outcome of re-validating one path.

    When invalid, ``segment`` is the index of the first bad segment (from
    waypoint ``segment`` to ``segment + 1``), ``fraction`` where on it, and
    ``contact`` what collided ("link touches object", "link touches link")
    or which joint left its limits.
    """

    valid: bool
    states: int
    seconds: float
    checker: str
    factor: float
    segment: int | None = None
    fraction: float | None = None
    contact: str | None = None
    path: str = "raw"
    state: list[float] | None = None  # the first bad state (joint values), for reproducing it

    def describe(self, planner: str, problem: str) -> str:
        if self.valid:
            return f"{planner} on {problem}: {self.path} path valid ({self.states} states, {self.checker})"
        return (f"{planner} on {problem}: {self.path} path invalid at segment {self.segment} "
                f"(waypoints {self.segment}-{self.segment + 1}, {self.fraction:.3f} along it): "
                f"{self.contact} [{self.checker} checker, {self.factor:g}x finer]")

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


class StateChecker(ABC):
    """Collision checks of one problem's robot in its scene, for many states at once."""

    name = ""

    @abstractmethod
    def first_contact(self, states: np.ndarray) -> tuple[int, str] | None:
        """``(index, description)`` of the first state of ``states`` in collision, or None."""


class FclChecker(StateChecker):
    """python-fcl (:class:`~hyperplan.robot.collision.CollisionChecker`); needs no OMPL."""

    name = "fcl"

    def __init__(self, problem, representation: str = "mesh", resolution: float = constants.OCTOMAP_RESOLUTION):
        octree, obstacles = None, problem.scene.obstacles
        if representation == "octomap":
            octree, obstacles = scene_octree(problem.scene, resolution), []
        self._checker = RobotModel(problem.robot, problem.other_joints).checker(obstacles, octree)

    def first_contact(self, states):
        return self._checker.first_contact_many(states)


class NativeChecker(StateChecker):
    """The native engine's FCL checker (loads the native extension, and so its OMPL)."""

    name = "native"

    def __init__(self, problem, representation: str = "mesh", resolution: float = constants.OCTOMAP_RESOLUTION):
        # imported here: loading the native engine loads its OMPL, which must stay out of other processes
        from ..engines.native.engine import NativeEngine
        self._world = NativeEngine().prepare(problem.file, representation, resolution).world

    def first_contact(self, states):
        ok = self._world.is_valid_many(np.ascontiguousarray(states, dtype=float))
        bad = np.nonzero(~ok)[0]
        if not len(bad):
            return None
        m = int(bad[0])
        return m, self._world.contact(np.ascontiguousarray(states[m], dtype=float)) or "in collision"


def _can_load_here(checker: str) -> bool:
    """python-fcl anywhere; the native checker only where the native extension is loaded already
    (loading it elsewhere would keep that process from ever loading the ``ompl`` wheel)."""
    if checker == "fcl":
        return True
    return loaded_engine() == "native"


class PathValidator:
    """Re-validates paths with one checker kind, in this process when it may load it, else in a child.

    Problems and their checkers are loaded once and kept. Call :meth:`close`
    to end the child process, if one was started.
    """

    def __init__(self, checker: str, factor: float = DEFAULT_FACTOR,
                 segment_fraction: float = DEFAULT_SEGMENT_FRACTION, *, in_process: bool | None = None):
        if checker not in CHECKERS:
            raise ValueError(f"checker: expected one of {CHECKERS}, got {checker!r}")
        if not factor >= 1:
            raise ValueError(f"factor must be >= 1, got {factor!r}")
        self.checker = checker
        self.factor = float(factor)
        self.segment_fraction = float(segment_fraction)
        self._checkers: dict[tuple, tuple[Any, StateChecker]] = {}
        self._child: subprocess.Popen | None = None
        # None: decide by what this process has loaded; the child itself passes True
        self._local = _can_load_here(checker) if in_process is None else in_process

    def check(self, problem_file: str, states: np.ndarray, *, representation: str = "mesh",
              resolution: float = constants.OCTOMAP_RESOLUTION, path: str = "raw") -> Verdict:
        """Validate the piecewise-linear path through ``states`` (waypoints of the problem's planned joints)."""
        states = np.asarray(states, dtype=float)
        started = time.perf_counter()
        if not self._local:
            verdict = self._remote(problem_file, states, representation, resolution, path)
            verdict.seconds = time.perf_counter() - started  # the child's start-up included
            return verdict
        key = (str(problem_file), representation, resolution)
        if key not in self._checkers:
            problem = load_problem(problem_file)
            kind = FclChecker if self.checker == "fcl" else NativeChecker
            self._checkers[key] = (problem, kind(problem, representation, resolution))
        problem, checker = self._checkers[key]
        robot = problem.robot
        step = motion_resolution(robot.lower, robot.upper, self.segment_fraction) / self.factor
        dense, segment, fraction = densify(states, step)

        def verdict(m: int | None, contact: str | None) -> Verdict:
            bad = m is not None
            return Verdict(not bad, len(dense) if not bad else m + 1, time.perf_counter() - started,
                           self.checker, self.factor, int(segment[m]) if bad else None,
                           float(fraction[m]) if bad else None, contact, path,
                           [float(v) for v in dense[m]] if bad else None)

        out = (dense < robot.lower - LIMIT_TOLERANCE) | (dense > robot.upper + LIMIT_TOLERANCE)
        if out.any():
            m, i = (int(v) for v in np.argwhere(out)[0])
            return verdict(m, f"{robot.joints[i]} = {dense[m, i]:.6g} outside its limits "
                              f"[{robot.lower[i]:.6g}, {robot.upper[i]:.6g}]")
        hit = checker.first_contact(dense)
        return verdict(*hit) if hit else verdict(None, None)

    # -- the child process --------------------------------------------------
    def _remote(self, problem_file, states, representation, resolution, path) -> Verdict:
        if self._child is None or self._child.poll() is not None:
            cmd = [sys.executable, "-m", "hyperplan.planning.validation", "--checker", self.checker,
                   "--factor", repr(self.factor), "--segment-fraction", repr(self.segment_fraction)]
            self._child = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                           env=dict(os.environ, PYTHONUNBUFFERED="1"))
        request = {"problem": str(problem_file), "states": states.tolist(), "representation": representation,
                   "resolution": resolution, "path": path}
        self._child.stdin.write((json.dumps(request) + "\n").encode())
        self._child.stdin.flush()
        line = self._child.stdout.readline()
        if not line:
            self.close()
            raise RuntimeError(f"the {self.checker} validation process died")
        reply = json.loads(line)
        if "error" in reply:
            raise RuntimeError(f"{self.checker} validation process: {reply['error']}")
        return Verdict(**reply)

    def close(self) -> None:
        if self._child is not None:
            try:
                self._child.stdin.close()
                self._child.wait(timeout=5)
            except (OSError, subprocess.TimeoutExpired):
                self._child.kill()
                self._child.wait()
            self._child = None


def serve(checker: str, factor: float, segment_fraction: float) -> int:
    """Answer validation requests on stdin (the child side of :class:`PathValidator`)."""
    out = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)  # whatever the libraries print goes to stderr, not into the replies
    validator = PathValidator(checker, factor, segment_fraction, in_process=True)
    for line in sys.stdin:
        if not line.strip():
            continue
        req = json.loads(line)
        try:
            v = validator.check(req["problem"], np.array(req["states"], dtype=float),
                                representation=req["representation"], resolution=req["resolution"],
                                path=req["path"])
            out.write(json.dumps(v.to_dict()) + "\n")
        except Exception as exc:  # noqa: BLE001 - the parent raises it with this message
            out.write(json.dumps({"error": f"{type(exc).__name__}: {exc}"}) + "\n")
    out.flush()
    os._exit(0)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m hyperplan.planning.validation")
    parser.add_argument("--checker", choices=CHECKERS, required=True)
    parser.add_argument("--factor", type=float, default=DEFAULT_FACTOR)
    parser.add_argument("--segment-fraction", type=float, default=DEFAULT_SEGMENT_FRACTION)
    args = parser.parse_args(argv)
    return serve(args.checker, args.factor, args.segment_fraction)


if __name__ == "__main__":
    sys.exit(main())
