"""``hyperplan portfolio``: greedy portfolio selection (paper section III-D) and real races.

:func:`select` estimates the loss of a set of configurations raced on the
same problem (first solution wins) by simulated races drawn from the run
records logged at the largest budget, and adds greedily the candidate that
lowers it most. :func:`race_portfolio` runs real races, one worker process
per member; :func:`compare_races` measures the portfolio against its best
single member. What is estimated from what, and why, is in ``docs/portfolio.md``.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import yaml

from ..engines.describe import resolve_engine
from ..errors import UserError
from ..executors.process import WorkerProcess
from ..planning.records import EXACT, RunRecord
from ..planning.statuses import Status
from ..problems.problem import load_problem
from ..storage.store import open_store
from ..study.best_config import describe_config, planner_config_dict
from ..study.config import RunConfig
from ..study.runner import planning_job

PORTFOLIO_DIR = "portfolio"
DRAWS = 400


@dataclass
class Candidate:
    """One configuration with its solve-time samples per problem at the selection budget."""

    key: str
    config: dict[str, Any]
    job_ids: list[str]
    samples: dict[str, list[tuple[float, float | None, float | None]]]  # problem -> [(time, duration, length)]
    goal_distance: dict[str, float | None]                                # problem -> smallest d (None: no path)
    logged: dict[str, float]                                              # problem -> logged per-problem loss
    loss: float                                                           # logged loss (mean of its evaluations)


@dataclass
class Step:
    size: int
    added: str
    config: dict[str, Any]
    estimated_loss: float
    per_problem: dict[str, float]
    bound: float   # mean over problems of the best logged per-problem loss among the members


@dataclass
class Selection:
    budget: float
    loss_name: str
    problems: list[str]
    candidates: list[Candidate]
    steps: list[Step] = field(default_factory=list)

    @property
    def members(self) -> list[dict[str, Any]]:
        return [s.config for s in self.steps]


def _key(config: dict) -> str:
    return json.dumps(config, sort_keys=True, default=str)


def load_candidates(run_dir: str | Path, budget: float | None = None) -> tuple[float, list[Candidate], list[str]]:
    """The configurations evaluated at ``budget`` (default: the largest) with their run records."""
    with open_store(run_dir) as store:
        rows = [r for r in store.results(include_records=True) if r["status"] == Status.SUCCESS.value]
    if not rows:
        raise UserError("the run has no successful evaluation", file=str(run_dir))
    budgets = sorted({r["budget"] for r in rows})
    if budget is None:
        budget = budgets[-1]
    match = [b for b in budgets if abs(b - budget) <= 1e-9 * max(1.0, budget)]
    if not match:
        raise UserError(f"--time {budget:g}: no evaluation at that budget (evaluated: "
                        f"{', '.join(f'{b:g}' for b in budgets)})")
    budget = match[0]
    by_key: dict[str, Candidate] = {}
    problems: list[str] = []
    for r in rows:
        if abs(r["budget"] - budget) > 1e-9 * max(1.0, budget):
            continue
        k = _key(r["config"])
        c = by_key.get(k)
        if c is None:
            c = by_key[k] = Candidate(k, dict(r["config"]), [], {}, {}, {}, 0.0)
        c.job_ids.append(r["job_id"])
        for p, loss in (r["per_problem_losses"] or {}).items():
            if p not in problems:
                problems.append(p)
            c.logged.setdefault(p, [])
            c.logged[p].append(loss)
        for rec in r["records"] or []:
            p = rec["problem"]
            c.samples.setdefault(p, [])
            if rec["status"] == EXACT:
                c.samples[p].append((float(min(rec["time"], budget)), rec.get("duration"), rec.get("length")))
            d = rec.get("goal_distance")
            if d is not None and (c.goal_distance.get(p) is None or d < c.goal_distance[p]):
                c.goal_distance[p] = float(d)
    for c in by_key.values():
        c.logged = {p: float(np.mean(v)) for p, v in c.logged.items()}
        c.loss = float(np.mean(list(c.logged.values()))) if c.logged else math.inf
        for p in problems:
            c.samples.setdefault(p, [])
            c.goal_distance.setdefault(p, None)
    return budget, list(by_key.values()), problems


def _race_records(problem: str, times: np.ndarray, durations: np.ndarray, lengths: np.ndarray,
                  solved: np.ndarray, d: float | None) -> list[RunRecord]:
    recs = []
    run = 0
    for t, dur, ln in zip(times[solved], durations[solved], lengths[solved]):
        recs.append(RunRecord(problem, run, EXACT, float(t), None if math.isnan(ln) else float(ln), None,
                              None if math.isnan(dur) else float(dur), 0.0, (), 0))
        run += 1
    if not solved.all() or not recs:
        status = "approximate" if d is not None else "timeout"
        recs.append(RunRecord(problem, run, status, float(times.max()) if len(times) else 0.0, None, None,
                              None, d, (), 0))
    return recs


class Estimator:
    """Simulated races of candidate sets (see the module doc), with common random numbers per slot."""

    def __init__(self, loss, budget: float, candidates: list[Candidate], problems: list[str],
                 draws: int = DRAWS, seed: int = 0):
        if loss.mode != "speed":
            raise UserError(f"portfolio: the {loss.name} loss is not a first-solution race "
                            "(only speed-mode losses: L_q, D_q)")
        self.loss, self.budget, self.problems, self.draws = loss, budget, problems, draws
        self.rng = np.random.default_rng(seed)
        self.candidates = candidates

    def draw(self, c: Candidate) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """One slot's ``draws`` samples of (time, duration, length) per problem (inf: not solved)."""
        out = {}
        for p in self.problems:
            s = c.samples.get(p) or []
            if not s:
                out[p] = (np.full(self.draws, np.inf), np.full(self.draws, np.nan), np.full(self.draws, np.nan))
                continue
            idx = self.rng.integers(0, len(s), size=self.draws)
            arr = np.array([(t, np.nan if du is None else du, np.nan if ln is None else ln) for t, du, ln in s],
                           dtype=float)
            out[p] = (arr[idx, 0], arr[idx, 1], arr[idx, 2])
        return out

    @staticmethod
    def combine(current, slot):
        """The race of ``current`` (or None) and one more slot: the earlier finisher per draw."""
        if current is None:
            return slot
        out = {}
        for p, (t0, du0, ln0) in current.items():
            t1, du1, ln1 = slot[p]
            take = t1 < t0
            out[p] = (np.where(take, t1, t0), np.where(take, du1, du0), np.where(take, ln1, ln0))
        return out

    def evaluate(self, race, members: list[Candidate]) -> tuple[float, dict[str, float]]:
        per = {}
        for p in self.problems:
            t, du, ln = race[p]
            solved = np.isfinite(t)
            ds = [m.goal_distance.get(p) for m in members if m.goal_distance.get(p) is not None]
            d = min(ds) if ds else None
            tt = np.where(solved, t, self.budget)
            per[p] = self.loss.problem_loss(p, _race_records(p, tt, du, ln, solved, d), self.budget)
        return self.loss.aggregate(per), per


