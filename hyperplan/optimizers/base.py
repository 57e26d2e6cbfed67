"""The optimizer contract: ask for jobs, tell their losses, replay to resume.

An :class:`Optimizer` proposes jobs, each a (configuration, budget) pair
with a stable string id, and learns from their losses:

``ask() -> Job | None``
    The next job to run. ``None`` means nothing can be issued until some
    pending job is told (or the optimizer is :attr:`~Optimizer.finished`).
    Several jobs may be asked before any is told: evaluations may run in
    parallel and finish in any order.
``tell(job_id, loss, status=Status.SUCCESS)``
    The outcome of an asked job. ``status`` is a :class:`Status`; for
    ``CRASHED``, ``TIMEOUT`` and ``MEMOUT`` the loss is ignored (it may be
    ``None``) and the job counts as the worst loss, ``+inf``, for the model
    and for promotion. A ``SUCCESS`` loss must be a finite number. Telling an
    unknown job, or one already told, is a bug (``ValueError``).
``finished``
    True when every job the optimizer will ever issue has been told.
``total_jobs``
    How many jobs it will issue in all, or ``None`` when that is not fixed.
``pending_jobs()``
    Jobs asked but not told yet, in the order they were asked.
``replay(events)``
    Resume: the optimizer is a deterministic function of its seed, its
    settings and the sequence of ask/tell calls; all randomness comes from
    one ``numpy.random.Generator`` seeded at construction. ``replay`` takes
    the logged events of an earlier run, in order,
    ``("ask", job_id[, config])`` and ``("tell", job_id, loss, status)``,
    re-issues each ask and checks that the re-issued job has the logged id
    (and config, when logged), applies each tell, and leaves the jobs that
    were asked but never told pending, for the driver to re-run (see
    ``pending_jobs()``). A mismatch means the search space, seed or settings
    differ from the logged run, and is a :class:`~hyperplan.errors.UserError`.

Confirmation (``confirm = k > 1``): losses of planners are heavy-tailed (a
configuration that fails one problem in a few sessions scores t + l_max
there and near its best otherwise), so the best single loss at the largest
budget is mostly the luckiest draw. With ``k > 1``, a configuration whose
mean loss at the largest budget beats the incumbent's is re-evaluated there
(jobs ``"<id>-r<j>"``, asked before any new job; one challenger at a time,
the one of lowest mean) until it has ``k`` evaluations or its mean no
longer beats the incumbent's. The incumbent is the configuration of lowest
mean among those evaluated ``k`` times there, or among all while none is
(:func:`select_incumbent`). Repeats are told like any job but do not reach
the subclass's schedule; ``total_jobs`` and ``total_budget`` do not count
them.

Subclasses implement ``_next_job()`` (returns a new job or ``None``),
``_on_result(result)``, ``_finished`` (the schedule is done) and
``max_budget``; ``_on_repeat(result)`` sees the repeats.
"""

from __future__ import annotations

import math
import re
from abc import ABC, abstractmethod
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from hyperplan.errors import UserError
from hyperplan.optimizers.incumbent import lowest_mean, same_budget, config_key, select_incumbent
from hyperplan.optimizers.space import SearchSpace
from hyperplan.planning.statuses import Status

__all__ = ["DEFAULT_CONFIRM", "Job", "Optimizer", "Result", "Status", "config_key", "configs_equal",
           "is_repeat", "repeat_id", "select_incumbent"]

#: evaluations at the largest budget a configuration needs to be the incumbent (1: HpBandSter's rule,
#: the best single loss); docs/results/optimizers.md, "The winner's curse", has the figures behind 2
DEFAULT_CONFIRM = 2


@dataclass(frozen=True)
class Job:
    """One evaluation the optimizer asks for: ``config`` at ``budget`` seconds.

    (The :class:`~hyperplan.planning.job.PlanningJob` a worker runs is made from it.)

    ``id`` is ``"<iteration>-<config>-<rung>"``: the Hyperband iteration, the
    index of the configuration within that iteration, and the rung (stage of
    successive halving, 0 = first). ``bracket`` is Hyperband's ``s`` (number
    of promotions the bracket allows). ``model_based`` tells whether the
    configuration came from a model (BOHB) rather than uniform sampling.
    """

    id: str
    config: Mapping[str, Any]
    budget: float
    iteration: int
    bracket: int
    rung: int
    config_index: int
    model_based: bool = False


@dataclass(frozen=True)
class Result:
    """A told job."""

    job: Job
    loss: float | None
    status: Status

    @property
    def model_loss(self) -> float:
        """The loss the optimizer uses: ``loss`` on SUCCESS, else +inf."""
        return float(self.loss) if self.status is Status.SUCCESS else math.inf


