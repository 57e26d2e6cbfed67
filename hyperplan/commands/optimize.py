"""``hyperplan optimize config.yaml``: tune planner choice and parameters (resumable)."""

from __future__ import annotations

import os

from ..baseline import compare_with_baseline, default_baseline, explain_comparison
from ..config import load_config
from ..errors import UserError
from ..optimize import run_optimization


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
    print(f"written: {summary.get('best_file')}, {summary['csv']}")
    if "validation" in summary:
        v = summary["validation"]
        checker = "on the meshes" if cfg.collision == "vamp" else "the other engine's checker"
        print(f"re-validation ({cfg.validate_paths:g}x finer, {checker}): "
              f"{v['invalid_paths']} of {v['solutions']} solutions invalid (counted as unsolved)")
    if not args.no_baseline:
        cmp = compare_with_baseline(cfg, best["config"])
        baseline = default_baseline(cfg.loss.name)["planner"]
        print(f"re-evaluated at t = {cfg.max_budget:g} s on the same problems ({cfg.loss.name}):")
        print(f"  best configuration: {cmp['best']:.4g}")
        print(f"  default {baseline}: {cmp['baseline']:.4g}")
        for line in explain_comparison(cmp["best"], cmp["baseline"], loss_name=cfg.loss.name,
                                       min_budget=cfg.min_budget, max_budget=cfg.max_budget,
                                       baseline_name=baseline):
            print(f"  {line}")
    return 0