def select(cfg, run_dir: str | Path, size: int, *, budget: float | None = None, distinct: bool = False,
           draws: int = DRAWS, seed: int = 0) -> Selection:
    """Greedy portfolio of ``size`` configurations from the run's logged records."""
    if size < 1:
        raise UserError(f"--size: expected at least 1, got {size}")
    budget, candidates, problems = load_candidates(run_dir, budget)
    if distinct and size > len(candidates):
        raise UserError(f"--size {size} --distinct: only {len(candidates)} configurations were evaluated "
                        f"at {budget:g} s")
    est = Estimator(cfg.loss, budget, candidates, problems, draws, seed)
    sel = Selection(budget, cfg.loss.name, problems, candidates)
    race, members, used = None, [], set()
    for k in range(1, size + 1):
        best = None
        for c in candidates:
            if distinct and c.key in used:
                continue
            trial = Estimator.combine(race, est.draw(c))
            value, per = est.evaluate(trial, members + [c])
            if best is None or value < best[0] - 1e-12:
                best = (value, per, c, trial)
        value, per, c, trial = best
        race, members = trial, members + [c]
        used.add(c.key)
        bound = float(np.mean([min(m.logged.get(p, math.inf) for m in members) for p in problems]))
        sel.steps.append(Step(k, c.key, c.config, value, per, bound))
    return sel


