"""BOHB (Falkner et al. 2018): Hyperband with a KDE model proposing configurations.

Same schedule and asynchronous issue as :class:`~hyperplan.optimizers.hyperband.Hyperband`;
only the sampling of new configurations differs. HpBandSter 0.7.4's rules,
with its faults removed and three departures that fix its lock-in on
planner-like (conditional) spaces:

* One model per budget. A budget ``b`` with ``n`` results has a model when
  ``n >= min_points_in_model`` and, with
  ``n_good = max(min_points_in_model, top_n_percent * n // 100)`` and
  ``n_bad = max(min_points_in_model, (100 - top_n_percent) * n // 100)``,
  the best ``n_good`` results (failures count as +inf; ties go to the
  earlier told) and the next ``n_bad`` ones (fewer if there are not
  enough) each number more than ``dims``. The largest budget with a model
  is used, whatever budget the new configuration is for. Without one:
  warm-start data (:mod:`~hyperplan.optimizers.warm_start`), then, with
  ``pool_budgets``, all budgets of the run pooled (each result ranked by its
  loss quantile within its budget).
* Without a model, or with probability ``random_fraction`` (drawn only when
  a model exists), the configuration is drawn uniformly.
* Otherwise ``num_samples`` candidates are drawn around uniformly chosen
  good points (:meth:`KDE.sample_around`, numbers with bandwidth x
  ``bandwidth_factor``), each is made a valid configuration (rounded
  integers and categories, NaN for inactive dimensions), and the candidate
  with the smallest ``l_bad / l_good`` is taken (the first one on ties),
  computed in log space (no density underflows; no 1e-32 floor).
* Inactive dimensions of the training data are imputed (:func:`impute`).
* Randomness comes only from the optimizer's generator; nothing falls back
  silently: an error while modelling is a bug and propagates.

The departures (defaults; ``benchmarks/optimizer_suite.py`` and
``benchmarks/bohb_lockin.py`` print the figures, docs/results/optimizers.md has them):

* ``ratio_dims="all"``: every candidate is scored on every dimension, its
  inactive ones keeping the values of the datum it was drawn around (as
  HpBandSter does; ``"active"``, HyperPlan's earlier rule, leaves them
  out). Left out, they make the ratio of a planner with more parameters
  a product of more factors, each > 1 near good points: with two equally
  good planners of 1 and 4 parameters, every late pick went to the one
  with 4 (tests/optimizers/test_bohb_model.py).
* ``category_floor=True``: a category's bandwidth is at least
  ``(c - 1) / (n + c)`` (Laplace's one pseudo-count per category). With
  the normal-reference rule, a category on which all good points agree (a
  planner, a bool) gets ``min_bandwidth``: 99.9% of the candidates keep it
  and the ratio rules out every other value for good.
* ``min_bandwidth=0.03`` (HpBandSter: 1e-3) on the unit scale: when the
  good points of a planner collapse onto one point, candidates drawn with
  3 x 1e-3 cannot leave it; the model re-proposes what it has.

Confirmation (``confirm``, :mod:`~hyperplan.optimizers.base`, 2 by default
for all three of HyperPlan's optimizers; HpBandSter: 1): a configuration
must win on its mean over two evaluations at the largest budget to be the
incumbent, and the model sees a confirmed configuration at that mean (a
configuration that failed its repeat leaves the good points).

``pool_budgets`` (off by default): before any single budget has enough
results, fit one model on all budgets pooled. In the quickstart's schedule
(40 evaluations, 28 new configurations) the model then proposes twice as
many of them (13.9 instead of 6.8, the first 11th instead of 22nd), but the
final regret on the tabular benchmark was not lower (Fetch Shelf 1.26
against 1.22, Fetch Box 0.024 against 0.010, Baxter Box 0.042 against
0.042; 400 seeds; ``benchmarks/short_runs.py``, docs/results/optimizers.md), so it
is not adopted.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.stats import rankdata, spearmanr

from hyperplan.errors import UserError
from hyperplan.optimizers.base import DEFAULT_CONFIRM, Result
from hyperplan.optimizers.hyperband import Hyperband
from hyperplan.optimizers.incumbent import config_key
from hyperplan.optimizers.kde import KDE, impute
from hyperplan.optimizers.space import Int, SearchSpace
from hyperplan.optimizers.warm_start import WarmStart

__all__ = ["BOHB"]

#: own results after which a warm start must agree with them to keep steering (see BOHB._warm_agrees)
WARM_CHECK = 6
#: one-sided 5 % normal quantile: how far above chance the warm model's rank correlation must be
WARM_Z = 1.645


class BOHB(Hyperband):
    """Hyperband whose new configurations come from per-budget KDE models."""

    def __init__(self, space: SearchSpace, *, min_budget: float, max_budget: float, eta: int = 3,
                 n_iterations: int | None = None, seed: int, min_points_in_model: int | None = None,
                 top_n_percent: int = 15, num_samples: int = 64, random_fraction: float = 1 / 3,
                 bandwidth_factor: float = 3.0, min_bandwidth: float = 0.03, category_floor: bool = True,
                 ratio_dims: str = "all", pool_budgets: bool = False, prior_weight: float = 0.0,
                 warm_trust_early: bool = True, warm_start: WarmStart | None = None,
                 confirm: int = DEFAULT_CONFIRM):
        super().__init__(space, min_budget=min_budget, max_budget=max_budget, eta=eta,
                         n_iterations=n_iterations, seed=seed, confirm=confirm)
        if min_points_in_model is None:
            min_points_in_model = space.dims + 1
        _positive_int("min_points_in_model", min_points_in_model)
        _positive_int("num_samples", num_samples)
        if isinstance(top_n_percent, bool) or not isinstance(top_n_percent, int) or not 1 <= top_n_percent <= 99:
            raise UserError(f"top_n_percent must be an integer in [1, 99], got {top_n_percent!r}",
                            field="top_n_percent")
        _number_in("random_fraction", random_fraction, 0.0, 1.0)
        _number_in("bandwidth_factor", bandwidth_factor, 0.0, math.inf, open_low=True)
        _number_in("min_bandwidth", min_bandwidth, 0.0, 0.5, open_low=True)
        self.min_points_in_model = min_points_in_model
        self.top_n_percent = top_n_percent
        self.num_samples = num_samples
        self.random_fraction = float(random_fraction)
        self.bandwidth_factor = float(bandwidth_factor)
        self.min_bandwidth = float(min_bandwidth)
        if ratio_dims not in ("active", "all"):
            raise UserError(f"ratio_dims must be 'active' or 'all', got {ratio_dims!r}", field="ratio_dims")
        for key, v in (("category_floor", category_floor), ("pool_budgets", pool_budgets),
                       ("warm_trust_early", warm_trust_early)):
            if not isinstance(v, (bool, np.bool_)):
                raise UserError(f"{key} must be true or false, got {v!r}", field=key)
        self.category_floor = bool(category_floor)
        self.ratio_dims = ratio_dims
        self.pool_budgets = bool(pool_budgets)
        self.warm_trust_early = bool(warm_trust_early)
        _number_in("prior_weight", prior_weight, 0.0, math.inf)
        self.prior_weight = float(prior_weight)
        self._cardinalities = space.cardinalities
        self._canonical = _Canonical(space)
        self._vectors: dict[float, list[np.ndarray]] = {}
        self._losses: dict[float, list[float]] = {}
        self._top_index: dict[str, int] = {}      # config key -> its point in the largest budget's data
        self._warm: dict[tuple[int, float], tuple[list[np.ndarray], list[float]]] = {}
        self._first: list[dict] = []
        self._warm_verdicts: dict[tuple[float, int], bool] = {}
        if warm_start is not None:
            for source, config, b, loss in warm_start.observations:
                vecs, losses = self._warm.setdefault((source, float(b)), ([], []))
                vecs.append(space.encode(config))
                losses.append(float(loss))
            self._first = [space.validate(c) for c in warm_start.first]

    def _on_result(self, result: Result) -> None:
        super()._on_result(result)
        b = result.job.budget
        self._vectors.setdefault(b, []).append(self.space.encode(result.job.config))
        self._losses.setdefault(b, []).append(result.model_loss)
        if self.confirm > 1 and self._is_top(b):
            self._top_index[config_key(result.job.config)] = len(self._losses[b]) - 1

    def _on_repeat(self, result: Result) -> None:
        """A confirmed configuration is one point of the model at its mean loss, not its first draw: a
        configuration that failed its repeat leaves the good points."""
        b = result.job.budget
        i = self._top_index[config_key(result.job.config)]
        self._losses[b][i] = float(np.mean(self.top_losses(result.job.config)))

    def _groups(self, budget: float | str) -> list[tuple[list[np.ndarray], list[float]]]:
        """The (vectors, losses) groups a model of ``budget`` is fitted on.

        A number: this run's results on that budget. ``"pooled"``: this run's
        results on every budget, one group each. ``("warm", b)``: this run's
        results on ``b`` and, one group per earlier run, the warm-start
        observations mapped to ``b``.
        """
        if budget == "pooled":
            return [(self._vectors[b], self._losses[b]) for b in sorted(self._losses, reverse=True)]
        if isinstance(budget, tuple):
            kind, b = budget
            own = [(self._vectors.get(b, []), self._losses.get(b, []))] if kind == "warm" else []
            return own + [self._warm[key] for key in sorted(self._warm) if key[1] == b]
        return [(self._vectors.get(budget, []), self._losses.get(budget, []))]

    def _ranked(self, budget: float | str) -> tuple[np.ndarray, int]:
        """(vectors best first, their count) of the model of ``budget`` (see :meth:`_groups`).

        One group: by loss (ties to the earlier told). Several: by the loss
        quantile within the point's own group (losses of different budgets or
        runs are not comparable), ties to the earlier group, then the earlier told.
        """
        groups = [g for g in self._groups(budget) if len(g[1])]
        if len(groups) == 1:
            losses = np.asarray(groups[0][1])
            order = np.argsort(losses, kind="stable")
            return np.asarray(groups[0][0])[order], losses.size
        keys, vectors = [], []
        for gi, (vecs, losses) in enumerate(groups):
            losses = np.asarray(losses)
            rank = np.empty(losses.size)
            rank[np.argsort(losses, kind="stable")] = np.arange(losses.size)
            for i in range(losses.size):
                keys.append(((rank[i] + 0.5) / losses.size, gi, i))
                vectors.append(vecs[i])
        if not keys:
            return np.empty((0, self.space.dims)), 0
        order = sorted(range(len(keys)), key=keys.__getitem__)
        return np.asarray(vectors)[order], len(keys)

    def _split(self, budget: float | str | tuple) -> tuple[np.ndarray, np.ndarray] | None:
        """(good, bad) vectors of the model of ``budget`` if it has enough points."""
        vectors, n = self._ranked(budget)
        if n < self.min_points_in_model:
            return None
        n_good = max(self.min_points_in_model, (self.top_n_percent * n) // 100)
        n_bad = max(self.min_points_in_model, ((100 - self.top_n_percent) * n) // 100)
        good, bad = vectors[:n_good], vectors[n_good:n_good + n_bad]
        d = self.space.dims
        if good.shape[0] <= d or bad.shape[0] <= d:
            return None
        return good, bad

    def model_budget(self) -> float | str | tuple | None:
        """The model that would be used now (None: no model yet), the first of:

        the largest budget with enough results of this run; ``("warm", b)``,
        the largest budget with enough results and warm-start observations;
        ``"pooled"``, all budgets of this run together (``pool_budgets``).
        """
        for b in sorted(self._losses, reverse=True):
            if self._split(b) is not None:
                return b
        for b in sorted({key[1] for key in self._warm}, reverse=True):
            if self._split(("warm", b)) is not None and self._warm_agrees(b):
                return ("warm", b)
        if self.pool_budgets and len(self._losses) > 1 and self._split("pooled") is not None:
            return "pooled"
        return None

    def models(self, budget: float | str | tuple | None = None) -> tuple[KDE, KDE] | None:
        """Fit (good, bad) KDEs on ``budget`` (default: the model budget); uses the optimizer's RNG."""
        b = self.model_budget() if budget is None else budget
        if b is None:
            return None
        good, bad = self._split(b)
        kw = {"min_bandwidth": self.min_bandwidth, "category_floor": self.category_floor,
              "prior_weight": self.prior_weight}
        return (KDE(impute(good, self._cardinalities, self.rng), self._cardinalities, **kw),
                KDE(impute(bad, self._cardinalities, self.rng), self._cardinalities, **kw))

    def _warm_agrees(self, budget: float) -> bool:
        """Whether the warm-start model of ``budget`` ranks this run's own results right so far.

        With fewer than ``WARM_CHECK`` results of its own the run trusts the
        earlier runs, unless ``warm_trust_early`` is false: then they steer
        only after passing the check (with ``warm_start_first: 0``, a
        cautious start: level with cold on every unrelated source measured,
        at the cost of most of a related one's gain; docs/results/optimizers.md).
        After that, the warm-only model's density ratio must correlate
        positively (Spearman) with the loss quantiles of the run's own
        results (each within its budget; all tied counts as no),
        by more than chance: rho > ``WARM_Z`` / sqrt(n - 1), a one-sided 5 %
        test of no relation for n results. With "rho > 0" alone an unrelated
        run passed about half the checks and kept steering (it needed 45.8
        evaluations to the target against 33.2 cold, p = 0.04;
        benchmarks/warm_start.py). An earlier run whose good region is bad
        here stops steering the sampling.
        """
        if sum(len(v) for v in self._losses.values()) < WARM_CHECK or self._split(("warm-only", budget)) is None:
            return self.warm_trust_early
        key = (budget, sum(len(v) for v in self._losses.values()))
        if key not in self._warm_verdicts:
            good, bad = self.models(("warm-only", budget))
            vectors, quantiles = [], []
            for b in sorted(self._losses):
                losses = np.asarray(self._losses[b])
                quantiles += list((rankdata(losses) - 0.5) / losses.size)      # ties share a rank
                vectors += self._vectors[b]
            x = np.asarray(vectors)
            score = bad.log_pdf(x) - good.log_pdf(x)          # small = predicted good
            rho = spearmanr(score, quantiles).correlation if np.ptp(quantiles) > 0 and np.ptp(score) > 0 else math.nan
            # positive beyond chance: under no relation rho has a standard error of about
            # 1 / sqrt(n - 1), so "rho > 0" alone lets an unrelated run steer half the time
            need = WARM_Z / math.sqrt(max(1, len(quantiles) - 1))
            self._warm_verdicts[key] = bool(np.isfinite(rho) and rho > need)   # all tied: no evidence for it
        return self._warm_verdicts[key]

    def _sample(self, budget: float) -> tuple[dict[str, Any], bool]:
        if self._first:
            return self._first.pop(0), True
        b = self.model_budget()
        if b is None or self.rng.random() < self.random_fraction:
            return self.space.sample(self.rng), False
        good, bad = self.models()
        rows = self.rng.integers(good.n, size=self.num_samples)
        raw = good.sample_around(rows, self.rng, self.bandwidth_factor)
        candidates = self._canonical(raw)
        scored = candidates
        if self.ratio_dims == "all":
            # every candidate is scored on every dimension; inactive ones keep the
            # (rounded) values of the datum it was drawn around
            scored = np.where(np.isnan(candidates), np.where(self._cardinalities > 0, np.rint(raw), raw),
                              candidates)
        score = bad.log_pdf(scored) - good.log_pdf(scored)
        best = int(np.argmin(score))
        config = self.space.decode(candidates[best])
        self.space.validate(config)
        return config, True


