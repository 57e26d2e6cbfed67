"""Hyperband with successive halving, asynchronous like HpBandSter.

Schedule (HpBandSter 0.7.4's formulas, computed in exact integer arithmetic):

* ``max_SH_iter = floor(log(max_budget / min_budget) / log(eta)) + 1``
  (the floor forgives floating-point error of 1e-9, so that max/min = eta^k
  always gives k + 1 budgets);
* budgets ``max_budget * eta^-j`` for ``j = max_SH_iter - 1, ..., 0``;
* iteration ``i`` runs bracket ``s = max_SH_iter - 1 - (i mod max_SH_iter)``
  with ``n0 = floor(max_SH_iter / (s + 1)) * eta^s`` configurations on its
  first rung, and rung ``k`` (k = 0..s) keeps ``max(floor(n0 / eta^k), 1)``
  of them at budget ``budgets[max_SH_iter - 1 - s + k]``.

Asynchronous issue: ``ask`` returns a job of the oldest unfinished iteration
that has a runnable one; if none has and fewer than ``n_iterations``
iterations were started, it starts the next one; otherwise it returns None.
New configurations are drawn when their first-rung job is asked (so a model
sees every result told so far). A rung is promoted when all its jobs are
told: the ``n_{k+1}`` best by loss (failures = +inf; ties go to the lower
configuration index) run on the next rung, in configuration-index order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from hyperplan.errors import UserError
from hyperplan.optimizers.base import DEFAULT_CONFIRM, Job, Optimizer, Result
from hyperplan.optimizers.space import SearchSpace

__all__ = ["Bracket", "Hyperband", "from_iterations_budgets", "hyperband_schedule", "num_stages",
           "schedule_size"]


@dataclass(frozen=True)
class Bracket:
    """One successive-halving bracket: ``n[k]`` configurations at ``budgets[k]``."""

    s: int
    n: tuple[int, ...]
    budgets: tuple[float, ...]

    @property
    def cost(self) -> float:
        """Total budget of the bracket if every job uses all of its budget."""
        return sum(n * b for n, b in zip(self.n, self.budgets))


def _check_budgets(min_budget: Any, max_budget: Any, eta: Any) -> None:
    for key, v in (("min_budget", min_budget), ("max_budget", max_budget)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise UserError(f"expected a positive number of seconds, got {v!r}", field=key)
    if min_budget > max_budget:
        raise UserError(f"min_budget {min_budget} is greater than max_budget {max_budget}", field="min_budget")
    if isinstance(eta, bool) or not isinstance(eta, int) or eta < 2:
        raise UserError(f"eta must be an integer >= 2, got {eta!r}", field="eta")


def num_stages(min_budget: float, max_budget: float, eta: int) -> int:
    """HpBandSter's ``max_SH_iter``: the number of distinct budgets."""
    _check_budgets(min_budget, max_budget, eta)
    k = math.log(max_budget / min_budget) / math.log(eta)
    return math.floor(k + 1e-9) + 1


def from_iterations_budgets(max_budget: float, num_iterations: int, eta: int = 3) -> tuple[float, int]:
    """The 2021 code's setup as ``(min_budget, n_iterations)``.

    HpBandSter was given ``min_budget = max_budget / eta**num_iterations``
    and run for ``n_iterations = num_iterations`` Hyperband iterations, so
    the bracket of a single full-budget rung (s = 0) never runs: 729 s and 7
    iterations are 7 brackets and 34,992 budget-seconds per problem.
    """
    if isinstance(num_iterations, bool) or not isinstance(num_iterations, int) or num_iterations < 1:
        raise UserError(f"num_iterations must be a positive integer, got {num_iterations!r}",
                        field="num_iterations")
    _check_budgets(max_budget, max_budget, eta)
    try:
        return max_budget / eta ** num_iterations, num_iterations
    except OverflowError:  # eta ** num_iterations beyond a float: the smallest budget would be 0
        raise UserError(f"{num_iterations} iterations make the smallest budget {max_budget:g} / {eta}^"
                        f"{num_iterations}, below any clock", field="num_iterations") from None


