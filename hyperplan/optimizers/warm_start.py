"""Warm start: seed a BOHB run with the results of earlier runs.

``optimizer: {warm_start: [RUN_DIR, ...]}`` in a run config. Each earlier
run's store is read through :class:`hyperplan.storage.store.Store`:

* **Observations** (every finished evaluation; failures count +inf) feed
  BOHB's model, ranked only against the observations of their own run and
  budget (losses of other problems are not comparable in value). They are
  used for a budget while the new run has too few points of its own there
  (see :class:`~hyperplan.optimizers.bohb.BOHB`), so an unrelated earlier
  run can steer only the first configurations.
* **Budgets** map by position from the top: the old run's largest budget is
  the new run's largest, its next smaller one the new next smaller, and so
  on; old budgets below the new ladder map to its smallest budget.
* **Best configurations first**: the best ``first`` (``WARM_FIRST``, 3;
  ``optimizer.warm_start_first`` in a run config) configurations of each
  earlier run at its largest budget (by their mean loss there, confirmation
  repeats included) are the new run's first configurations, in that order.
  They are where a related run gains most, and where an unrelated one that
  looks good on small budgets costs most (they pass the first rung and take
  its promotions); with 0 the earlier runs only feed the model
  (benchmarks/warm_start.py ``--first``; docs/optimizers.md, "Warm start").
* Configurations whose planner is not in the new space (or that are not
  valid there) are skipped with one note per run; a missing run directory,
  a directory without a store, or a run with another loss is a
  :class:`~hyperplan.errors.UserError` naming ``optimizer.warm_start``.

Determinism: :func:`snapshot` writes what was read to the new run's output
directory (``warm_start.json``) before the first job; a resumed run reads
that file back instead of the old stores (which may have changed since), so
the optimizer replays identically.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

import numpy as np

from hyperplan.errors import UserError
from hyperplan.fsio import atomic_write_text
from hyperplan.optimizers.hyperband import hyperband_schedule
from hyperplan.optimizers.incumbent import config_key
from hyperplan.optimizers.space import SearchSpace
from hyperplan.storage.store import db_path, open_store

__all__ = ["WARM_FIRST", "WarmStart", "from_results", "load_runs", "map_budget", "snapshot", "warm_start_of_run"]

FIELD = "optimizer.warm_start"
#: best configurations of each earlier run tried first, by default
WARM_FIRST = 3
SNAPSHOT = "warm_start.json"


@dataclass(frozen=True)
class WarmStart:
    """Earlier results for a new run.

    ``observations``: ``(source, config, budget, loss)`` with ``budget`` on
    the new run's ladder and ``loss`` +inf for failures; ``source`` tells
    which earlier run (observations are ranked within source and budget).
    ``first``: configurations to try before any other.
    """

    observations: tuple[tuple[int, dict, float, float], ...] = ()
    first: tuple[dict, ...] = ()
    notes: tuple[str, ...] = field(default=(), compare=False)

    def to_dict(self) -> dict[str, Any]:
        return {"observations": [[s, c, b, None if math.isinf(v) else v] for s, c, b, v in self.observations],
                "first": list(self.first)}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "WarmStart":
        obs = tuple((int(s), dict(c), float(b), math.inf if v is None else float(v))
                    for s, c, b, v in data["observations"])
        return cls(obs, tuple(dict(c) for c in data["first"]))


def map_budget(budget: float, old_ladder: Sequence[float], new_ladder: Sequence[float]) -> float:
    """``budget`` (a rung of ``old_ladder``) at the same position from the top of ``new_ladder``."""
    old = sorted(old_ladder, reverse=True)
    new = sorted(new_ladder, reverse=True)
    k = min(range(len(old)), key=lambda i: abs(math.log(old[i] / budget)))
    return new[min(k, len(new) - 1)]


def load_runs(run_dirs: Sequence[str | os.PathLike], space: SearchSpace, loss: Mapping[str, Any],
              new_ladder: Sequence[float], *, first: int = WARM_FIRST, say: Callable[[str], None] = print,
              file: str | None = None) -> WarmStart:
    """Read the stores of ``run_dirs`` into a :class:`WarmStart` for a run over ``space``."""
    runs = []
    for run_dir in run_dirs:
        path = Path(run_dir)
        if not path.is_dir():
            raise UserError(f"{path}: no such run directory", file=file, field=FIELD)
        if not db_path(path).is_file():
            raise UserError(f"{path}: not a run directory (no results store in it)", file=file, field=FIELD)
        with open_store(path) as store:
            old_loss = store.config.get("loss")
            if old_loss != dict(loss):
                raise UserError(f"{path}: that run used loss {_loss_text(old_loss)}, this one uses "
                                f"{_loss_text(loss)}; losses must match to warm start", file=file,
                                field=FIELD)
            rows = store.results(include_records=False)
        runs.append((str(path), [(r["config"], float(r["budget"]), r["status"], r["loss"]) for r in rows]))
    return from_results(runs, space, new_ladder, first=first, say=say)


def from_results(runs: Sequence[tuple[str, Sequence[tuple[Mapping, float, str, float | None]]]],
                 space: SearchSpace, new_ladder: Sequence[float], *, first: int = WARM_FIRST,
                 say: Callable[[str], None] = print) -> WarmStart:
    """A :class:`WarmStart` from ``(name, [(config, budget, status, loss), ...])`` per earlier run."""
    observations: list = []
    firsts: list[dict] = []
    notes: list[str] = []
    planners = set(space["planner"].choices) if "planner" in space else None
    for source, (name, rows) in enumerate(runs):
        ladder = sorted({float(r[1]) for r in rows})
        skipped: dict[str, int] = {}
        ok = []
        for config, budget, status, loss in rows:
            planner = config.get("planner")
            if planners is not None and planner not in planners:
                skipped[str(planner)] = skipped.get(str(planner), 0) + 1
                continue
            try:
                config = space.validate(config)
            except UserError:
                skipped["(not valid in this space)"] = skipped.get("(not valid in this space)", 0) + 1
                continue
            value = float(loss) if status == "SUCCESS" else math.inf
            ok.append((config, float(budget), value))
            observations.append((source, config, map_budget(float(budget), ladder, new_ladder), value))
        if skipped:
            what = ", ".join(f"{k} ({v})" for k, v in sorted(skipped.items()))
            notes.append(f"note: warm start from {name}: skipped configurations of {what}, not in this space")
            say(notes[-1])
        if ok:
            # by the mean over a configuration's evaluations at the largest budget (its confirmation
            # repeats included), as the earlier run ranked its incumbent
            top = max(b for _, b, _ in ok)
            groups: dict[str, tuple[dict, list[float]]] = {}
            for config, b, v in ok:
                if b == top:
                    groups.setdefault(config_key(config), (config, []))[1].append(v)
            entries = list(groups.values())
            ranked = sorted((float(np.mean(vs)), i) for i, (_, vs) in enumerate(entries))
            taken = 0
            for mean, i in ranked:
                config = entries[i][0]
                if taken == first or not math.isfinite(mean):
                    break
                if config not in firsts:
                    firsts.append(config)
                    taken += 1
    return WarmStart(tuple(observations), tuple(firsts), tuple(notes))


def snapshot(output: Path, fresh: bool, load: Callable[[], WarmStart]) -> WarmStart:
    """The warm start of the run in ``output``: read anew (``fresh``) and saved, or read back."""
    path = Path(output) / SNAPSHOT
    if not fresh:
        if not path.is_file():
            raise UserError(f"resume: {path} is missing; it holds the warm-start data this run began "
                            f"with (start over with --force-new)", field=FIELD)
        return WarmStart.from_dict(json.loads(path.read_text()))
    warm = load()
    atomic_write_text(path, json.dumps(warm.to_dict()))
    return warm


def warm_start_of_run(cfg, space: SearchSpace, *, fresh: bool, say: Callable[[str], None] = print) -> WarmStart:
    """The warm start of the run ``cfg`` (a :class:`hyperplan.study.config.RunConfig`) over ``space``.

    ``fresh``: the run has no events yet, so the earlier runs are read (and
    snapshotted); otherwise the snapshot of its first session is read back.
    """
    ladder = hyperband_schedule(cfg.min_budget, cfg.max_budget, cfg.eta, 1)[0].budgets
    loss = cfg.fingerprint_dict()["loss"]
    return snapshot(cfg.output, fresh, lambda: load_runs(cfg.warm_start, space, loss, ladder, say=say,
                                                         first=cfg.warm_start_first, file=cfg.file))


def _loss_text(loss: Any) -> str:
    if not isinstance(loss, Mapping):
        return repr(loss)
    params = ", ".join(f"{k}={v}" for k, v in loss.items() if k != "name")
    return f"{loss.get('name')}({params})"
