import math

import numpy as np
import pytest

from hyperplan.optimizers.kde import KDE, impute, normal_reference_bandwidth


def test_normal_reference_bandwidth_by_hand():
    data = np.array([[0.1, 0], [0.3, 0], [0.5, 1], [0.7, 0]])
    bw = normal_reference_bandwidth(data, np.array([0, 3]))
    factor = 1.06 * 4 ** (-1 / 6)
    std = math.sqrt(((0.3) ** 2 + 0.1 ** 2 + 0.1 ** 2 + 0.3 ** 2) / 4)  # mean 0.4
    assert math.isclose(bw[0], factor * std)
    # categories: p = (3/4, 1/4, 0): sigma = sqrt(1 - 9/16 - 1/16) = sqrt(6)/4
    assert math.isclose(bw[1], factor * math.sqrt(6) / 4)


def test_bandwidth_bounds():
    same = np.array([[0.5, 2]] * 5)
    bw = normal_reference_bandwidth(same, np.array([0, 3]), min_bandwidth=1e-3)
    assert list(bw) == [1e-3, 1e-3]
    spread = np.array([[0.0, 0], [1.0, 1]])
    bw = normal_reference_bandwidth(spread, np.array([0, 2]))
    assert bw[1] == 0.5  # at most (c - 1) / c: the uniform kernel


def test_density_integrates_to_one_with_truncated_and_categorical_kernels():
    rng = np.random.default_rng(0)
    data = np.column_stack([rng.random(12) * 0.2, rng.integers(3, size=12)])  # near the lower bound
    kde = KDE(data, np.array([0, 3]))
    grid = (np.arange(4000) + 0.5) / 4000
    total = 0.0
    for c in range(3):
        pts = np.column_stack([grid, np.full(grid.size, c)])
        total += kde.pdf(pts).mean()  # integral over [0, 1] by the midpoint rule
    assert math.isclose(total, 1.0, rel_tol=1e-3)


def test_nan_dimensions_of_a_query_are_left_out():
    rng = np.random.default_rng(1)
    data = rng.random((20, 2))
    full = KDE(data, np.array([0, 0]))
    marginal = KDE(data[:, :1], np.array([0]), bandwidth=full.bandwidth[:1])
    x = np.array([[0.3, np.nan], [0.8, np.nan]])
    np.testing.assert_allclose(full.log_pdf(x), marginal.log_pdf(x[:, :1]), rtol=1e-12)


def test_log_pdf_does_not_underflow_far_from_the_data():
    kde = KDE(np.array([[0.0], [0.001]]), np.array([0]), min_bandwidth=1e-3, bandwidth=np.array([1e-3]))
    lp = kde.log_pdf(np.array([[1.0]]))
    assert np.isfinite(lp[0]) and lp[0] < -1e5


def test_sample_around_stays_in_range_and_keeps_categories_with_one_minus_bandwidth():
    data = np.array([[0.0, 1.0], [1.0, 1.0], [0.5, 1.0]])
    kde = KDE(data, np.array([0, 4]), bandwidth=np.array([0.2, 0.3]))
    rng = np.random.default_rng(2)
    rows = rng.integers(3, size=20000)
    out = kde.sample_around(rows, rng, bandwidth_factor=3.0)
    assert out[:, 0].min() >= 0.0 and out[:, 0].max() <= 1.0
    # kept with 0.7, else uniform over 4 (which hits 1 with 1/4): 0.7 + 0.3/4
    assert abs(np.mean(out[:, 1] == 1.0) - 0.775) < 0.01
    assert set(np.unique(out[:, 1])) <= {0.0, 1.0, 2.0, 3.0}
    # the spread of numbers is bandwidth x factor (truncated): around 0.5 mostly inside
    mid = out[rows == 2, 0]
    assert 0.2 < np.std(mid) < 0.3
    again = kde.sample_around(rows, np.random.default_rng(3), 3.0)
    assert np.array_equal(kde.sample_around(rows, np.random.default_rng(3), 3.0), again)


def test_impute_copies_sibling_values_from_one_donor():
    nan = np.nan
    data = np.array([
        [0.0, 0.2, 0.7, nan],
        [1.0, nan, nan, 0.4],
        [0.0, 0.9, 0.1, nan],
    ])
    out = impute(data, np.array([2, 0, 0, 0]), np.random.default_rng(0))
    assert np.all(np.isfinite(out))
    assert tuple(out[1, 1:3]) in {(0.2, 0.7), (0.9, 0.1)}  # both siblings from the same row
    assert out[0, 3] == 0.4 and out[2, 3] == 0.4
    np.testing.assert_array_equal(out[~np.isnan(data)], data[~np.isnan(data)])


def test_impute_fills_a_lone_nan_in_dimension_zero():
    # HpBandSter's loop `while np.any(nan_indices)` stops when index 0 is the only NaN
    data = np.array([[np.nan, 0.5], [0.3, 0.2]])
    out = impute(data, np.array([0, 0]), np.random.default_rng(0))
    assert out[0, 0] == 0.3


def test_impute_without_donor_draws_a_valid_value():
    data = np.array([[np.nan, 0.5, np.nan], [np.nan, 0.2, np.nan]])
    out = impute(data, np.array([0, 0, 5]), np.random.default_rng(0))
    assert np.all((out[:, 0] >= 0) & (out[:, 0] <= 1))
    assert set(out[:, 2]) <= {0.0, 1.0, 2.0, 3.0, 4.0}


def test_kde_rejects_incomplete_data():
    with pytest.raises(ValueError, match="impute"):
        KDE(np.array([[np.nan]]), np.array([0]))


def propose(data, loss, rng, n_good, card, rounds=30):
    order = np.argsort(loss)
    good, bad = KDE(data[order[:n_good]], card), KDE(data[order[n_good:]], card)
    picks = []
    for _ in range(rounds):
        rows = rng.integers(good.n, size=64)
        cand = good.sample_around(rows, rng, 3.0)
        cand[:, 1] = np.rint(cand[:, 1])
        picks.append(cand[np.argmin(bad.log_pdf(cand) - good.log_pdf(cand))])
    return np.array(picks)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_good_bad_ratio_proposes_near_the_optimum(seed):
    """The l_bad/l_good pick (top 15% of 200 random points) lands near the optimum."""
    rng = np.random.default_rng(seed)
    card = np.array([0, 4])
    data = np.column_stack([rng.random(200), rng.integers(4, size=200)])
    # the category dominates: the pick is category 2
    picks = propose(data, (data[:, 0] - 0.3) ** 2 + (data[:, 1] != 2), rng, 30, card)
    assert np.mean(picks[:, 1] == 2) >= 0.9
    # the number dominates: the pick is near x = 0.3
    picks = propose(data, (data[:, 0] - 0.3) ** 2 + 0.01 * (data[:, 1] != 2), rng, 30, card)
    assert abs(np.median(picks[:, 0]) - 0.3) < 0.07
