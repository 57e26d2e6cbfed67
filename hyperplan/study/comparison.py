"""Tuned against default on the same problems: the ratio, the solved counts, and whether either means anything.

Two things make "the tuned configuration wins" an empty claim, and both are
said instead of it:

- **too easy**: default RRTConnect solves every problem in a few
  milliseconds (median per problem at most :data:`EASY_SECONDS`). Every
  planner solves such problems at once; what the optimizer finds is timing
  jitter, and the problems say nothing about the planners.
- **within noise**: each side's loss is recomputed on its own runs resampled
  with replacement, per problem (:data:`BOOTSTRAP` times, a fixed seed), and
  the two 95 % intervals overlap; or the difference is no larger than the
  run's own repeated evaluations of one configuration at that budget moved
  its loss (:func:`repeat_spread`: timing varies between evaluations more
  than within one, which the bootstrap cannot see).

The comparison is written to ``RUN_DIR/comparison.json`` by ``optimize``
(nothing computed is lost), and the report's first lines come from it or
from ``hyperplan evaluate``'s Table I.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ..fsio import atomic_write_text
from ..optimizers.incumbent import config_key, same_budget
from ..planning.records import EXACT, RunRecord
from .losses import Loss

#: default RRTConnect's median solve time per problem at or under which a set is too easy to tune (s)
EASY_SECONDS = 0.005
BOOTSTRAP = 200
COMPARISON_FILE = "comparison.json"


@dataclass
class Side:
    """One configuration's re-evaluation on the problems."""

    name: str
    config: dict[str, Any]
    loss: float                      # inf: did not finish
    problems: int = 0
    problems_solved: int = 0         # with at least one exact run
    runs: int = 0
    runs_solved: int = 0
    median_times: dict[str, float | None] = field(default_factory=dict)   # per problem, solved runs
    interval: tuple[float, float] | None = None                            # 95 % bootstrap of the loss


def side_of(name: str, config: dict, loss: float | None, records_by_problem: Mapping[str, list[RunRecord]],
            loss_fn: Loss, budget: float, *, seed: int = 0) -> Side:
    recs = {p: list(r) for p, r in records_by_problem.items()}
    side = Side(name, dict(config), math.inf if loss is None else float(loss), problems=len(recs),
                problems_solved=sum(any(r.status == EXACT for r in rs) for rs in recs.values()),
                runs=sum(len(rs) for rs in recs.values()),
                runs_solved=sum(r.status == EXACT for rs in recs.values() for r in rs))
    for p, rs in recs.items():
        times = [r.time for r in rs if r.status == EXACT]
        side.median_times[p] = float(np.median(times)) if times else None
    if recs and all(recs.values()) and math.isfinite(side.loss):
        side.interval = bootstrap_interval(loss_fn, recs, budget, seed=seed)
    return side


def bootstrap_interval(loss_fn: Loss, records_by_problem: Mapping[str, list[RunRecord]], budget: float,
                       *, n: int = BOOTSTRAP, seed: int = 0) -> tuple[float, float]:
    """The 2.5 % and 97.5 % quantiles of the loss over ``n`` resamplings of each problem's runs."""
    rng = np.random.default_rng(seed)
    values = []
    for _ in range(n):
        # numbered anew: the loss refuses a run index twice
        sample = {p: [replace(rs[i], run=k) for k, i in enumerate(rng.integers(0, len(rs), len(rs)))]
                  for p, rs in records_by_problem.items()}
        values.append(loss_fn.evaluate(sample, budget)[0])
    lo, hi = np.quantile(values, [0.025, 0.975])
    return float(lo), float(hi)


def too_easy(baseline: Side) -> str | None:
    """The plain warning when the default planner solves every problem in a few milliseconds, else None."""
    times = list(baseline.median_times.values())
    # the last run of a budget is cut off by time in speed mode: a few unsolved runs are no failure
    if not times or any(t is None for t in times) or baseline.runs_solved < 0.95 * baseline.runs:
        return None
    worst = max(times)
    if worst > EASY_SECONDS:
        return None
    return (f"too easy to tune: default {baseline.config.get('planner', '?')} solves all {len(times)} "
            f"problem(s) in <= {worst * 1e3:.2g} ms (median per problem); every planner solves such problems "
            "at once, so the search mostly measures timing noise. Make the class harder (e.g. narrower gaps "
            "or more clutter between start and goal, goals farther from home, tighter grasp tolerances, "
            "obstacles the straight line hits) and check it with `hyperplan plan` before tuning.")


