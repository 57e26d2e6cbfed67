"""Random search: uniform configurations, each run once at the maximum budget.

The baseline for BOHB and Hyperband. Job ids are ``"<k>-0-0"`` for the k-th
configuration (iteration ``k``, bracket 0, rung 0), so they never collide
with each other and read like Hyperband's.
"""

from __future__ import annotations

from hyperplan.errors import UserError
from hyperplan.optimizers.base import DEFAULT_CONFIRM, Job, Optimizer
from hyperplan.optimizers.space import SearchSpace

__all__ = ["RandomSearch"]


class RandomSearch(Optimizer):
    """``n_configs`` uniform configurations at ``max_budget`` (None: no end)."""

    def __init__(self, space: SearchSpace, *, max_budget: float, n_configs: int | None = None, seed: int,
                 confirm: int = DEFAULT_CONFIRM):
        super().__init__(space, seed=seed, confirm=confirm)
        if isinstance(max_budget, bool) or not isinstance(max_budget, (int, float)) or not max_budget > 0 \
                or max_budget == float("inf"):
            raise UserError(f"expected a positive number of seconds, got {max_budget!r}", field="max_budget")
        if n_configs is not None and (isinstance(n_configs, bool) or not isinstance(n_configs, int)
                                      or n_configs < 1):
            raise UserError(f"n_configs must be a positive integer, got {n_configs!r}", field="n_configs")
        self.max_budget = float(max_budget)
        self.n_configs = n_configs
        self._issued = 0

    @property
    def total_jobs(self) -> int | None:
        return self.n_configs

    @property
    def _finished(self) -> bool:
        return self.n_configs is not None and self._issued == self.n_configs

    def _next_job(self) -> Job | None:
        if self.n_configs is not None and self._issued >= self.n_configs:
            return None
        k = self._issued
        self._issued += 1
        return Job(id=f"{k}-0-0", config=self.space.sample(self.rng), budget=self.max_budget, iteration=k,
                   bracket=0, rung=0, config_index=0)
