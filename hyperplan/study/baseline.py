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

from ..executors.local import LocalExecutor
from .comparison import Comparison, side_of
from .config import RunConfig
from .runner import Ask, Scored, planning_job, problem_ids, run_jobs

BASELINE = {"planner": "RRTConnect"}
#: the default baseline per loss name
BASELINES = {"L_q": BASELINE, "D_q": BASELINE, "C_q": {"planner": "RRTstar"}}


def default_baseline(loss_name: str) -> dict:
    """The baseline configuration for a loss (a copy): RRTConnect for L_q/D_q, RRT* for C_q."""
    return dict(BASELINES.get(loss_name, BASELINE))


def evaluate_configs(cfg: RunConfig, configs: dict[str, dict], budget: float | None = None,
                     details: dict[str, Scored] | None = None) -> dict[str, float]:
    """Loss of each named configuration on the config's problems at ``budget`` (default: max), in parallel;
    each finished job's :class:`~hyperplan.study.runner.Scored` (records included) into ``details`` when given."""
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
        if details is not None:
            details[done.ask.tag] = done

    with LocalExecutor(min(cfg.workers, len(configs)), cfg.engine, cfg.memory_limit_mb) as executor:
        run_jobs(cfg, executor, next_ask, on_result)
    return out


def compare_with_baseline(cfg: RunConfig, best_config: dict) -> Comparison:
    """The best configuration and the default re-evaluated at the largest budget on the run's problems."""
    baseline = default_baseline(cfg.loss.name)
    details: dict[str, Scored] = {}
    losses = evaluate_configs(cfg, {"best": dict(best_config), "baseline": baseline}, details=details)
    sides = {}
    for name, config in (("best", dict(best_config)), ("baseline", baseline)):
        done = details.get(name)
        by_problem: dict[str, list] = {pid: [] for pid in problem_ids(cfg)}
        for r in (done.outcome.records if done else []):
            by_problem.setdefault(r.problem, []).append(r)
        sides[name] = side_of("tuned" if name == "best" else "default", config, losses.get(name), by_problem,
                              cfg.loss, cfg.max_budget, seed=cfg.seed)
    return Comparison(sides["best"], sides["baseline"], cfg.max_budget, cfg.loss.name)


def explain_comparison(best: float, baseline: float, *, loss_name: str, min_budget: float,
                       max_budget: float, baseline_name: str = "RRTConnect", within_noise: bool = False,
                       easy: str | None = None) -> list[str]:
    """What the final re-evaluation means, in words: who won, and when the tuned one lost, why it may have.

    Losses are lower-is-better; ``inf`` means nothing finished. L_q and D_q are
    seconds, so a baseline far below the budget means the problems are easy.
    ``easy`` (the :func:`~hyperplan.study.comparison.too_easy` warning) and
    ``within_noise`` (the bootstrap intervals overlap) replace a claimed win
    or loss: neither can be told from re-running the same configuration.
    """
    if not math.isfinite(best) and not math.isfinite(baseline):
        return ["neither configuration finished the re-evaluation"]
    if not math.isfinite(best):
        return [f"the tuned configuration LOSES: it did not finish the re-evaluation, default {baseline_name} did"]
    ratio = f"baseline / best = {baseline / best:.2f}" if best > 0 and math.isfinite(baseline) else "no ratio"
    if easy:
        return [f"{ratio}, but no claim either way: {easy}"]
    if within_noise:
        return [f"{ratio}, within noise: re-running either configuration gives losses that overlap "
                "(95 % bootstrap intervals over each problem's runs); no evidence that tuning helped"]
    if best <= baseline:
        if best > 0 and math.isfinite(baseline):
            return [f"baseline / best = {baseline / best:.2f}: the tuned configuration wins"]
        return ["the tuned configuration wins"]
    lines = [f"the tuned configuration LOSES to default {baseline_name}: baseline / best = {baseline / best:.2f} "
             f"({best:.4g} against {baseline:.4g}, lower is better)"]
    why = []
    if loss_name in ("L_q", "D_q") and baseline < 0.1 * max_budget:
        why.append(f"the problems may be too easy: default {baseline_name} needs {baseline:.3g} s of the {max_budget:g} s "
                   f"budget, so planners barely differ and one re-evaluation is mostly noise; tune on harder problems")
    why.append(f"the budgets ({min_budget:g}..{max_budget:g} s) may be too small to separate planners: at the "
               f"small rungs every planner fails or every planner succeeds, and the optimizer learns little; "
               f"raise budgets.min and budgets.max or run more brackets")
    return lines + [f"  possible reason: {w}" for w in why]
