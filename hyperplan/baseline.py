"""The baselines: what an optimized configuration is compared with, per loss.

Speed losses (L_q, D_q): the paper's baseline, OMPL's RRTConnect with default
parameters, as the Fetch's MoveIt configuration sets it. Convergence (C_q):
RRTConnect is not asymptotically optimal, so it is no baseline for
convergence; the paper names RRT* with default parameters as the natural
choice (and prints N/A for it, as default RRT* left many problems unsolved
in five minutes). ``evaluate --baseline`` picks another.
"""

from __future__ import annotations

import math

from .config import RunConfig
from .executors.local import LocalExecutor
from .runner import Ask, Scored, planning_job, problem_ids, run_jobs

BASELINE = {"planner": "RRTConnect"}
#: the default baseline per loss name
BASELINES = {"L_q": BASELINE, "D_q": BASELINE, "C_q": {"planner": "RRTstar"}}


def default_baseline(loss_name: str) -> dict:
    """The baseline configuration for a loss (a copy): RRTConnect for L_q/D_q, RRT* for C_q."""
    return dict(BASELINES.get(loss_name, BASELINE))


def evaluate_configs(cfg: RunConfig, configs: dict[str, dict], budget: float | None = None) -> dict[str, float]:
    """Loss of each named configuration on the config's problems at ``budget`` (default: max), in parallel."""
    budget = budget or cfg.max_budget
    ids = problem_ids(cfg)
    todo = list(configs.items())
    out: dict[str, float] = {}

    def next_ask() -> Ask | None:
        if not todo:
            return None
        name, config = todo.pop(0)
        return Ask(f"eval-{name}", config, budget, planning_job(cfg, config, budget, f"eval-{name}"), ids,
                   tag=name)

    def on_result(done: Scored) -> None:
        out[done.ask.tag] = done.loss if done.loss is not None else math.inf

    with LocalExecutor(min(cfg.workers, len(configs)), cfg.engine, cfg.memory_limit_mb) as executor:
        run_jobs(cfg, executor, next_ask, on_result)
    return out


def compare_with_baseline(cfg: RunConfig, best_config: dict) -> dict[str, float]:
    return evaluate_configs(cfg, {"best": dict(best_config), "baseline": default_baseline(cfg.loss.name)})
