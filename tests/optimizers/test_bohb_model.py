"""BOHB's departures from HpBandSter: each on a small case where it matters."""

import math

import numpy as np
import pytest

from hyperplan.optimizers import BOHB
from hyperplan.optimizers.bohb import _Canonical
from hyperplan.optimizers.kde import KDE, normal_reference_bandwidth
from hyperplan.optimizers.space import Bool, Categorical, Float, Int, SearchSpace, load
from tests.conftest import ROOT

SPEED = ROOT / "configs" / "spaces" / "speed.yaml"

NESTED = SearchSpace([
    Categorical("planner", ["A", "B", "C"], "A"),
    Int("n", 1, 20, 10, active_when={"planner": ["A"]}),
    Float("r", 1, 500, 2.0, log=True, active_when={"planner": ["B", "C"]}),
    Bool("b", False, active_when={"planner": ["C"]}),
    Categorical("p", ["u", "v"], "u", active_when={"planner": ["B", "C"]}),
    Float("t", 0, 1, 0.5, active_when={"p": ["v"]}),
])


@pytest.mark.parametrize("space", [load(SPEED), NESTED], ids=["speed", "nested"])
def test_batch_canonical_equals_the_space_one(space):
    rng = np.random.default_rng(0)
    raw = rng.random((400, space.dims)) * 1.2 - 0.1
    card = space.cardinalities
    raw[:, card > 0] = rng.integers(0, card[card > 0], size=(400, int(np.sum(card > 0))))
    expected = np.array([space.canonical(v) for v in raw])
    np.testing.assert_allclose(_Canonical(space)(raw), expected, rtol=0, atol=1e-12)


def test_category_floor_keeps_laplace_mass_for_unseen_categories():
    same = np.array([[0.5, 2]] * 6)
    old = normal_reference_bandwidth(same, np.array([0, 4]))
    assert old[1] == 1e-3                               # HpBandSter: one planner left, the others ~0
    bw = normal_reference_bandwidth(same, np.array([0, 4]), category_floor=True)
    assert math.isclose(bw[1], 3 / 10)                  # (c - 1) / (n + c)
    kde = KDE(same, np.array([0, 4]), category_floor=True)
    p_other = kde.pdf(np.array([[np.nan, 0.0]]))[0]
    assert math.isclose(p_other, 1 / 10)                # Laplace: 1 / (n + c)
    spread = np.array([[0.1, 0], [0.2, 1], [0.3, 2], [0.4, 3]])
    np.testing.assert_allclose(normal_reference_bandwidth(spread, np.array([0, 4]), category_floor=True),
                               normal_reference_bandwidth(spread, np.array([0, 4])))   # no effect when spread


def test_prior_weight_density_still_integrates_to_one_and_is_bounded_below():
    rng = np.random.default_rng(0)
    data = np.column_stack([rng.random(12) * 0.2, rng.integers(3, size=12)])
    kde = KDE(data, np.array([0, 3]), prior_weight=1.0)
    grid = (np.arange(4000) + 0.5) / 4000
    total = sum(kde.pdf(np.column_stack([grid, np.full(grid.size, c)])).mean() for c in range(3))
    assert math.isclose(total, 1.0, rel_tol=1e-3)
    far = kde.log_pdf(np.array([[1.0, 0]]))[0]
    assert far >= math.log(1 / 13 / 3) - 1e-12         # the uniform part: w / (n + w) / c


def dims_share(ratio_dims, seeds=5):
    """Share of planner B (4 active dims) among late model picks when A (1 dim) is as good."""
    space = SearchSpace([
        Categorical("planner", ["A", "B"], "A"),
        Float("x", 0, 1, 0.5, active_when={"planner": ["A", "B"]}),
        *[Float(n, 0, 1, 0.5, active_when={"planner": ["B"]}) for n in "yzw"],
    ])
    shares = []
    for seed in range(seeds):
        opt = BOHB(space, min_budget=1, max_budget=1, n_iterations=400, seed=seed, random_fraction=0.0,
                   ratio_dims=ratio_dims)
        rng = np.random.default_rng(seed)
        picks = []
        for _ in range(150):
            j = opt.ask()
            if j.model_based:
                picks.append(j.config["planner"] == "B")
            opt.tell(j.id, (j.config["x"] - 0.5) ** 2 + 0.01 * rng.standard_normal())
        shares.append(np.mean(picks[-80:]))
    return np.array(shares)


def test_density_ratio_over_active_dimensions_only_prefers_planners_with_more_parameters():
    """The cause of one lock-in: left-out dimensions make candidates with more of them win."""
    assert np.all(dims_share("active") > 0.95)          # every late pick on B, though A is as good
    share = dims_share("all")                           # scored on every dimension (the default)
    assert share.min() < 0.5 and 0.2 < share.mean() < 0.8


def test_candidates_leave_a_collapsed_category_with_the_floor():
    """All good points on one planner: HpBandSter's bandwidth keeps 99.9% of candidates on it."""
    data = np.column_stack([np.full(8, 0.3), np.full(8, 4.0)])
    rng = np.random.default_rng(0)
    rows = rng.integers(8, size=20000)
    old = KDE(data, np.array([0, 11])).sample_around(rows, rng)
    new = KDE(data, np.array([0, 11]), category_floor=True).sample_around(rows, rng)
    assert np.mean(old[:, 1] != 4) < 0.002
    # lambda = 10 / 19: a uniform redraw with that probability, 10/11 of which lands elsewhere
    assert math.isclose(np.mean(new[:, 1] != 4), 10 / 19 * 10 / 11, abs_tol=0.01)
