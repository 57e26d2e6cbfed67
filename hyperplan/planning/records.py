"""The run record: what one planning run produced (every engine emits exactly this).

A job asks a worker to plan on some problems with one planner configuration and
a budget ``t`` (seconds). For every planning run the worker emits one
:class:`RunRecord`; the loss functions (:mod:`hyperplan.study.losses`) turn the
records of a job into one number.

Fields::

    problem            problem id
    run                index of the run within the job (0, 1, ...), per problem
    status             exact | approximate | timeout | crash | invalid_start | invalid_goal
                       | invalid_path
    time               seconds the planner spent on this run
    length             joint-space length of the path (None when there is no path)
    simplified_length  length after path simplification (None when not simplified)
    duration           execution time (s) of the (simplified) path under the
                       joint velocity limits (None when there is no path)
    goal_distance      distance d from the best path's end to the goal
    cost_over_time     [[seconds, best cost], ...] for anytime planners, else []
    checks             number of validity checks made

Semantics the engines, the worker and the losses agree on:

* **Mode ``speed``** (losses ``L_q``, ``D_q``): the worker re-plans the same
  problem until the budget ``t`` is used up, each run getting the time that
  is left. Every run except possibly the last is ``exact``. The last, cut-off
  run (status ``approximate`` or ``timeout``) is *kept* in the record list: it
  carries the goal distance ``d`` of the best approximate solution, which the
  losses need when nothing was solved. It does **not** count as a solved run.
* **Mode ``convergence``** (loss ``C_q``): the worker makes exactly ``m`` runs
  of ``t/m`` seconds each (an anytime planner keeps improving until its time
  is up); ``cost_over_time`` holds the best cost after each improvement, with
  seconds measured from the start of that run. A cost holds from its point
  until the next one.
* ``goal_distance`` is ``0`` for ``exact``; the OMPL solution difference for
  ``approximate`` (and for ``timeout`` when OMPL kept an approximate path);
  and ``None`` when the planner produced no path at all (``crash``,
  ``invalid_start``, ``invalid_goal``, a ``timeout`` without any path).
  Non-finite distances are not allowed: use ``None``.
* ``crash`` is a planning run that failed inside an otherwise working job
  (e.g. the planner raised); the losses treat it as unsolved with unknown
  ``d``. A worker that dies is an evaluation-level failure, not a record.
* ``invalid_start`` / ``invalid_goal``: the problem cannot be planned (the
  start or goal state is in collision or out of bounds); no path, d unknown.
  In ``convergence`` mode the worker still emits ``m`` records.
* ``invalid_path``: the planner reported an exact solution, but the
  independent re-validation of :mod:`hyperplan.planning.validation` (asked for by
  ``validate_paths``) found a state on it in collision or outside the joint
  limits. Unsolved, d unknown (the path is not a valid path to anywhere);
  ``time``, ``length`` and ``duration`` stay as the planner reported them.
  In ``speed`` mode re-planning goes on after such a run, so it may sit
  anywhere in the record list, not only last.

:meth:`RunRecord.from_dict` validates data coming from a worker or a file; a
missing or unknown field, an unknown status or a bad value is a
:class:`~hyperplan.errors.UserError` naming the field. Construction checks
the same rules, so a ``RunRecord`` is always valid.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from numbers import Integral, Real
from typing import Any, Mapping

from hyperplan.errors import UserError

EXACT = "exact"
APPROXIMATE = "approximate"
TIMEOUT = "timeout"
CRASH = "crash"
INVALID_START = "invalid_start"
INVALID_GOAL = "invalid_goal"
INVALID_PATH = "invalid_path"

#: Every status a run record may carry (a run status; see :mod:`hyperplan.planning.statuses` for evaluation statuses).
STATUSES = (EXACT, APPROXIMATE, TIMEOUT, CRASH, INVALID_START, INVALID_GOAL, INVALID_PATH)


def shown(status: str) -> str:
    """A run status as printed for a user: upper case, as evaluation statuses (SUCCESS, CRASHED)
    print beside it; stores, records and JSON keep the stored lower case."""
    return status.upper()


@dataclass(frozen=True)
class RunRecord:
    """One planning run. See the module docstring for the semantics."""

    problem: str
    run: int
    status: str
    time: float
    length: float | None
    simplified_length: float | None
    duration: float | None
    goal_distance: float | None
    cost_over_time: tuple[tuple[float, float], ...]
    checks: int

    def __post_init__(self) -> None:
        _check(self)

    def invalidated(self) -> "RunRecord":
        """This exact run as ``invalid_path`` (re-validation rejected its path)."""
        if self.status != EXACT:
            raise ValueError(f"only an exact run can have an invalid path, not a {self.status!r} one")
        return replace(self, status=INVALID_PATH, goal_distance=None)

    @property
    def solved(self) -> bool:
        """True for an exact solution (the only status that counts as solved)."""
        return self.status == EXACT

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict with exactly the fields above."""
        return {
            "problem": self.problem,
            "run": self.run,
            "status": self.status,
            "time": self.time,
            "length": self.length,
            "simplified_length": self.simplified_length,
            "duration": self.duration,
            "goal_distance": self.goal_distance,
            "cost_over_time": [[s, c] for s, c in self.cost_over_time],
            "checks": self.checks,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], *, file: str | None = None,
                  prefix: str = "") -> "RunRecord":
        """Build a validated record from a dict (e.g. parsed JSON).

        ``file`` and ``prefix`` (e.g. ``"records[3]."``) locate the record in
        error messages.
        """
        if not isinstance(data, Mapping):
            raise UserError(f"a run record must be a mapping, got {type(data).__name__}",
                            file=file, field=prefix.rstrip(".") or None)
        for name in FIELD_NAMES:
            if name not in data:
                raise UserError("missing field of the run record", file=file, field=prefix + name)
        for name in data:
            if name not in FIELD_NAMES:
                raise UserError(f"unknown field of the run record (expected one of: "
                                f"{', '.join(FIELD_NAMES)})", file=file, field=prefix + str(name))
        try:
            return cls(**{name: data[name] for name in FIELD_NAMES})
        except UserError as err:
            raise UserError(err.detail, file=file, field=prefix + (err.field or "")) from None