def schedule_size(min_budget: float, max_budget: float, eta: int = 3, n_iterations: int | None = None) -> int:
    """The number of evaluations :func:`hyperband_schedule` plans, without building it.

    Why: ``n_iterations`` can be a user's ``10**9``; the schedule is a list
    of that many brackets, this is a sum over one cycle of them.
    """
    m = num_stages(min_budget, max_budget, eta)
    if n_iterations is None:
        n_iterations = m
    per_bracket = []
    for i in range(m):
        s = m - 1 - i
        n0 = (m // (s + 1)) * eta ** s
        per_bracket.append(sum(max(n0 // eta ** k, 1) for k in range(s + 1)))
    cycles, rest = divmod(n_iterations, m)
    return cycles * sum(per_bracket) + sum(per_bracket[:rest])


def hyperband_schedule(min_budget: float, max_budget: float, eta: int = 3,
                       n_iterations: int | None = None) -> list[Bracket]:
    """The brackets of iterations ``0 .. n_iterations - 1`` (default: one of each)."""
    m = num_stages(min_budget, max_budget, eta)
    if n_iterations is None:
        n_iterations = m
    budgets = [max_budget / eta ** (m - 1 - j) for j in range(m)]
    brackets = []
    for i in range(n_iterations):
        s = m - 1 - (i % m)
        n0 = (m // (s + 1)) * eta ** s
        n = tuple(max(n0 // eta ** k, 1) for k in range(s + 1))
        brackets.append(Bracket(s, n, tuple(budgets[m - 1 - s:])))
    return brackets


class _Iteration:
    """One Hyperband iteration: a bracket run by successive halving."""

    def __init__(self, index: int, bracket: Bracket):
        self.index = index
        self.bracket = bracket
        self.configs: list[dict] = []          # by config index
        self.model_based: list[bool] = []
        self.rung = 0
        self.members: list[int] = []            # config indices on the current rung
        self.issued: set[int] = set()
        self.losses: dict[int, float] = {}      # current rung: config index -> loss
        self.done = False

    def job(self, c: int) -> Job:
        return Job(id=f"{self.index}-{c}-{self.rung}", config=dict(self.configs[c]),
                   budget=self.bracket.budgets[self.rung], iteration=self.index, bracket=self.bracket.s,
                   rung=self.rung, config_index=c, model_based=self.model_based[c])

    def next_job(self, sample) -> Job | None:
        if self.done:
            return None
        if self.rung == 0 and len(self.configs) < self.bracket.n[0]:
            config, model_based = sample(self.bracket.budgets[0])
            c = len(self.configs)
            self.configs.append(config)
            self.model_based.append(model_based)
            self.members.append(c)
            self.issued.add(c)
            return self.job(c)
        for c in self.members:
            if c not in self.issued:
                self.issued.add(c)
                return self.job(c)
        return None

    def told(self, job: Job, loss: float) -> None:
        if job.rung != self.rung or job.config_index not in self.issued:
            raise AssertionError(f"job {job.id} told to iteration {self.index} on rung {self.rung}")
        self.losses[job.config_index] = loss
        if len(self.losses) < self.bracket.n[self.rung]:
            return
        if self.rung == self.bracket.s:
            self.done = True
            return
        keep = self.bracket.n[self.rung + 1]
        ranked = sorted(self.members, key=lambda c: (self.losses[c], c))
        self.members = sorted(ranked[:keep])
        self.rung += 1
        self.issued = set()
        self.losses = {}


class Hyperband(Optimizer):
    """Hyperband (Li et al. 2017) with HpBandSter's schedule; random sampling.

    ``n_iterations`` is the number of Hyperband iterations (one bracket each);
    the default runs every bracket once.
    """

    def __init__(self, space: SearchSpace, *, min_budget: float, max_budget: float, eta: int = 3,
                 n_iterations: int | None = None, seed: int, confirm: int = DEFAULT_CONFIRM):
        super().__init__(space, seed=seed, confirm=confirm)
        self.stages = num_stages(min_budget, max_budget, eta)
        if n_iterations is None:
            n_iterations = self.stages
        if isinstance(n_iterations, bool) or not isinstance(n_iterations, int) or n_iterations < 1:
            raise UserError(f"n_iterations must be a positive integer, got {n_iterations!r}",
                            field="n_iterations")
        self.min_budget = float(min_budget)
        self.max_budget = float(max_budget)
        self.eta = eta
        self.n_iterations = n_iterations
        self.schedule = hyperband_schedule(min_budget, max_budget, eta, n_iterations)
        self.budgets = hyperband_schedule(min_budget, max_budget, eta, 1)[0].budgets
        self._iterations: list[_Iteration] = []

    @property
    def total_budget(self) -> float:
        """Budget of the whole schedule if every job uses all of its budget."""
        return sum(b.cost for b in self.schedule)

    @property
    def total_jobs(self) -> int:
        return sum(sum(b.n) for b in self.schedule)

    @property
    def _finished(self) -> bool:
        return len(self._iterations) == self.n_iterations and all(it.done for it in self._iterations)

    def _next_job(self) -> Job | None:
        for it in self._iterations:
            job = it.next_job(self._sample)
            if job is not None:
                return job
        if len(self._iterations) < self.n_iterations:
            i = len(self._iterations)
            it = _Iteration(i, self.schedule[i])
            self._iterations.append(it)
            return it.next_job(self._sample)
        return None

    def _on_result(self, result: Result) -> None:
        self._iterations[result.job.iteration].told(result.job, result.model_loss)

    def _sample(self, budget: float) -> tuple[dict, bool]:
        """A new configuration for a first rung at ``budget``: (config, model_based)."""
        return self.space.sample(self.rng), False
