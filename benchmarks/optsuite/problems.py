"""Synthetic conditional multi-fidelity problems shaped like a planner search.

Every problem has a categorical ``planner`` (3 to 15 choices); each planner
activates a subset of shared parameters of the kinds HyperPlan's spaces use:
a float, a log float, an int, a bool and a categorical with a float nested
under one of its values. An instance (one per seed) draws where each
planner's optimum lies; the space is the same for every instance.

Noise-free loss of planner k (unit-encoded values ``u`` of its active
parameters, log scale for the log float)::

    offset_k + sum_j w_j (u_j - c_kj)^2 + 0.3 [bool != b_k] + 0.3 [cat != a_k]

One planner has offset 0, the others offsets in [0.3, 1.5]. Variants:

* ``noise`` - an evaluation at budget b adds Gaussian noise of standard
  deviation ``noise * sqrt(min_budget / b)`` (larger budgets are less noisy);
* ``narrow`` - the best planner is 0 only inside a well of width 0.03 in two
  of its dimensions and 0.6 outside it (worse than the runner-up's 0.3);
* ``reversal`` - the best planner at the largest budget pays ``0.8`` more
  at the smallest budget (linear in log budget), so successive halving on
  small budgets ranks the runner-up (offset 0.3, no penalty) first;
* ``heavy_tail`` - the loss is the q = 0.7 quantile of lognormal solve times
  ``exp(mu_k(u) + 1.0 z)`` (median ``0.05 exp(2 f_k(u))`` seconds), in speed
  mode: runs are drawn until the budget is used, the cut-off run is unsolved,
  nothing solved costs ``b + 1``; 3% of evaluations are TIMEOUT (a hung
  planner, loss +inf for the optimizer).

``evaluate(config, budget, rng)`` returns ``(status, loss, planner_seconds)``;
``true_loss(config)`` is the noise-free loss at the largest budget and
``optimum`` its minimum (known in closed form).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.stats import norm

from hyperplan.optimizers.space import Bool, Categorical, Float, Int, SearchSpace

KINDS = ("a", "r", "n", "b", "c")        # float, log float, int, bool, categorical (+ nested t)
Q = 0.7
Z_Q = float(norm.ppf(Q))


class Synthetic:
    """One instance of a synthetic problem family member (see the module docstring)."""

    def __init__(self, name: str, n_planners: int, seed: int, *, noise: float = 0.5, narrow: bool = False,
                 reversal: bool = False, heavy_tail: bool = False, min_budget: float = 1.0,
                 max_budget: float = 27.0):
        self.name = name
        self.min_budget, self.max_budget = min_budget, max_budget
        self.noise, self.narrow, self.reversal, self.heavy_tail = noise, narrow, reversal, heavy_tail
        self.planners = [f"P{k}" for k in range(n_planners)]
        # the structure (who has which parameter) depends on the problem, not the seed
        srng = np.random.default_rng([n_planners, 7])
        uses = {kind: [] for kind in KINDS}
        for p in self.planners:
            for kind in srng.choice(KINDS, size=int(srng.integers(2, 5)), replace=False):
                uses[str(kind)].append(p)
        for kind in KINDS:
            if not uses[kind]:
                uses[kind].append(self.planners[0])
        self.uses = uses
        self.space = SearchSpace([
            Categorical("planner", self.planners, self.planners[0]),
            Float("a", 0, 1, 0.5, active_when={"planner": uses["a"]}),
            Float("r", 1, 500, 2.0, log=True, active_when={"planner": uses["r"]}),
            Int("n", 1, 20, 10, active_when={"planner": uses["n"]}),
            Bool("b", False, active_when={"planner": uses["b"]}),
            Categorical("c", ["c0", "c1", "c2"], "c1", active_when={"planner": uses["c"]}),
            Float("t", 0, 1, 0.5, active_when={"c": ["c0"]}),
        ], name=name)
        rng = np.random.default_rng([10_000 + seed, n_planners, int(narrow), int(reversal), int(heavy_tail)])
        k = n_planners
        self.offset = rng.uniform(0.3, 1.5, k)
        self.best = int(rng.integers(k))
        self.offset[self.best] = 0.0
        self.runner_up = int((self.best + 1 + rng.integers(k - 1)) % k)
        if narrow or reversal:
            self.offset[self.runner_up] = 0.3
        self.centre = rng.uniform(0.05, 0.95, (k, 4))       # a, r, n, t in unit coordinates
        self.weight = rng.uniform(1.0, 4.0, (k, 4))
        self.bool_best = rng.integers(2, size=k).astype(bool)
        self.cat_best = rng.integers(3, size=k)
        self.seed = seed
        self.optimum = self._value(self._best_config()) if heavy_tail else 0.0

    # --- the noise-free part
    def _unit(self, config: dict) -> dict[str, float]:
        out = {}
        for name in ("a", "r", "n", "t"):
            if name in config:
                out[name] = self.space[name].to_unit(config[name])
        return out

    def _f(self, config: dict) -> float:
        """offset + penalties of the configuration's planner (0 at its optimum)."""
        k = self.planners.index(config["planner"])
        u = self._unit(config)
        v = self.offset[k]
        sq = 0.0
        for j, name in enumerate(("a", "r", "n", "t")):
            if name in u:
                sq += self.weight[k, j] * (u[name] - self.centre[k, j]) ** 2
        if "b" in config:
            v += 0.3 * (bool(config["b"]) != self.bool_best[k])
        if "c" in config:
            v += 0.3 * (["c0", "c1", "c2"].index(config["c"]) != self.cat_best[k])
        if self.narrow and k == self.best:
            dims = [name for name in ("a", "r", "n", "t") if name in u][:2]
            d2 = sum((u[name] - self.centre[k, ("a", "r", "n", "t").index(name)]) ** 2 for name in dims)
            v += 0.6 * (1.0 - math.exp(-d2 / (2 * 0.03 ** 2)))
        return v + sq

    def _value(self, config: dict) -> float:
        f = self._f(config)
        if not self.heavy_tail:
            return f
        return min(0.05 * math.exp(2.0 * f + 1.0 * Z_Q), self.max_budget + 1.0)

    def _best_config(self) -> dict:
        k = self.best
        cfg = {"planner": self.planners[k]}
        for j, name in enumerate(("a", "r", "n")):
            if self.planners[k] in self.uses[name]:
                cfg[name] = self.space[name].from_unit(self.centre[k, j])
        if self.planners[k] in self.uses["b"]:
            cfg["b"] = bool(self.bool_best[k])
        if self.planners[k] in self.uses["c"]:
            cfg["c"] = ["c0", "c1", "c2"][self.cat_best[k]]
            if cfg["c"] == "c0":
                cfg["t"] = self.centre[k, 3]
        return cfg

    def true_loss(self, config: dict) -> float:
        return self._value(config)

    # --- evaluations
    def _penalty(self, config: dict, budget: float) -> float:
        if not self.reversal or self.planners.index(config["planner"]) != self.best:
            return 0.0
        span = math.log(self.max_budget / self.min_budget)
        return 0.8 * math.log(self.max_budget / budget) / span

    def evaluate(self, config: dict, budget: float, rng: np.random.Generator):
        """(status, loss or None, planner-seconds) of one evaluation."""
        if not self.heavy_tail:
            sd = self.noise * math.sqrt(self.min_budget / budget)
            return "SUCCESS", self._f(config) + self._penalty(config, budget) + sd * rng.standard_normal(), budget
        if rng.random() < 0.03:
            return "TIMEOUT", None, budget
        mu = math.log(0.05) + 2.0 * self._f(config)
        used, solved = 0.0, []
        while used < budget and len(solved) < 200:
            t = math.exp(mu + 1.0 * rng.standard_normal())
            if t > budget - used:
                break
            solved.append(t)
            used += t
        loss = float(np.quantile(solved, Q)) if solved else budget + 1.0
        return "SUCCESS", loss, budget


SYNTHETIC = {
    # name: (planners, options)
    "cond3-quiet": (3, {"noise": 0.1}),
    "cond8": (8, {"noise": 0.5}),
    "cond8-noisy": (8, {"noise": 1.5}),
    "cond15": (15, {"noise": 0.5}),
    "narrow8": (8, {"noise": 0.3, "narrow": True}),
    "reversal8": (8, {"noise": 0.3, "reversal": True}),
    "heavytail8": (8, {"heavy_tail": True}),
}


def make_synthetic(name: str, seed: int) -> Synthetic:
    n, opts = SYNTHETIC[name]
    return Synthetic(name, n, seed, **opts)
