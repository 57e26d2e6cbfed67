"""Product-kernel density estimate over a search space's unit encoding.

Dimensions follow :meth:`hyperplan.optimizers.space.SearchSpace.encode`: numbers in
[0, 1] (``cardinality`` 0) and category indices (``cardinality`` c >= 1).

Kernels
    * numbers: a Gaussian truncated to [0, 1] (it integrates to one on the
      unit interval, so points near a bound are not penalised);
    * categories: Aitchison–Aitken, ``1 - lam`` for the same category and
      ``lam / (c - 1)`` for each other one (as statsmodels' ``'u'`` type).

Bandwidths (normal reference, as statsmodels' default ``normal_reference``
that HpBandSter uses): ``1.06 * sigma * n^(-1 / (4 + d))`` with ``n`` data
points in ``d`` dimensions. For numbers ``sigma`` is the standard deviation;
for categories, where the standard deviation of arbitrary indices means
nothing, ``sigma = sqrt(1 - sum_k p_k^2)`` with ``p_k`` the category
frequencies (the standard deviation of the one-hot encoding, summed over
categories: 0 when all points agree). All bandwidths are at least
``min_bandwidth``; category bandwidths are at most ``(c - 1) / c``, where
the kernel becomes uniform. With ``category_floor`` a category's bandwidth is
at least ``(c - 1) / (n + c)`` (each category the data lacks keeps Laplace's
``1 / (n + c)``). ``prior_weight`` w > 0 adds the uniform density as one more
kernel of weight w (the density is then bounded below by ``w / (n + w)``
times the uniform one).

Inactive dimensions
    The data must be complete: :func:`impute` fills NaN (inactive) entries
    first. A query point may contain NaN: those dimensions are left out of
    its density (the same for every model, so density ratios compare only
    what the configuration actually uses).
"""

from __future__ import annotations

import numpy as np
from scipy.special import logsumexp, ndtr, ndtri

__all__ = ["KDE", "impute", "normal_reference_bandwidth"]

_LOG_SQRT_2PI = 0.5 * np.log(2.0 * np.pi)