# ----------------------------------------------------------------------------- races
@dataclass
class RaceResult:
    problem: str
    race: int
    time: float | None          # the winner's planning time; None: nobody solved within t
    winner: int | None
    wall: float
    record: RunRecord | None


def race_portfolio(cfg, configs: list[dict], problems: list[str], budget: float, races: int,
                   say: Callable[[str], None] = print) -> list[RaceResult]:
    """Race ``configs`` (one worker process each) ``races`` times on each problem; first solution wins."""
    workers = [WorkerProcess(cfg.engine, cfg.memory_limit_mb, name=f"p{i}") for i in range(len(configs))]
    results: list[RaceResult] = []
    pool = cf.ThreadPoolExecutor(max_workers=len(configs))

    def job(i, problem, t, jid):
        return planning_job(cfg, configs[i], t, jid, problems=[problem], max_runs=1)

    def warm(problem):
        # load the problem in every worker (a restarted one too) before any clock starts
        list(pool.map(lambda i: workers[i].run(job(i, problem, 0.005, "warm")), range(len(configs))))

    try:
        for problem in problems:
            pid = load_problem(problem).id
            warm(problem)
            for r in range(races):
                started = time.monotonic()
                futures = {pool.submit(workers[i].run, job(i, problem, budget, f"race-{r}")): i
                           for i in range(len(configs))}
                winner, record, best_cut = None, None, None
                for fut in cf.as_completed(futures):
                    out = fut.result()
                    i = futures[fut]
                    rec = out.records[0] if out.records else None
                    if winner is None and out.status == Status.SUCCESS and rec is not None and rec.status == EXACT:
                        winner, record = i, rec
                        wall = time.monotonic() - started
                        for k, w in enumerate(workers):
                            if k != i:
                                w.interrupt()   # the others are stopped; their run() returns CRASHED
                    elif winner is None and rec is not None:
                        if best_cut is None or (rec.goal_distance is not None and
                                                (best_cut.goal_distance is None or
                                                 rec.goal_distance < best_cut.goal_distance)):
                            best_cut = rec
                if winner is None:
                    wall = time.monotonic() - started
                results.append(RaceResult(pid, r, record.time if record else None, winner, wall,
                                          record or best_cut))
                say(f"  {pid} race {r + 1}/{races}: "
                    + (f"{record.time:.3f} s (member {winner + 1})" if record else f"unsolved in {budget:g} s"))
                if winner is not None and len(configs) > 1:
                    warm(problem)
    finally:
        for w in workers:
            w.kill()
        pool.shutdown(wait=True)
    return results


def race_loss(loss, results: list[RaceResult], budget: float) -> tuple[float, dict[str, float]]:
    """The run's loss over races: each race is one run of the problem."""
    per = {}
    for p in dict.fromkeys(r.problem for r in results):
        mine = [r for r in results if r.problem == p]
        solved = [r for r in mine if r.time is not None]
        recs = [RunRecord(p, n, EXACT, float(r.time), r.record.length, r.record.simplified_length,
                          r.record.duration, 0.0, (), r.record.checks) for n, r in enumerate(solved)]
        if not solved:
            ds = [r.record.goal_distance for r in mine if r.record is not None and r.record.goal_distance is not None]
            d = min(ds) if ds else None
            recs.append(RunRecord(p, 0, "approximate" if d is not None else "timeout", float(budget),
                                  None, None, None, d, (), 0))
        per[p] = loss.problem_loss(p, recs, budget)
    return loss.aggregate(per), per