FIELD_NAMES = tuple(f.name for f in fields(RunRecord))


def _number(value: Any, name: str, *, optional: bool = False) -> float | None:
    if value is None:
        if optional:
            return None
        raise UserError("must be a number, got null", field=name)
    if isinstance(value, bool) or not isinstance(value, Real):
        raise UserError(f"must be a number, got {value!r}", field=name)
    value = float(value)
    if not math.isfinite(value):
        hint = " (use null when there is none)" if optional else ""
        raise UserError(f"must be finite, got {value!r}{hint}", field=name)
    if value < 0:
        raise UserError(f"must be >= 0, got {value!r}", field=name)
    return value


def _integer(value: Any, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, Integral):
        raise UserError(f"must be an integer, got {value!r}", field=name)
    if value < 0:
        raise UserError(f"must be >= 0, got {value!r}", field=name)
    return int(value)


def _check(rec: RunRecord) -> None:
    """Validate and normalise a record in place (frozen: via object.__setattr__)."""
    put = object.__setattr__
    if not isinstance(rec.problem, str) or not rec.problem:
        raise UserError(f"must be a non-empty string, got {rec.problem!r}", field="problem")
    put(rec, "run", _integer(rec.run, "run"))
    if rec.status not in STATUSES:
        raise UserError(f"unknown status {rec.status!r} (expected one of: {', '.join(STATUSES)})",
                        field="status")
    put(rec, "time", _number(rec.time, "time"))
    for name in ("length", "simplified_length", "duration", "goal_distance"):
        put(rec, name, _number(getattr(rec, name), name, optional=True))
    if rec.status == EXACT and rec.goal_distance != 0.0:
        raise UserError(f"must be 0 for an exact solution, got {rec.goal_distance!r}",
                        field="goal_distance")
    put(rec, "checks", _integer(rec.checks, "checks"))

    cot = rec.cost_over_time
    if not isinstance(cot, (list, tuple)):
        raise UserError(f"must be a list of [seconds, cost] pairs, got {cot!r}", field="cost_over_time")
    points = []
    last = 0.0
    for i, point in enumerate(cot):
        where = f"cost_over_time[{i}]"
        if not isinstance(point, (list, tuple)) or len(point) != 2:
            raise UserError(f"must be a [seconds, cost] pair, got {point!r}", field=where)
        seconds = _number(point[0], where + "[0]")
        cost = _number(point[1], where + "[1]")
        if seconds < last:
            raise UserError(f"seconds must not decrease ({seconds!r} after {last!r})", field=where)
        last = seconds
        points.append((seconds, cost))
    put(rec, "cost_over_time", tuple(points))
