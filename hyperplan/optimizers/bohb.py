"""BOHB (Falkner et al. 2018): Hyperband with a KDE model proposing configurations.

Same schedule and asynchronous issue as :class:`~hyperplan.optimizers.hyperband.Hyperband`;
only the sampling of new configurations differs. HpBandSter 0.7.4's
defaults and rules, with its faults removed:

* One model per budget. A budget ``b`` with ``n`` results has a model when
  ``n >= min_points_in_model`` and, with
  ``n_good = max(min_points_in_model, top_n_percent * n // 100)`` and
  ``n_bad = max(min_points_in_model, (100 - top_n_percent) * n // 100)``,
  the best ``n_good`` results (failures count as +inf; ties go to the
  earlier told) and the next ``n_bad`` ones (fewer if there are not
  enough) each number more than ``dims``. The largest budget with a model
  is used, whatever budget the new configuration is for.
* Without a model, or with probability ``random_fraction`` (drawn only when
  a model exists), the configuration is drawn uniformly.
* Otherwise ``num_samples`` candidates are drawn around uniformly chosen
  good points (:meth:`KDE.sample_around`, numbers with bandwidth x
  ``bandwidth_factor``), each is made a valid configuration (decoded and
  encoded again, which rounds integers and categories and sets the inactive
  dimensions to NaN), and the candidate with the smallest ``l_bad / l_good``
  is taken (the first one on ties). The ratio is computed in log space, so
  no density underflows to zero and no 1e-32 floor is needed.
* Inactive dimensions of the training data are imputed (:func:`impute`);
  a candidate's own inactive dimensions are left out of both densities.
* Randomness comes only from the optimizer's generator; nothing falls back
  silently: an error while modelling is a bug and propagates.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hyperplan.errors import UserError
from hyperplan.optimizers.base import Result
from hyperplan.optimizers.hyperband import Hyperband
from hyperplan.optimizers.kde import KDE, impute
from hyperplan.space import SearchSpace

__all__ = ["BOHB"]


class BOHB(Hyperband):
    """Hyperband whose new configurations come from per-budget KDE models."""

    def __init__(self, space: SearchSpace, *, min_budget: float, max_budget: float, eta: int = 3,
                 n_iterations: int | None = None, seed: int, min_points_in_model: int | None = None,
                 top_n_percent: int = 15, num_samples: int = 64, random_fraction: float = 1 / 3,
                 bandwidth_factor: float = 3.0, min_bandwidth: float = 1e-3):
        super().__init__(space, min_budget=min_budget, max_budget=max_budget, eta=eta,
                         n_iterations=n_iterations, seed=seed)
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
        self._cardinalities = space.cardinalities
        self._vectors: dict[float, list[np.ndarray]] = {}
        self._losses: dict[float, list[float]] = {}

    def _on_result(self, result: Result) -> None:
        super()._on_result(result)
        b = result.job.budget
        self._vectors.setdefault(b, []).append(self.space.encode(result.job.config))
        self._losses.setdefault(b, []).append(result.model_loss)

    def _split(self, budget: float) -> tuple[np.ndarray, np.ndarray] | None:
        """(good, bad) vectors of ``budget`` if it has enough for a model."""
        losses = np.asarray(self._losses.get(budget, []))
        n = losses.size
        if n < self.min_points_in_model:
            return None
        n_good = max(self.min_points_in_model, (self.top_n_percent * n) // 100)
        n_bad = max(self.min_points_in_model, ((100 - self.top_n_percent) * n) // 100)
        order = np.argsort(losses, kind="stable")
        vectors = np.asarray(self._vectors[budget])
        good, bad = vectors[order[:n_good]], vectors[order[n_good:n_good + n_bad]]
        d = self.space.dims
        if good.shape[0] <= d or bad.shape[0] <= d:
            return None
        return good, bad

    def model_budget(self) -> float | None:
        """The budget whose model would be used now (None: no model yet)."""
        for b in sorted(self._losses, reverse=True):
            if self._split(b) is not None:
                return b
        return None

    def models(self) -> tuple[KDE, KDE] | None:
        """Fit (good, bad) KDEs on the model budget; uses the optimizer's RNG."""
        b = self.model_budget()
        if b is None:
            return None
        good, bad = self._split(b)
        kw = {"min_bandwidth": self.min_bandwidth}
        return (KDE(impute(good, self._cardinalities, self.rng), self._cardinalities, **kw),
                KDE(impute(bad, self._cardinalities, self.rng), self._cardinalities, **kw))

    def _sample(self, budget: float) -> tuple[dict[str, Any], bool]:
        b = self.model_budget()
        if b is None or self.rng.random() < self.random_fraction:
            return self.space.sample(self.rng), False
        good, bad = self.models()
        rows = self.rng.integers(good.n, size=self.num_samples)
        raw = good.sample_around(rows, self.rng, self.bandwidth_factor)
        candidates = np.array([self.space.canonical(v) for v in raw])
        score = bad.log_pdf(candidates) - good.log_pdf(candidates)
        best = int(np.argmin(score))
        config = self.space.decode(candidates[best])
        self.space.validate(config)
        return config, True


def _positive_int(key: str, v: Any) -> None:
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise UserError(f"{key} must be a positive integer, got {v!r}", field=key)


def _number_in(key: str, v: Any, low: float, high: float, open_low: bool = False) -> None:
    ok = not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v) and \
        (low < v if open_low else low <= v) and v <= high
    if not ok:
        lo = "(" if open_low else "["
        raise UserError(f"{key} must be a number in {lo}{low}, {high}], got {v!r}", field=key)