def configs_equal(a: Mapping[str, Any], b: Mapping[str, Any]) -> bool:
    """Same keys and values; floats equal to 12 significant digits (text logs)."""
    if set(a) != set(b):
        return False
    for k, x in a.items():
        y = b[k]
        if isinstance(x, (bool, np.bool_)) or isinstance(y, (bool, np.bool_)):
            if not (isinstance(x, (bool, np.bool_)) and isinstance(y, (bool, np.bool_)) and bool(x) == bool(y)):
                return False
        elif isinstance(x, float) or isinstance(y, float):
            if not (isinstance(x, (int, float)) and isinstance(y, (int, float))):
                return False
            if not math.isclose(x, y, rel_tol=1e-12, abs_tol=1e-300):
                return False
        elif x != y:
            return False
    return True


def repeat_id(first_id: str, j: int) -> str:
    """The id of the ``j``-th confirmation repeat of job ``first_id``."""
    return f"{first_id}-r{j}"


def is_repeat(job_id: str) -> bool:
    """Whether ``job_id`` names a confirmation repeat (:func:`repeat_id`); stored ids are read the same way."""
    return re.search(r"-r\d+$", job_id) is not None


@dataclass
class _State:
    jobs: dict[str, Job] = field(default_factory=dict)
    pending: dict[str, Job] = field(default_factory=dict)
    results: list[Result] = field(default_factory=list)
    repeats: list[Job] = field(default_factory=list)        # confirmations to ask, in order
    top: dict[str, tuple] = field(default_factory=dict)     # config key -> (losses at max budget, first job)