def impute(data: np.ndarray, cardinalities: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Fill NaN entries of ``data`` (rows = points), as HpBandSter but complete.

    For each row, while it has NaN entries: take its first NaN dimension,
    pick at random a donor row of ``data`` in which that dimension is set,
    and copy the donor's values into all of the row's NaN dimensions (so
    sibling parameters come from one configuration). Without a donor the
    dimension gets a uniform random value. Unlike HpBandSter's loop, this
    one does not stop early when dimension 0 is the only NaN.
    """
    data = np.asarray(data, dtype=float)
    out = data.copy()
    card = np.asarray(cardinalities)
    finite = np.isfinite(data)
    for i in range(out.shape[0]):
        row = out[i]
        nan = np.flatnonzero(np.isnan(row))
        while nan.size:
            d = nan[0]
            donors = np.flatnonzero(finite[:, d])
            if donors.size:
                row[nan] = data[donors[rng.integers(donors.size)], nan]
            else:
                row[d] = rng.integers(card[d]) if card[d] > 0 else rng.random()
            nan = np.flatnonzero(np.isnan(row))
    return out


def normal_reference_bandwidth(data: np.ndarray, cardinalities: np.ndarray,
                               min_bandwidth: float = 1e-3, category_floor: bool = False) -> np.ndarray:
    """Per-dimension bandwidths by the rule in the module docstring.

    ``category_floor``: a category's bandwidth is at least ``(c - 1) / (n + c)``,
    so each category the data lacks keeps the probability ``1 / (n + c)`` that
    Laplace's rule (one pseudo-count per category) gives it.
    """
    data = np.asarray(data, dtype=float)
    n, d = data.shape
    card = np.asarray(cardinalities)
    factor = 1.06 * n ** (-1.0 / (4.0 + d))
    sigma = np.std(data, axis=0)
    for j in np.flatnonzero(card > 0):
        counts = np.bincount(data[:, j].astype(int), minlength=card[j])
        p = counts / n
        sigma[j] = np.sqrt(max(0.0, 1.0 - float(np.sum(p * p))))
    bw = np.maximum(factor * sigma, min_bandwidth)
    cat = card > 0
    if category_floor:
        bw[cat] = np.maximum(bw[cat], (card[cat] - 1) / (n + card[cat]))
    bw[cat] = np.minimum(bw[cat], (card[cat] - 1) / card[cat])
    return bw


class KDE:
    """A density over complete data (no NaN); see the module docstring."""

    def __init__(self, data: np.ndarray, cardinalities: np.ndarray, *, min_bandwidth: float = 1e-3,
                 bandwidth: np.ndarray | None = None, category_floor: bool = False,
                 prior_weight: float = 0.0):
        data = np.asarray(data, dtype=float)
        if data.ndim != 2 or data.shape[0] == 0:
            raise ValueError(f"expected a non-empty (n, d) array, got shape {data.shape}")
        if not np.all(np.isfinite(data)):
            raise ValueError("KDE data must be complete; impute() inactive entries first")
        self.data = data
        self.cardinalities = np.asarray(cardinalities, dtype=int)
        if self.cardinalities.shape != (data.shape[1],):
            raise ValueError(f"expected {data.shape[1]} cardinalities, got {self.cardinalities.shape}")
        self.min_bandwidth = float(min_bandwidth)
        if bandwidth is None:
            bandwidth = normal_reference_bandwidth(data, self.cardinalities, self.min_bandwidth,
                                                   category_floor)
        self.bandwidth = np.asarray(bandwidth, dtype=float)
        if not prior_weight >= 0:
            raise ValueError(f"prior_weight must be >= 0, got {prior_weight!r}")
        self.prior_weight = float(prior_weight)
        self._num = self.cardinalities == 0
        self._cat = ~self._num

    @property
    def n(self) -> int:
        return self.data.shape[0]

    def log_pdf(self, points: np.ndarray) -> np.ndarray:
        """Log density at each row of ``points``; NaN dimensions are left out."""
        x = np.atleast_2d(np.asarray(points, dtype=float))
        if x.shape[1] != self.data.shape[1]:
            raise ValueError(f"expected points with {self.data.shape[1]} dimensions, got {x.shape[1]}")
        total = np.zeros((x.shape[0], self.n))
        for j in range(x.shape[1]):
            xj = x[:, j]
            known = np.isfinite(xj)
            if not known.any():
                continue
            m = self.data[:, j]
            h = self.bandwidth[j]
            if self._num[j]:
                z = (xj[known, None] - m[None, :]) / h
                norm = ndtr((1.0 - m) / h) - ndtr(-m / h)
                term = -0.5 * z * z - _LOG_SQRT_2PI - np.log(h) - np.log(norm)[None, :]
            else:
                c = self.cardinalities[j]
                if c == 1:
                    continue
                same = np.rint(xj[known, None]) == m[None, :]
                term = np.where(same, np.log1p(-h), np.log(h / (c - 1)))
            total[known] += term
        if self.prior_weight > 0:
            # the uniform density on the query's known dimensions, as one more kernel of that weight
            known = np.isfinite(x)
            cat = self.cardinalities > 0
            log_prior = -(known[:, cat] * np.log(self.cardinalities[cat])[None, :]).sum(axis=1)
            total = np.column_stack([total, np.log(self.prior_weight) + log_prior])
            return logsumexp(total, axis=1) - np.log(self.n + self.prior_weight)
        return logsumexp(total, axis=1) - np.log(self.n)

    def pdf(self, points: np.ndarray) -> np.ndarray:
        return np.exp(self.log_pdf(points))

    def sample_around(self, rows: np.ndarray, rng: np.random.Generator,
                      bandwidth_factor: float = 3.0) -> np.ndarray:
        """One perturbed copy of each data row in ``rows``, as HpBandSter.

        Numbers: a Gaussian around the datum with bandwidth x
        ``bandwidth_factor``, truncated to [0, 1] (inverse-CDF draw).
        Categories: the datum's category with probability ``1 - bandwidth``,
        else a uniform draw among all categories.
        """
        rows = np.asarray(rows, dtype=int)
        base = self.data[rows]
        out = base.copy()
        k = rows.size
        for j in range(base.shape[1]):
            m = base[:, j]
            if self._num[j]:
                h = max(self.bandwidth[j], self.min_bandwidth) * bandwidth_factor
                lo, hi = ndtr(-m / h), ndtr((1.0 - m) / h)
                u = lo + rng.random(k) * (hi - lo)
                out[:, j] = np.clip(m + h * ndtri(u), 0.0, 1.0)
            else:
                c = self.cardinalities[j]
                keep = rng.random(k) < 1.0 - self.bandwidth[j]
                other = rng.integers(c, size=k)
                out[:, j] = np.where(keep, m, other)
        return out