def repeat_spread(rows: list[Mapping[str, Any]], budget: float) -> float | None:
    """How far re-running moves a loss, as the run itself measured it: over the configurations
    evaluated twice or more at ``budget`` (confirmation repeats), the largest (max - min) / mean of
    their losses; None when no configuration was repeated there."""
    groups: dict[str, list[float]] = {}
    for r in rows:
        if r.get("status") == "SUCCESS" and r.get("loss") is not None and same_budget(r["budget"], budget):
            groups.setdefault(config_key(r["config"]), []).append(float(r["loss"]))
    spreads = [(max(v) - min(v)) / float(np.mean(v)) for v in groups.values() if len(v) > 1 and np.mean(v) > 0]
    return max(spreads) if spreads else None


def overlap(a: Side, b: Side) -> bool:
    if a.interval is None or b.interval is None:
        return False
    return a.interval[0] <= b.interval[1] and b.interval[0] <= a.interval[1]


@dataclass
class Comparison:
    tuned: Side
    default: Side
    budget: float
    loss_name: str
    where: str = "the run's problems, re-evaluated by optimize"
    #: :func:`repeat_spread` of the run at this budget (None: no repeats to tell)
    spread: float | None = None

    @property
    def ratio(self) -> float | None:
        """default / tuned loss (> 1: tuned is better); None when it is not a number."""
        if not (math.isfinite(self.tuned.loss) and math.isfinite(self.default.loss)) or self.tuned.loss <= 0:
            return None
        return self.default.loss / self.tuned.loss

    def verdict(self) -> str:
        """One of: wins, loses, within noise, too easy, did not finish."""
        if not math.isfinite(self.tuned.loss) or not math.isfinite(self.default.loss):
            return "did not finish" if not math.isfinite(self.tuned.loss) else "wins"
        if self.loss_name in ("L_q", "D_q") and too_easy(self.default):
            return "too easy"
        if overlap(self.tuned, self.default) or (
                self.spread is not None and abs(self.default.loss - self.tuned.loss)
                <= self.spread * max(self.default.loss, self.tuned.loss)):
            return "within noise"
        return "wins" if self.tuned.loss < self.default.loss else "loses"

    def headline(self) -> str:
        """The one line a user wants: tuned vs default, the ratio, the solved counts, the verdict."""
        t, d = self.tuned, self.default
        ratio = f"default / tuned = {self.ratio:.2f}" if self.ratio is not None else "no ratio"
        words = {"wins": "the tuned configuration is better, beyond the noise of re-running",
                 "loses": "the tuned configuration is WORSE than the default",
                 "within noise": "the difference is within noise (no larger than re-running the same "
                                 "configuration moves a loss): no evidence that tuning helped",
                 "too easy": "the problems are too easy to tell planners apart: no evidence that tuning helped",
                 "did not finish": "the tuned configuration did not finish"}[self.verdict()]
        return (f"tuned {_loss(t.loss)} vs default {_loss(d.loss)} ({self.loss_name} at t = {self.budget:g} s, "
                f"{self.where}): {ratio}; solved: tuned {t.problems_solved}/{t.problems} problems "
                f"({t.runs_solved}/{t.runs} runs), default {d.problems_solved}/{d.problems} "
                f"({d.runs_solved}/{d.runs} runs); {words}")

    def to_dict(self) -> dict[str, Any]:
        return {"budget": self.budget, "loss_name": self.loss_name, "where": self.where, "spread": self.spread,
                "ratio": self.ratio, "verdict": self.verdict(), "headline": self.headline(),
                "too_easy": too_easy(self.default) if self.loss_name in ("L_q", "D_q") else None,
                "tuned": _side_dict(self.tuned), "default": _side_dict(self.default)}


def _loss(v: float) -> str:
    return f"{v:.4g}" if math.isfinite(v) else "unfinished"


def _side_dict(s: Side) -> dict[str, Any]:
    d = asdict(s)
    d["loss"] = s.loss if math.isfinite(s.loss) else None
    return d


def write_comparison(run_dir: str | Path, cmp: Comparison) -> Path:
    path = Path(run_dir) / COMPARISON_FILE
    atomic_write_text(path, json.dumps(cmp.to_dict(), indent=1) + "\n")
    return path


def read_comparison(run_dir: str | Path) -> dict[str, Any] | None:
    path = Path(run_dir) / COMPARISON_FILE
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None
