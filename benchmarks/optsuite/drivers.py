"""Run one optimizer on one problem instance; return its evaluations in order.

Every driver returns a list of ``(config, budget, status, loss, cost)``
tuples in the order they were told; :func:`trace` turns them into the
anytime curve. HyperPlan's optimizers are driven through ask/tell; the peers
live in :mod:`benchmarks.optsuite.peers` and are imported only when run.
"""

from __future__ import annotations

import hashlib
import json
import math
from functools import lru_cache
from pathlib import Path

import numpy as np

from hyperplan.optimizers import BOHB, Hyperband, RandomSearch
from hyperplan.optimizers.incumbent import select_incumbent
from hyperplan.optimizers.base import DEFAULT_CONFIRM

ROOT = Path(__file__).resolve().parents[2]


def schedule_cost(min_budget: float, max_budget: float, eta: int, iterations: int, space) -> float:
    return Hyperband(space, min_budget=min_budget, max_budget=max_budget, eta=eta, n_iterations=iterations,
                     seed=0).total_budget


#: BOHB as HpBandSter 0.7.4 does it (HyperPlan's defaults before the lock-in fix)
HPBANDSTER_LIKE = dict(category_floor=False, ratio_dims="active", min_bandwidth=1e-3, pool_budgets=False,
                       prior_weight=0.0, confirm=1)


def confirm_of(name: str, kw: dict) -> int:
    """The ``confirm`` an optimizer of the suite runs with: its setting, else HyperPlan's default for
    ours, HpBandSter's 1 for ``bohb-old``; the peers never repeat a configuration (1)."""
    if name == "bohb-old":
        return kw.get("confirm", HPBANDSTER_LIKE["confirm"])
    if name in ("bohb", "hyperband", "random"):
        return kw.get("confirm", DEFAULT_CONFIRM)
    return 1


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
             warm_start=None, noise_seed: int | None = None) -> list:
    """``bohb_kwargs`` are BOHB's settings; ``confirm`` (:mod:`hyperplan.optimizers.base`) is taken by all
    three. The run stops at the schedule's total budget: confirmation repeats are paid out of it.
    ``noise_seed`` (default ``seed``) seeds the problem's noise apart from the optimizer."""
    space = problem.space
    total = schedule_cost(space=space, **settings)
    if name in ("random", "hyperband"):
        extra = dict(bohb_kwargs or {})
        confirm = extra.pop("confirm", DEFAULT_CONFIRM)
        if extra:
            raise ValueError(f"{name} takes only confirm, not {sorted(extra)}")
    if name == "random":
        n = int(total // settings["max_budget"])
        opt = RandomSearch(space, max_budget=settings["max_budget"], n_configs=n, seed=seed, confirm=confirm)
    elif name == "hyperband":
        opt = Hyperband(space, seed=seed, n_iterations=settings["iterations"], confirm=confirm,
                        **{k: settings[k] for k in ("min_budget", "max_budget", "eta")})
    else:
        kw = {**(HPBANDSTER_LIKE if name == "bohb-old" else {}), **(bohb_kwargs or {})}
        if warm_start is not None:
            kw["warm_start"] = warm_start
        opt = BOHB(space, seed=seed, n_iterations=settings["iterations"],
                   **{k: settings[k] for k in ("min_budget", "max_budget", "eta")}, **kw)
    return drive(opt, problem, seed if noise_seed is None else noise_seed, budget_cap=total)


def drive(opt, problem, seed: int, budget_cap: float = math.inf) -> list[tuple]:
    """Ask/tell ``opt`` on ``problem`` until it is finished or the next job would take the budget units used
    past ``budget_cap``: (config, budget, status, loss, cost) per evaluation.

    The problem's noise comes from a generator of its own per seed, the same for every optimizer."""
    rng = np.random.default_rng([seed, 99])
    out, used = [], 0.0
    while not opt.finished:
        job = opt.ask()
        if used + job.budget > budget_cap * (1 + 1e-9):
            break
        used += job.budget
        status, loss, cost = problem.evaluate(job.config, job.budget, rng)
        opt.tell(job.id, loss, status)
        out.append((dict(job.config), job.budget, status, loss, cost))
    return out


def trace(evals: list, problem, confirm: int = 1) -> list[tuple[float, float]]:
    """(cumulative cost, regret of the incumbent) after each evaluation.

    The incumbent is :func:`hyperplan.optimizers.incumbent.select_incumbent`'s with
    the optimizer's own ``confirm`` (:func:`confirm_of`), as
    :meth:`hyperplan.optimizers.Optimizer.incumbent` picks it; with
    ``confirm = 1`` (the peers, which never repeat a configuration) the best
    successful evaluation on the largest budget that has one so far.
    """
    out, used, seen = [], 0.0, []
    cache: dict = {}
    for k, (config, budget, status, loss, cost) in enumerate(evals):
        used += cost
        ok = status == "SUCCESS" and loss is not None and math.isfinite(loss)
        seen.append((k, config, budget, float(loss) if ok else math.inf))
        pick = select_incumbent(seen, confirm)
        if pick is None:
            out.append((used, math.nan))
            continue
        if pick[0] not in cache:
            cache[pick[0]] = problem.true_loss(evals[pick[0]][0]) - problem.optimum
        out.append((used, cache[pick[0]]))
    return out


#: HyperPlan's optimizer modules the peers never run (they use only Hyperband's schedule and base class)
OURS_ONLY = frozenset({"bohb.py", "kde.py", "warm_start.py", "random_search.py"})


def digest_files(peer: bool = False) -> list[Path]:
    """The files :func:`code_digest` covers.

    Ours depend on HyperPlan's optimizers, the incumbent rule, the search space and the suite's problems,
    drivers and peers. A peer's leave out the modules in :data:`OURS_ONLY`: an edit of BOHB must not
    recompute hours of HpBandSter, Optuna and SMAC results that cannot have changed."""
    hp = ROOT / "hyperplan"
    # the incumbent rule and the search space live in optimizers/ too
    files = [*(hp / "optimizers").glob("*.py"), *(ROOT / "benchmarks" / "optsuite").glob("*.py")]
    if peer:
        files = [f for f in files if not (f.parent.name == "optimizers" and f.name in OURS_ONLY)]
    return sorted(files)


@lru_cache(maxsize=None)
def code_digest(peer: bool = False) -> str:
    """A digest of :func:`digest_files`, as this process loaded them: results cached under another digest
    are not reused."""
    h = hashlib.sha256()
    for path in digest_files(peer):
        h.update(path.name.encode() + path.read_bytes())
    return h.hexdigest()[:8]
