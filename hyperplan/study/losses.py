"""Loss functions over run records: ``L_q``, ``D_q`` and ``C_q`` (paper section III-B).

A loss turns the run records of one job (one configuration, one budget ``t``,
several problems) into one number per problem and their mean over problems::

    loss = get_loss("L_q", q=0.7)
    per_problem = loss.per_problem(records_by_problem, budget)   # {problem: float}
    value = loss.aggregate(per_problem)                          # mean over problems

``loss.mode`` tells the worker how to produce the records (``speed`` or
``convergence``). Only ``exact`` runs count as solved, their times clipped to
the limit. The formulas, the defaults (``q = 0.7``, ``m = 10``, ``l_max``) and
why they were chosen are in ``docs/losses.md``.

Bad loss parameters are :class:`~hyperplan.errors.UserError`; records that
break the run-record contract (wrong problem, duplicate runs, missing data)
are caller bugs and raise :class:`ValueError`.
"""

from __future__ import annotations

import math
from numbers import Integral, Real
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from hyperplan import constants
from hyperplan.errors import UserError
from hyperplan.planning.records import EXACT, RunRecord

SPEED = "speed"
CONVERGENCE = "convergence"

DEFAULT_Q = constants.Q
DEFAULT_M = constants.M
DEFAULT_L_MAX = constants.L_MAX


def quantile(values: Sequence[float], q: float) -> float:
    """q-quantile with numpy's default linear interpolation."""
    if len(values) == 0:
        raise ValueError("quantile of no values")
    return float(np.quantile(np.asarray(values, dtype=float), q))


def _as_records(records: Iterable[RunRecord | Mapping[str, Any]]) -> list[RunRecord]:
    return [r if isinstance(r, RunRecord) else RunRecord.from_dict(r) for r in records]


def _check_budget(budget: Any) -> float:
    if isinstance(budget, bool) or not isinstance(budget, Real) or not math.isfinite(budget) \
            or budget <= 0:
        raise ValueError(f"budget must be a finite number > 0, got {budget!r}")
    return float(budget)


def _check_records(problem: str, records: list[RunRecord]) -> list[RunRecord]:
    if not records:
        raise ValueError(f"problem {problem!r}: no run records")
    seen = set()
    for r in records:
        if r.problem != problem:
            raise ValueError(f"problem {problem!r}: got a record of problem {r.problem!r}")
        if r.run in seen:
            raise ValueError(f"problem {problem!r}: duplicate run index {r.run}")
        seen.add(r.run)
    return sorted(records, key=lambda r: r.run)


def smallest_goal_distance(records: Iterable[RunRecord]) -> float | None:
    """The smallest finite goal distance among the runs, or None if none has one."""
    ds = [r.goal_distance for r in records
          if r.goal_distance is not None and math.isfinite(r.goal_distance)]
    return min(ds) if ds else None


class Loss:
    """A loss function: per-problem values from run records, and their mean."""

    name: str = ""
    mode: str = SPEED
    description: str = ""

    def __init__(self, q: float | None = None, l_max: float | None = None, *,
                 file: str | None = None):
        self.q = _check_q(DEFAULT_Q if q is None else q, file)
        self.l_max = _check_l_max(DEFAULT_L_MAX[self.name] if l_max is None else l_max, file)

    # -- what the worker needs -------------------------------------------------
    @property
    def m(self) -> int | None:
        """Number of runs per problem in convergence mode (None in speed mode)."""
        return None

    def run_time_limit(self, budget: float) -> float:
        """Time limit of one planning run: t in speed mode (shared by re-plans), t/m otherwise."""
        return _check_budget(budget)

    def params(self) -> dict[str, Any]:
        """The loss's settings, for storing with a run."""
        return {"name": self.name, "q": self.q, "l_max": self.l_max}

    # -- computing ---------------------------------------------------------------
    def problem_loss(self, problem: str, records: Iterable[RunRecord | Mapping[str, Any]],
                     budget: float) -> float:
        """The loss of one problem from its run records at budget t."""
        t = _check_budget(budget)
        recs = _check_records(problem, _as_records(records))
        return float(self._problem_loss(problem, recs, t))

    def per_problem(self, records_by_problem: Mapping[str, Iterable[RunRecord | Mapping[str, Any]]],
                    budget: float) -> dict[str, float]:
        """``{problem: loss}`` for every problem of the job."""
        if not records_by_problem:
            raise ValueError("no problems")
        return {p: self.problem_loss(p, recs, budget) for p, recs in records_by_problem.items()}

    def aggregate(self, per_problem: Mapping[str, float]) -> float:
        """The loss over the set of problems: the mean of the per-problem losses."""
        values = list(per_problem.values())
        if not values:
            raise ValueError("no per-problem losses to aggregate")
        for p, v in per_problem.items():
            if not math.isfinite(v):
                raise ValueError(f"problem {p!r}: loss {v!r} is not finite")
        return float(sum(values) / len(values))

    def evaluate(self, records_by_problem, budget) -> tuple[float, dict[str, float]]:
        """``(aggregate, per_problem)`` in one call."""
        per = self.per_problem(records_by_problem, budget)
        return self.aggregate(per), per

    def _problem_loss(self, problem: str, records: list[RunRecord], t: float) -> float:
        raise NotImplementedError

    def __repr__(self) -> str:
        args = ", ".join(f"{k}={v!r}" for k, v in self.params().items() if k != "name")
        return f"{type(self).__name__}({args})"


