"""Optimizers on the ask/tell contract of :mod:`hyperplan.optimizers.base`.

* :class:`BOHB` - Hyperband with per-budget KDE models (the paper's optimizer);
* :class:`Hyperband` - Hyperband with uniform sampling;
* :class:`RandomSearch` - uniform sampling at the maximum budget (baseline).
"""

import importlib

# where each public name lives; imported on first use, so that reading a run
# (``hyperplan status``) does not load BOHB's SciPy
_HOMES = {
    "Job": "base", "Optimizer": "base", "Result": "base", "Status": "base", "configs_equal": "base",
    "BOHB": "bohb",
    "Bracket": "hyperband", "Hyperband": "hyperband", "hyperband_schedule": "hyperband", "num_stages": "hyperband",
    "RandomSearch": "random_search",
}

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


def __getattr__(name: str):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)