@dataclass
class RaceComparison:
    size: int
    races: int
    budget: float
    cores: int
    portfolio_loss: float
    single_loss: float
    portfolio_per_problem: dict[str, float]
    single_per_problem: dict[str, float]
    portfolio_median: float | None
    single_median: float | None
    wins: dict[int, int]
    engine: str = ""

    @property
    def speedup(self) -> float:
        return self.single_loss / self.portfolio_loss if self.portfolio_loss > 0 else math.inf

    @property
    def median_speedup(self) -> float | None:
        if self.portfolio_median and self.single_median:
            return self.single_median / self.portfolio_median
        return None


def compare_races(cfg: RunConfig, members: list[dict], problems: list[str], budget: float, races: int,
                  say: Callable[[str], None] = print) -> RaceComparison:
    """Race the portfolio and its best single member on the same problems; the speedup."""
    cfg = dataclasses.replace(cfg, engine=resolve_engine(cfg.engine))   # both sides on the same engine
    say(f"racing the portfolio ({len(members)} processes) {races} times per problem:")
    port = race_portfolio(cfg, members, problems, budget, races, say)
    say("the best single configuration, the same races on one process:")
    single = race_portfolio(cfg, members[:1], problems, budget, races, say)
    pl, pp = race_loss(cfg.loss, port, budget)
    sl, sp = race_loss(cfg.loss, single, budget)

    def median(rs):
        ts = [r.time for r in rs if r.time is not None]
        return float(np.median(ts)) if len(ts) == len(rs) and ts else None

    wins: dict[int, int] = {}
    for r in port:
        if r.winner is not None:
            wins[r.winner + 1] = wins.get(r.winner + 1, 0) + 1
    return RaceComparison(len(members), races, budget, os.cpu_count() or 1, pl, sl, pp, sp,
                          median(port), median(single), wins, cfg.engine)


# ----------------------------------------------------------------------------- output
def selection_markdown(sel: Selection) -> str:
    lines = [f"Greedy portfolio from {len(sel.candidates)} configurations evaluated at t = {sel.budget:g} s "
             f"({sel.loss_name}, {len(sel.problems)} problem(s)); loss estimated from the logged run records "
             "by simulated races (first solution wins).", "",
             "| size | added configuration | estimated portfolio loss | bound: best member per problem |",
             "| ---: | --- | ---: | ---: |"]
    for s in sel.steps:
        lines.append(f"| {s.size} | {describe_config(s.config)} | {s.estimated_loss:.4g} | {s.bound:.4g} |")
    return "\n".join(lines) + "\n"


def comparison_markdown(cmp: RaceComparison) -> str:
    med = (f"; median race time {cmp.single_median:.3f} s -> {cmp.portfolio_median:.3f} s "
           f"(x{cmp.median_speedup:.2f})" if cmp.median_speedup else "")
    return (f"Measured: {cmp.races} races per problem at t = {cmp.budget:g} s on {cmp.cores} core(s), "
            f"{cmp.engine} engine: "
            f"portfolio of {cmp.size} loss {cmp.portfolio_loss:.4g}, best single configuration "
            f"{cmp.single_loss:.4g}: speedup x{cmp.speedup:.2f}{med}. Wins per member: "
            + ", ".join(f"#{k}: {v}" for k, v in sorted(cmp.wins.items())) + ".\n")


def write_outputs(sel: Selection, out_dir: str | Path, cmp: RaceComparison | None = None) -> dict[str, Path]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    md = out / "portfolio.md"
    md.write_text(selection_markdown(sel) + ("\n" + comparison_markdown(cmp) if cmp else ""))
    members = out / "portfolio.yaml"
    members.write_text(yaml.safe_dump({"budget": sel.budget, "loss": sel.loss_name, "configurations": [
        planner_config_dict(s.config) for s in sel.steps]}, sort_keys=False))
    raw = out / "portfolio.json"
    data = {"budget": sel.budget, "loss": sel.loss_name, "problems": sel.problems,
            "steps": [dataclasses.asdict(s) for s in sel.steps]}
    if cmp:
        data["races"] = {**dataclasses.asdict(cmp), "speedup": cmp.speedup, "median_speedup": cmp.median_speedup}
    raw.write_text(json.dumps(data, indent=1, default=str))
    return {"markdown": md, "yaml": members, "json": raw}