class SpeedLoss(Loss):
    """L_q: q-quantile of solve times; t + d² (or t + ℓ_max) when nothing was solved."""

    name = "L_q"
    mode = SPEED
    description = "planning speed"

    def _problem_loss(self, problem, records, t):
        solved = [min(r.time, t) for r in records if r.status == EXACT]
        if solved:
            return quantile(solved, self.q)
        d = smallest_goal_distance(records)
        return t + d * d if d is not None else t + self.l_max


class SpeedExecutionLoss(Loss):
    """D_q: q-quantile of planning time + trajectory duration over the solved runs."""

    name = "D_q"
    mode = SPEED
    description = "planning plus execution time"

    def _problem_loss(self, problem, records, t):
        solved = []
        for r in records:
            if r.status != EXACT:
                continue
            if r.duration is None:
                raise ValueError(f"problem {problem!r}, run {r.run}: exact run without a duration")
            solved.append(min(r.time, t) + r.duration)
        if solved:
            return quantile(solved, self.q)
        d = smallest_goal_distance(records)
        return t + self.l_max + d * d if d is not None else t + 2 * self.l_max


class ConvergenceLoss(Loss):
    """C_q: q-quantile over m runs of t/m s of the normalised area under best cost."""

    name = "C_q"
    mode = CONVERGENCE
    description = "convergence to optimality"

    def __init__(self, q: float | None = None, l_max: float | None = None,
                 m: int | None = None, *, file: str | None = None):
        super().__init__(q, l_max, file=file)
        self._m = _check_m(DEFAULT_M if m is None else m, file)

    @property
    def m(self) -> int:
        return self._m

    def run_time_limit(self, budget):
        return _check_budget(budget) / self._m

    def params(self):
        return {**super().params(), "m": self._m}

    def run_loss(self, record: RunRecord, run_length: float) -> float:
        """C_j for one run of ``run_length`` = T seconds."""
        T = run_length
        if record.status != EXACT:
            d = record.goal_distance
            if d is not None and math.isfinite(d):
                return self.l_max + d * d
            return 2 * self.l_max
        points = list(record.cost_over_time)
        if not points:
            if record.length is None:
                raise ValueError(f"problem {record.problem!r}, run {record.run}: exact run "
                                 "with neither cost_over_time nor length")
            points = [(record.time, record.length)]
        t0 = min(points[0][0], T)
        area = t0 * points[0][1]
        for k, (s, c) in enumerate(points):
            start = min(s, T)
            end = min(points[k + 1][0], T) if k + 1 < len(points) else T
            area += c * (end - start)
        return area / T

    def _problem_loss(self, problem, records, t):
        if len(records) != self._m:
            raise ValueError(f"problem {problem!r}: C_q needs exactly m={self._m} runs, "
                             f"got {len(records)}")
        T = t / self._m
        return quantile([self.run_loss(r, T) for r in records], self.q)


#: Canonical name -> class.
LOSSES: dict[str, type[Loss]] = {
    "L_q": SpeedLoss,
    "D_q": SpeedExecutionLoss,
    "C_q": ConvergenceLoss,
}
#: Accepted aliases (matched case-insensitively, like the canonical names).
ALIASES = {
    "speed": "L_q",
    "speed_execution": "D_q",
    "convergence": "C_q",
}


def canonical_name(name: str, *, file: str | None = None) -> str:
    """``"L_q"``, ``"D_q"`` or ``"C_q"`` for a name or alias; UserError otherwise."""
    if isinstance(name, str):
        key = name.strip().lower()
        for canon in LOSSES:
            if key == canon.lower():
                return canon
        if key in ALIASES:
            return ALIASES[key]
    choices = ", ".join([*LOSSES, *ALIASES])
    raise UserError(f"unknown loss {name!r} (expected one of: {choices})", file=file, field="loss.name")


def get_loss(name: str, *, q: float | None = None, l_max: float | None = None,
             m: int | None = None, file: str | None = None) -> Loss:
    """The loss called ``name`` with its settings (None = the documented default).

    ``m`` applies only to ``C_q``; giving it for a speed loss is a UserError.
    ``file`` names the config file in error messages.
    """
    canon = canonical_name(name, file=file)
    cls = LOSSES[canon]
    if cls is ConvergenceLoss:
        return cls(q, l_max, m, file=file)
    if m is not None:
        raise UserError(f"m (number of runs) applies only to C_q, not to {canon}",
                        file=file, field="loss.m")
    return cls(q, l_max, file=file)


def _check_q(q: Any, file: str | None) -> float:
    if isinstance(q, bool) or not isinstance(q, Real) or not (0.0 <= float(q) <= 1.0):
        raise UserError(f"must be a number in [0, 1], got {q!r}", file=file, field="loss.q")
    return float(q)


def _check_l_max(l_max: Any, file: str | None) -> float:
    if isinstance(l_max, bool) or not isinstance(l_max, Real) or not math.isfinite(l_max) \
            or l_max <= 0:
        raise UserError(f"must be a finite number > 0, got {l_max!r}", file=file, field="loss.l_max")
    return float(l_max)


def _check_m(m: Any, file: str | None) -> int:
    if isinstance(m, bool) or not isinstance(m, Integral) or m < 1:
        raise UserError(f"must be an integer >= 1, got {m!r}", file=file, field="loss.m")
    return int(m)
