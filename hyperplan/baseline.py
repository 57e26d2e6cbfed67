"""The paper's baseline: OMPL's RRTConnect with default parameters, as MoveIt configures it."""

from __future__ import annotations

import math

from .config import RunConfig

BASELINE = {"planner": "RRTConnect"}


def evaluate_configs(cfg: RunConfig, configs: dict[str, dict], budget: float | None = None) -> dict[str, float]:
    """Loss of each named configuration on the config's problems at ``budget`` (default: max), in parallel."""
    import concurrent.futures as cf

    from .executors.local import LocalExecutor
    from .optimize import planning_job, problem_ids, score
    budget = budget or cfg.max_budget
    ids = problem_ids(cfg)
    executor = LocalExecutor(min(cfg.workers, len(configs)), cfg.engine, cfg.memory_limit_mb)
    try:
        futures = {executor.submit(planning_job(cfg, c, budget, f"eval-{name}")): name
                   for name, c in configs.items()}
        out = {}
        for future in cf.as_completed(futures):
            status, loss, _ = score(cfg, future.result(), budget, ids)
            out[futures[future]] = loss if loss is not None else math.inf
        return out
    finally:
        executor.close()


def compare_with_baseline(cfg: RunConfig, best_config: dict) -> dict[str, float]:
    return evaluate_configs(cfg, {"best": dict(best_config), "baseline": dict(BASELINE)})
