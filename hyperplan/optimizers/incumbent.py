"""The incumbent rule: which configuration a run's evaluations say is best.

Shared by the optimizers (:meth:`hyperplan.optimizers.Optimizer.incumbent`,
which also race challengers with it), the results store
(:meth:`hyperplan.storage.store.Store.best`, so ``best.yaml``, which ``evaluate``
reads) and the report (:func:`incumbent_of_rows`, its best configuration and
best per budget), so that all name the same configuration with the same
loss. It imports nothing of HyperPlan's.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

__all__ = ["config_key", "incumbent_of_rows", "lowest_mean", "same_budget", "select_incumbent"]


def config_key(config: Mapping[str, Any]) -> str:
    """A configuration's identity for grouping its evaluations (repeats carry an equal dict)."""
    return json.dumps({k: (bool(v) if isinstance(v, np.bool_) else v) for k, v in config.items()},
                      sort_keys=True, default=float)


def same_budget(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


def lowest_mean(groups: Mapping[str, tuple[list[float], Any]], confirm: int) -> tuple[str, float] | None:
    """(key, mean) of the lowest mean loss among the groups with ``confirm`` or more losses, else among
    all; ties go to the earliest group; None if every mean is +inf."""
    best = None
    for need in (confirm, 1):
        for key, (losses, _) in groups.items():
            if len(losses) >= need:
                mean = float(np.mean(losses))
                if math.isfinite(mean) and (best is None or mean < best[1]):
                    best = (key, mean)
        if best is not None:
            return best
    return None


def select_incumbent(evaluations: Iterable[tuple[Any, Mapping[str, Any], float, float]],
                     confirm: int = 1) -> tuple[Any, float, int] | None:
    """The incumbent among ``(tag, config, budget, loss)`` evaluations (loss +inf for a failure).

    On the largest budget where a configuration has a finite mean loss,
    grouped by configuration: the lowest mean among the configurations
    evaluated there ``confirm`` times or more (confirmed), or among all of
    them if none is; ties go to the earliest. Returns the ``tag`` of its
    first evaluation there, its mean and its count. ``confirm = 1``: the
    best single loss, ties to the first told.
    """
    evaluations = list(evaluations)
    for top in sorted({b for _, _, b, loss in evaluations if math.isfinite(loss)}, reverse=True):
        at_top = [e for e in evaluations if same_budget(e[2], top)]
        if confirm == 1:
            tag, _, _, loss = min((e for e in at_top if math.isfinite(e[3])), key=lambda e: e[3])
            return tag, loss, 1
        groups: dict[str, tuple[list[float], Any]] = {}
        for tag, config, _, loss in at_top:
            groups.setdefault(config_key(config), ([], tag))[0].append(loss)
        pick = lowest_mean(groups, confirm)
        if pick is not None:
            return groups[pick[0]][1], pick[1], len(groups[pick[0]][0])
    return None


def incumbent_of_rows(rows: Iterable[Mapping[str, Any]], confirm: int = 1,
                      budget: float | None = None) -> tuple[Any, float, int] | None:
    """:func:`select_incumbent` over stored evaluations (dicts with job_id, config, budget, status, loss;
    a status other than SUCCESS counts as +inf), at ``budget`` only when given: (job_id, mean, count)."""
    evaluations = [(r["job_id"], r["config"], float(r["budget"]),
                    float(r["loss"]) if r["status"] == "SUCCESS" and r["loss"] is not None else math.inf)
                   for r in rows if budget is None or same_budget(float(r["budget"]), budget)]
    return select_incumbent(evaluations, confirm)
