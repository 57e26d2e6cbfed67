"""The ``hyperplan plan`` command that plans as a run's evaluations did.

A run's jobs are made by :func:`hyperplan.study.runner.planning_job` from the run
config; this writes the same settings as ``plan`` options, so a plan by hand
measures what the run measured (same segment fraction, re-planning bound,
simplification, representation, robot model, seeds). Only options that
differ from ``plan``'s defaults are written.
"""

from __future__ import annotations

import os
import shlex
from pathlib import Path

from ..constants import M
from ..planning.job import DEFAULT_OCTOMAP_RESOLUTION, DEFAULT_SEGMENT_FRACTION
from .config import RunConfig

#: plan's defaults for the settings a run config can change
PLAN_DEFAULTS = {"segment_fraction": DEFAULT_SEGMENT_FRACTION, "max_runs": 1000, "simplify_time": 1.0,
                 "octomap_resolution": DEFAULT_OCTOMAP_RESOLUTION, "representation": "mesh", "collision": "mesh",
                 "engine": "auto", "seed": 0}


def _shown(path: str, absolute: bool = False) -> str:
    rel = os.path.relpath(path)
    return rel if not absolute and not rel.startswith("../../") else str(Path(path).resolve())


def plan_arguments(cfg: RunConfig, budget: float, *, job_id: str | None = None) -> list[str]:
    """``plan`` options (after the problems) for evaluating a configuration at ``budget`` as ``cfg`` does."""
    args = ["--time", f"{budget:g}"]
    if cfg.loss.mode == "convergence":
        args += ["--mode", "convergence", "--runs", str(cfg.loss.m or M)]
    if cfg.loss.name == "D_q":
        args.append("--simplify")
    values = {"segment_fraction": cfg.segment_fraction, "max_runs": cfg.max_runs, "simplify_time": cfg.simplify_time,
              "octomap_resolution": cfg.octomap_resolution, "representation": cfg.representation,
              "collision": cfg.collision, "engine": cfg.engine, "seed": cfg.seed}
    for name, value in values.items():
        if name == "simplify_time" and cfg.loss.name != "D_q":
            continue
        if name == "octomap_resolution" and cfg.representation != "octomap":
            continue
        if value != PLAN_DEFAULTS[name]:
            args += [f"--{name.replace('_', '-')}", f"{value:g}" if isinstance(value, float) else str(value)]
    if cfg.validate_paths is not None:
        # the factor always: plan's default depends on the collision model (10, or 1 for vamp)
        args += ["--validate", "--validation-factor", f"{cfg.validate_paths:g}"]
    elif cfg.collision == "vamp":
        args.append("--no-validate")   # plan re-validates vamp paths unless told not to
    if job_id:
        args += ["--job-id", job_id]
    return args


def plan_command(cfg: RunConfig, config_file: str | Path, budget: float, *, job_id: str | None = None,
                 problems: list[str] | None = None, absolute: bool = False) -> str:
    """The whole command line: ``hyperplan plan PROBLEMS --config BEST.yaml ...`` (paths relative to
    the current folder, or ``absolute`` for a document read elsewhere)."""
    files = [_shown(p, absolute) for p in (problems or cfg.problems)]
    words = ["hyperplan", "plan", *files, "--config", _shown(str(config_file), absolute),
             *plan_arguments(cfg, budget, job_id=job_id)]
    return " ".join(shlex.quote(w) for w in words)