class _Canonical:
    """``SearchSpace.canonical`` for many vectors at once (rows of a matrix).

    Numbers are clipped to [0, 1] (integers rounded to their grid), category
    indices rounded, and the dimensions of inactive parameters set to NaN,
    evaluating the conditions in the space's dependency order.
    """

    def __init__(self, space: SearchSpace):
        self.space = space
        params = space.parameters
        index = {p.name: i for i, p in enumerate(params)}
        self.card = space.cardinalities
        self.order: list[tuple[int, list[tuple[int, np.ndarray]]]] = []
        done: set[int] = set()
        while len(done) < len(params):
            for i, p in enumerate(params):
                parents = [index[name] for name in p.active_when]
                if i in done or any(j not in done for j in parents):
                    continue
                conds = [(index[name], np.array([params[index[name]].index(v) for v in allowed], dtype=float))
                         for name, allowed in p.active_when.items()]
                self.order.append((i, conds))
                done.add(i)
        self.ints = [i for i, p in enumerate(params) if isinstance(p, Int)]

    def __call__(self, raw: np.ndarray) -> np.ndarray:
        x = np.array(raw, dtype=float)
        cat = self.card > 0
        x[:, cat] = np.clip(np.rint(x[:, cat]), 0, self.card[cat] - 1)
        x[:, ~cat] = np.clip(x[:, ~cat], 0.0, 1.0)
        params = self.space.parameters
        for i in self.ints:
            p = params[i]
            x[:, i] = [p.to_unit(p.from_unit(u)) for u in x[:, i]]
        for i, conds in self.order:
            active = np.ones(x.shape[0], dtype=bool)
            for j, allowed in conds:
                active &= np.isin(x[:, j], allowed)     # NaN (inactive parent) is in no set
            x[~active, i] = np.nan
        return x


def _positive_int(key: str, v: Any) -> None:
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise UserError(f"{key} must be a positive integer, got {v!r}", field=key)


def _number_in(key: str, v: Any, low: float, high: float, open_low: bool = False) -> None:
    ok = not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v) and \
        (low < v if open_low else low <= v) and v <= high
    if not ok:
        lo = "(" if open_low else "["
        raise UserError(f"{key} must be a number in {lo}{low}, {high}], got {v!r}", field=key)
