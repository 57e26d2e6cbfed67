"""``hyperplan optimize config.yaml``: tune planner choice and parameters (resumable)."""

from __future__ import annotations

import os

from ..errors import UserError
from ..storage.store import open_store
from ..study.baseline import compare_with_baseline, default_baseline, explain_comparison
from ..study.best_config import describe_config
from ..study.comparison import repeat_spread, too_easy, write_comparison
from ..study.config import load_config
from ..study.optimize import run_optimization
from ..study.reproduce import plan_command


def register(sub) -> None:
    p = sub.add_parser("optimize")
    p.add_argument("config", metavar="CONFIG.yaml",
                   help="the run config: problems, search space, loss, budgets, optimizer (docs/run-config.md)")
    p.add_argument("--workers", type=int, default=None, help="worker processes (default: config, else cores)")
    p.add_argument("--output", "--out", default=None, help="output directory (default: the config's)")
    p.add_argument("--dask-scheduler", default=None, metavar="ADDRESS",
                   help="run the evaluations on this Dask scheduler's workers, e.g. tcp://host:8786 "
                        "(overrides the config's executor)")
    p.add_argument("--deterministic", action="store_true",
                   help="losses from the planners' validity checks, not wall time: the same schedule and "
                        "winner on every run (native engine; docs/deterministic.md)")
    p.add_argument("--force-new", action="store_true", help="start over; the old store is moved aside")
    p.add_argument("--no-baseline", action="store_true",
                   help="skip re-evaluating the best configuration against the baseline at the end "
                        "(default RRTConnect; RRTstar for C_q)")
    p.set_defaults(func=run)


def origin_lines(origin: dict | None, best: dict, optimizer: str) -> list[str]:
    """Whether the winner came from the model or from uniform sampling, against the best uniform sample."""
    if not origin or origin["model_based"] is None:
        return []
    how = ("proposed by the model" if origin["model_based"] else "sampled uniformly at random") + (
        ", the run's very first configuration" if origin["first_config"] else "")
    lines = [f"  the winner was {how}; {origin['model_configs']} of {origin['configs']} configurations came "
             f"from the model" + ("" if optimizer == "bohb" else f" ({optimizer} has none)")]
    rnd = origin.get("best_random")
    if origin["model_based"] and rnd:
        ratio = rnd["loss"] / best["loss"] if best["loss"] > 0 else float("nan")
        lines.append(f"  best uniform sample at {best['budget']:g} s: {describe_config(rnd['config'])}, loss "
                     f"{rnd['loss']:.4g} (mean of {rnd['evaluations']}); random / winner = {ratio:.2f}")
    elif origin["model_based"]:
        lines.append(f"  no uniform sample reached {best['budget']:g} s to compare with")
    return lines


def run(args) -> int:
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers: expected at least 1, got {args.workers}")
    cfg = load_config(args.config, overrides={
        "workers": args.workers,
        "output": os.path.abspath(args.output) if args.output else None,  # resolve() raises on a loop
        "executor": {"kind": "dask", "scheduler": args.dask_scheduler} if args.dask_scheduler else None,
        "deterministic": True if args.deterministic else None})
    summary = run_optimization(cfg, force_new=args.force_new)
    best = summary["best"]
    if best is None:
        print("no configuration finished at any budget")
        return 1
    print(f"best at {best['budget']:g} s: {best['config']} loss {best['loss']:.4g}")
    for line in origin_lines(summary.get("origin"), best, cfg.optimizer):
        print(line)
    print(f"written: {summary.get('best_file')}, {summary['csv']}")
    print(f"to plan as the run did (its seeds too): "
          f"{plan_command(cfg, summary['best_file'], best['budget'], job_id=best['job_id'])}")
    if "validation" in summary:
        v = summary["validation"]
        checker = "on the meshes" if cfg.collision == "vamp" else "the other engine's checker"
        print(f"re-validation ({cfg.validate_paths:g}x finer, {checker}): "
              f"{v['invalid_paths']} of {v['solutions']} solutions invalid (counted as unsolved)")
    if not args.no_baseline:
        cmp = compare_with_baseline(cfg, best["config"])
        with open_store(cfg.output) as store:
            cmp.spread = repeat_spread(store.results(include_records=False), cfg.max_budget)
        baseline = default_baseline(cfg.loss.name)["planner"]
        print(f"re-evaluated at t = {cfg.max_budget:g} s on the same problems ({cfg.loss.name}):")
        for side, label in ((cmp.tuned, "best configuration"), (cmp.default, f"default {baseline}")):
            interval = f" (95 % interval {side.interval[0]:.4g}..{side.interval[1]:.4g})" if side.interval else ""
            print(f"  {label}: {side.loss:.4g}{interval}; solved {side.problems_solved}/{side.problems} problems, "
                  f"{side.runs_solved}/{side.runs} runs")
        easy = too_easy(cmp.default) if cfg.loss.name in ("L_q", "D_q") else None
        if easy:
            print(f"warning: {easy}")
        if cmp.spread is not None:
            print(f"  re-running one configuration at {cfg.max_budget:g} s moved its loss by up to "
                  f"{cmp.spread:.0%} in this run")
        for line in explain_comparison(cmp.tuned.loss, cmp.default.loss, loss_name=cfg.loss.name,
                                       min_budget=cfg.min_budget, max_budget=cfg.max_budget,
                                       baseline_name=baseline, within_noise=cmp.verdict() == "within noise",
                                       easy=easy and "the problems are too easy (above)"):
            print(f"  {line}")
        print(f"written: {write_comparison(cfg.output, cmp)}")
    return 0
