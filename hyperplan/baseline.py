"""The paper's baseline: OMPL's RRTConnect with default parameters, as MoveIt configures it."""

from __future__ import annotations

import math

from .config import RunConfig
from .executors.local import LocalExecutor
from .runner import Ask, Scored, planning_job, problem_ids, run_jobs

BASELINE = {"planner": "RRTConnect"}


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
    return evaluate_configs(cfg, {"best": dict(best_config), "baseline": dict(BASELINE)})
