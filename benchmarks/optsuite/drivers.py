"""Run one optimizer on one problem instance; return its evaluations in order.

Every driver returns a list of ``(config, budget, status, loss, cost)``
tuples in the order they were told; :func:`trace` turns them into the
anytime curve. HyperPlan's optimizers are driven through ask/tell; the peers
live in :mod:`benchmarks.optsuite.peers` and are imported only when run.
"""

from __future__ import annotations

import json
import math

import numpy as np

from hyperplan.optimizers import BOHB, Hyperband, RandomSearch


def schedule_cost(min_budget: float, max_budget: float, eta: int, iterations: int, space) -> float:
    return Hyperband(space, min_budget=min_budget, max_budget=max_budget, eta=eta, n_iterations=iterations,
                     seed=0).total_budget


#: BOHB as HpBandSter 0.7.4 does it (HyperPlan's defaults before the lock-in fix)
HPBANDSTER_LIKE = dict(category_floor=False, ratio_dims="active", min_bandwidth=1e-3, pool_budgets=False,
                       prior_weight=0.0)


def parse_spec(spec: str) -> tuple[str, dict]:
    """``name[key=json;key=json]`` (an optimizer with settings, e.g. ``bohb[min_bandwidth=0.001]``) as
    (name, settings)."""
    if "[" not in spec:
        return spec, {}
    name, rest = spec.split("[", 1)
    kw = {}
    for item in rest.rstrip("]").split(";"):
        if item:
            k, v = item.split("=")
            kw[k] = json.loads(v)
    return name, kw


def run_ours(name: str, problem, seed: int, settings: dict, bohb_kwargs: dict | None = None,
             warm_start=None) -> list:
    space = problem.space
    if name == "random":
        n = int(schedule_cost(space=space, **settings) // settings["max_budget"])
        opt = RandomSearch(space, max_budget=settings["max_budget"], n_configs=n, seed=seed)
    elif name == "hyperband":
        opt = Hyperband(space, seed=seed, n_iterations=settings["iterations"],
                        **{k: settings[k] for k in ("min_budget", "max_budget", "eta")})
    else:
        kw = {**(HPBANDSTER_LIKE if name == "bohb-old" else {}), **(bohb_kwargs or {})}
        if warm_start is not None:
            kw["warm_start"] = warm_start
        opt = BOHB(space, seed=seed, n_iterations=settings["iterations"],
                   **{k: settings[k] for k in ("min_budget", "max_budget", "eta")}, **kw)
    return drive(opt, problem, seed)


def drive(opt, problem, seed: int) -> list[tuple]:
    """Ask/tell ``opt`` on ``problem`` until it is finished: (config, budget, status, loss, cost) per evaluation.

    The problem's noise comes from a generator of its own per seed, the same for every optimizer."""
    rng = np.random.default_rng([seed, 99])
    out = []
    while not opt.finished:
        job = opt.ask()
        status, loss, cost = problem.evaluate(job.config, job.budget, rng)
        opt.tell(job.id, loss, status)
        out.append((dict(job.config), job.budget, status, loss, cost))
    return out


def trace(evals: list, problem) -> list[tuple[float, float]]:
    """(cumulative cost, regret of the incumbent) after each evaluation.

    The incumbent is the best successful evaluation on the largest budget
    that has one so far (as :meth:`hyperplan.optimizers.Optimizer.incumbent`).
    """
    out, used = [], 0.0
    best_b, best_loss, best_cfg = -math.inf, math.inf, None
    cache: dict = {}
    for config, budget, status, loss, cost in evals:
        used += cost
        if status == "SUCCESS" and loss is not None and math.isfinite(loss):
            if budget > best_b or (budget == best_b and loss < best_loss):
                best_b, best_loss, best_cfg = budget, loss, config
        if best_cfg is None:
            out.append((used, math.nan))
            continue
        key = id(best_cfg)
        if key not in cache:
            cache[key] = problem.true_loss(best_cfg) - problem.optimum
        out.append((used, cache[key]))
    return out
