"""BOHB vs Hyperband vs random search on synthetic conditional multi-fidelity problems.

Each problem instance (one per seed) has the shape of HyperPlan's speed
space: a categorical ``planner`` with 8 values selects one of 8 loss
functions, each with its own conditional parameters (a log-scaled
``range``, an int ``max_nearest_neighbors``, a ``goal_bias``, a bool, a
categorical ``projection`` and, nested under ``projection == end_effector``,
a float ``tilt``). The true loss of planner k is

    offset_k + (log10(range) - c_k)^2 + (goal_bias - g_k)^2
             + ((max_nearest_neighbors - n_k) / 10)^2
             + 0.3 [intermediate_states != b_k] + 0.3 [projection != p_k]
             + (tilt - t_k)^2

(terms only for the active parameters), with one planner at offset 0 and the
others at offsets drawn from [0.3, 1.5]; the optimum is known in closed
form. An evaluation at budget b observes the true loss plus Gaussian noise
of standard deviation ``0.5 * sqrt(min_budget / b)``: larger budgets are
less noisy. Every optimizer gets the same total budget: Hyperband and BOHB
run ``--iterations`` Hyperband iterations, random search runs
``floor(total / max_budget)`` configurations at the maximum budget. The
final regret is the true loss of the optimizer's incumbent (best observed
loss on the largest budget) minus the optimum.

Run: ``python benchmarks/optimizers.py [--seeds 20] [--iterations 10]``
(about 15 s for 20 seeds on one core; BOHB takes nearly all of it).

Measured (HpBandSter's defaults, 10 iterations = 3402 budget units, random
search 42 configurations at 81): over seeds 0-19, mean final regret BOHB
0.074, Hyperband 0.104, random search 0.284 (BOHB / random = 0.26); over
seeds 0-49, BOHB 0.116, Hyperband 0.084, random search 0.269 (BOHB /
random = 0.43). BOHB's median regret is the lowest in both, but on some
instances it locks onto a good-but-not-best region of the right planner
(the good points collapse and with ``min_bandwidth = 1e-3`` the candidates
cannot leave it); ``--min-bandwidth 0.03`` gives mean 0.086 over seeds 0-49.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
import zlib
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from hyperplan.optimizers import BOHB, Hyperband, RandomSearch  # noqa: E402
from hyperplan.space import Bool, Categorical, Float, Int, SearchSpace  # noqa: E402

PLANNERS = [f"P{k}" for k in range(8)]
RANGE = PLANNERS[1:]
NN = ["P0", "P1"]
GOAL = ["P2", "P3", "P4", "P5"]
INTER = ["P2", "P3"]
PROJ = ["P4", "P5", "P6", "P7"]


def make_space() -> SearchSpace:
    return SearchSpace([
        Categorical("planner", PLANNERS, "P0"),
        Int("max_nearest_neighbors", 1, 20, 10, active_when={"planner": NN}),
        Float("range", 1, 500, 2.0, log=True, active_when={"planner": RANGE}),
        Bool("intermediate_states", False, active_when={"planner": INTER}),
        Float("goal_bias", 0, 1, 0.05, active_when={"planner": GOAL}),
        Categorical("projection", ["shoulder", "end_effector"], "shoulder", active_when={"planner": PROJ}),
        Float("tilt", 0, 1, 0.5, active_when={"projection": ["end_effector"]}),
    ])


class Problem:
    """One random instance; ``loss(config, budget, job_id)`` is noisy, ``true_loss`` is not."""

    def __init__(self, seed: int, min_budget: float):
        rng = np.random.default_rng(10_000 + seed)
        self.min_budget = min_budget
        self.offset = rng.uniform(0.3, 1.5, len(PLANNERS))
        self.offset[rng.integers(len(PLANNERS))] = 0.0
        self.c = rng.uniform(0.0, math.log10(500), len(PLANNERS))
        self.g = rng.uniform(0, 1, len(PLANNERS))
        self.n = rng.integers(1, 21, len(PLANNERS))
        self.b = rng.integers(2, size=len(PLANNERS)).astype(bool)
        self.p = rng.choice(["shoulder", "end_effector"], len(PLANNERS))
        self.t = rng.uniform(0, 1, len(PLANNERS))
        self.seed = seed
        self.optimum = float(self.offset.min())  # every term can be zero

    def true_loss(self, c: dict) -> float:
        k = PLANNERS.index(c["planner"])
        v = self.offset[k]
        if "range" in c:
            v += (math.log10(c["range"]) - self.c[k]) ** 2
        if "goal_bias" in c:
            v += (c["goal_bias"] - self.g[k]) ** 2
        if "max_nearest_neighbors" in c:
            v += ((c["max_nearest_neighbors"] - self.n[k]) / 10) ** 2
        if "intermediate_states" in c:
            v += 0.3 * (c["intermediate_states"] != self.b[k])
        if "projection" in c:
            v += 0.3 * (c["projection"] != self.p[k])
            if c["projection"] == "end_effector":
                v += (c["tilt"] - self.t[k]) ** 2
        return float(v)

    def loss(self, c: dict, budget: float, job_id: str) -> float:
        noise = np.random.default_rng([self.seed, zlib.crc32(job_id.encode())]).standard_normal()
        return self.true_loss(c) + 0.5 * math.sqrt(self.min_budget / budget) * noise


def run(opt, problem: Problem) -> tuple[float, float]:
    used = 0.0
    while not opt.finished:
        job = opt.ask()
        assert job is not None, "sequential driver: an optimizer must have a job until it is finished"
        opt.tell(job.id, problem.loss(job.config, job.budget, job.id))
        used += job.budget
    return problem.true_loss(opt.incumbent().job.config) - problem.optimum, used


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=20, help="problem instances / optimizer seeds (default 20)")
    ap.add_argument("--iterations", type=int, default=10, help="Hyperband iterations (default 10)")
    ap.add_argument("--min-budget", type=float, default=1.0)
    ap.add_argument("--max-budget", type=float, default=81.0)
    ap.add_argument("--eta", type=int, default=3)
    ap.add_argument("--min-bandwidth", type=float, default=1e-3, help="BOHB's (default 1e-3, HpBandSter's)")
    ap.add_argument("--bandwidth-factor", type=float, default=3.0, help="BOHB's (default 3, HpBandSter's)")
    args = ap.parse_args(argv)

    space = make_space()
    settings = dict(min_budget=args.min_budget, max_budget=args.max_budget, eta=args.eta,
                    n_iterations=args.iterations)
    total = Hyperband(space, seed=0, **settings).total_budget
    n_random = int(total // args.max_budget)
    print(f"space: {space.dims} dims; budgets {args.min_budget:g}..{args.max_budget:g}, eta {args.eta}, "
          f"{args.iterations} iterations = {total:g} budget units; random search: {n_random} configs at "
          f"{args.max_budget:g}; {args.seeds} seeds")
    regrets: dict[str, list[float]] = {"BOHB": [], "Hyperband": [], "RandomSearch": []}
    times = dict.fromkeys(regrets, 0.0)
    for seed in range(args.seeds):
        problem = Problem(seed, args.min_budget)
        for name in regrets:
            if name == "BOHB":
                opt = BOHB(space, seed=seed, min_bandwidth=args.min_bandwidth,
                           bandwidth_factor=args.bandwidth_factor, **settings)
            elif name == "Hyperband":
                opt = Hyperband(space, seed=seed, **settings)
            else:
                opt = RandomSearch(space, max_budget=args.max_budget, n_configs=n_random, seed=seed)
            t0 = time.perf_counter()
            regret, used = run(opt, problem)
            times[name] += time.perf_counter() - t0
            assert used <= total + 1e-9
            regrets[name].append(regret)
    print(f"{'optimizer':<13} {'mean regret':>12} {'± s.e.':>8} {'median':>8} {'time/seed':>10}")
    for name, r in regrets.items():
        r = np.asarray(r)
        print(f"{name:<13} {r.mean():12.4f} {r.std(ddof=1) / math.sqrt(r.size) if r.size > 1 else 0:8.4f} "
              f"{np.median(r):8.4f} {times[name] / args.seeds:9.2f}s")
    rand = np.mean(regrets["RandomSearch"])
    print(f"ratio BOHB / random search (mean regret): {np.mean(regrets['BOHB']) / rand:.3f}")
    print(f"ratio Hyperband / random search (mean regret): {np.mean(regrets['Hyperband']) / rand:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