class Optimizer(ABC):
    """Base class; see the module docstring for the contract."""

    #: the largest budget a job may have (confirmations run there); set by subclasses
    max_budget: float

    def __init__(self, space: SearchSpace, *, seed: int, confirm: int = DEFAULT_CONFIRM):
        if not isinstance(space, SearchSpace):
            raise TypeError(f"expected a SearchSpace, got {type(space).__name__}")
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise UserError(f"seed must be a non-negative integer, got {seed!r}", field="seed")
        if isinstance(confirm, bool) or not isinstance(confirm, (int, np.integer)) or not 1 <= confirm <= 10:
            raise UserError(f"confirm must be an integer from 1 (no repeats) to 10, got {confirm!r}",
                            field="confirm")
        self.space = space
        self.seed = int(seed)
        self.confirm = int(confirm)
        self.rng = np.random.default_rng(self.seed)
        self._state = _State()

    # --- the contract
    def ask(self) -> Job | None:
        """The next job to run, or None (see the module docstring)."""
        job = self._state.repeats.pop(0) if self._state.repeats else self._next_job()
        if job is None:
            return None
        if job.id in self._state.jobs:
            raise AssertionError(f"job id {job.id} issued twice")
        self._state.jobs[job.id] = job
        self._state.pending[job.id] = job
        return job

    def tell(self, job_id: str, loss: float | None, status: Status | str = Status.SUCCESS) -> Result:
        """Report the outcome of job ``job_id``; returns the recorded Result."""
        status = Status(status)
        if job_id not in self._state.jobs:
            raise ValueError(f"unknown job {job_id!r}")
        if job_id not in self._state.pending:
            raise ValueError(f"job {job_id!r} was already told")
        if status is Status.SUCCESS:
            if isinstance(loss, bool) or not isinstance(loss, (int, float, np.integer, np.floating)) \
                    or not math.isfinite(loss):
                raise ValueError(f"job {job_id!r}: a SUCCESS needs a finite loss, got {loss!r}")
            loss = float(loss)
        elif loss is not None:
            loss = float(loss)
        job = self._state.pending.pop(job_id)
        result = Result(job, loss, status)
        self._state.results.append(result)
        if self.confirm > 1 and self._is_top(job.budget):
            self._race(result)
        if is_repeat(job.id):
            self._on_repeat(result)
        else:
            self._on_result(result)
        return result

    @property
    def finished(self) -> bool:
        """True when every job this optimizer will issue has been told."""
        return self._finished and not self._state.repeats and not self._state.pending

    @property
    @abstractmethod
    def _finished(self) -> bool:
        """True when the subclass's schedule has issued and been told every job."""

    @property
    def total_jobs(self) -> int | None:
        """How many jobs this optimizer's schedule issues in all (None: not fixed in advance); confirmation
        repeats come on top."""
        return None

    @property
    def total_budget(self) -> float | None:
        """The budget of every job its schedule issues, summed (None: not known in advance); confirmation
        repeats come on top."""
        return None

    def _is_top(self, budget: float) -> bool:
        return same_budget(budget, self.max_budget)

    def _race(self, result: Result) -> None:
        """Queue a repeat, at the largest budget, of the unconfirmed configuration of lowest mean there if
        that mean beats the incumbent's (the best confirmed one's, or while none is confirmed, the best
        other one's). Checked after every result there: when the incumbent's mean worsens, a challenger
        passed over before gets its repeat."""
        top = self._state.top
        key = config_key(result.job.config)
        top.setdefault(key, ([], result.job))[0].append(result.model_loss)
        queued = {config_key(j.config) for j in self._state.repeats}
        queued |= {config_key(j.config) for j in self._state.pending.values() if is_repeat(j.id)}
        open_ = {k: v for k, v in top.items() if len(v[0]) < self.confirm and k not in queued}
        if not open_:
            return
        challenger = lowest_mean(open_, 1)
        if challenger is None:
            return
        rival = lowest_mean({k: v for k, v in top.items() if k != challenger[0]}, self.confirm)
        if rival is not None and challenger[1] >= rival[1]:
            return
        losses, first = top[challenger[0]]
        self._state.repeats.append(Job(
            id=repeat_id(first.id, len(losses)), config=dict(first.config), budget=first.budget,
            iteration=first.iteration, bracket=first.bracket, rung=first.rung,
            config_index=first.config_index, model_based=first.model_based))

    def pending_jobs(self) -> list[Job]:
        """Jobs asked and not yet told, in the order they were asked."""
        return list(self._state.pending.values())

    @property
    def results(self) -> tuple[Result, ...]:
        """Told jobs in the order they were told."""
        return tuple(self._state.results)

    def incumbent(self) -> Result | None:
        """The first result of the incumbent configuration (:func:`select_incumbent` with ``confirm``).

        With ``confirm = 1``: the best SUCCESS result on the largest budget
        that has one (ties: first told)."""
        pick = self.incumbent_estimate()
        return pick[0] if pick else None

    def incumbent_estimate(self) -> tuple[Result, float, int] | None:
        """(first result, mean loss, evaluations) of the incumbent configuration at its budget."""
        return select_incumbent(((r, r.job.config, r.job.budget, r.model_loss) for r in self._state.results),
                                self.confirm)

    def replay(self, events: Iterable[tuple]) -> None:
        """Re-apply a logged sequence of asks and tells to a fresh optimizer."""
        if self._state.jobs:
            raise ValueError("replay() needs a fresh optimizer; this one has already issued jobs")
        for n, event in enumerate(events):
            if not isinstance(event, (tuple, list)) or not event:
                raise ValueError(f"event {n}: expected a tuple ('ask', ...) or ('tell', ...), got {event!r}")
            kind = event[0]
            if kind == "ask":
                if len(event) not in (2, 3):
                    raise ValueError(f"event {n}: expected ('ask', job_id[, config]), got {event!r}")
                logged_id = event[1]
                job = self.ask()
                if job is None:
                    raise UserError(f"resume: the log asks job {logged_id} (event {n}) but the optimizer has "
                                    f"no job to issue; the search space, seed or optimizer settings differ "
                                    f"from the logged run")
                if job.id != logged_id:
                    raise UserError(f"resume: event {n}: the log has job {logged_id} but the optimizer "
                                    f"re-issued job {job.id}; the search space, seed or optimizer settings "
                                    f"differ from the logged run")
                if len(event) == 3 and not configs_equal(job.config, event[2]):
                    raise UserError(f"resume: event {n}: job {job.id} was logged with config "
                                    f"{dict(event[2])} but re-issued with {dict(job.config)}; the search "
                                    f"space, seed or optimizer settings differ from the logged run")
            elif kind == "tell":
                if len(event) != 4:
                    raise ValueError(f"event {n}: expected ('tell', job_id, loss, status), got {event!r}")
                _, job_id, loss, status = event
                if job_id not in self._state.pending:
                    raise UserError(f"resume: event {n}: the log tells job {job_id}, which was not asked "
                                    f"before or was already told; the log is out of order or corrupt")
                self.tell(job_id, loss, status)
            else:
                raise ValueError(f"event {n}: unknown kind {kind!r}; expected 'ask' or 'tell'")

    # --- for subclasses
    @abstractmethod
    def _next_job(self) -> Job | None:
        """A new job (never issued before) or None."""

    def _on_result(self, result: Result) -> None:  # noqa: B027 - optional hook
        """Called after each tell of a job of the subclass's schedule."""

    def _on_repeat(self, result: Result) -> None:  # noqa: B027 - optional hook
        """Called after each tell of a confirmation repeat (``confirm`` > 1)."""

    def top_losses(self, config: Mapping[str, Any]) -> list[float]:
        """Every loss of ``config`` at the largest budget so far (+inf for failures); kept when
        ``confirm`` > 1, else empty."""
        entry = self._state.top.get(config_key(config))
        return list(entry[0]) if entry else []
