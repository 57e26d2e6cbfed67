"""Optimizers on the ask/tell contract of :mod:`hyperplan.optimizers.base`.

* :class:`BOHB` - Hyperband with per-budget KDE models (the paper's optimizer);
* :class:`Hyperband` - Hyperband with uniform sampling;
* :class:`RandomSearch` - uniform sampling at the maximum budget (baseline).
"""

from hyperplan.optimizers.base import Job, Optimizer, Result, Status, configs_equal
from hyperplan.optimizers.bohb import BOHB
from hyperplan.optimizers.hyperband import Bracket, Hyperband, hyperband_schedule, num_stages
from hyperplan.optimizers.random_search import RandomSearch

__all__ = [
    "BOHB",
    "Bracket",
    "Hyperband",
    "Job",
    "Optimizer",
    "RandomSearch",
    "Result",
    "Status",
    "configs_equal",
    "hyperband_schedule",
    "num_stages",
]
