"""Mahalanobis gate (chi-square, 2 dof) and Hungarian assignment."""
import numpy as np
from scipy.stats import chi2

import pytest
from scipy.optimize import linear_sum_assignment

from human_tracker.core.association import (assign, associate, gate_threshold, mahalanobis_squared,
                                            mahalanobis_squared_inv)


def test_gate_threshold_is_chi_square_two_dof_quantile():
    for p in (0.9, 0.95, 0.99, 0.999):
        assert abs(gate_threshold(p) - chi2.ppf(p, 2)) < 1e-9
    assert abs(gate_threshold(0.99) - 9.2103) < 1e-3


def test_mahalanobis_squared_matches_hand_computation():
    # S = diag(0.04, 0.09) + 0.01 I = diag(0.05, 0.1); y = (0.1, 0.2): 0.01/0.05 + 0.04/0.1 = 0.6
    d2 = mahalanobis_squared(np.array([[1.0, 1.0]]), np.diag([0.04, 0.09])[None],
                             np.array([[1.1, 1.2]]), np.eye(2) * 0.01)
    np.testing.assert_allclose(d2, [[0.6]])


def test_mahalanobis_squared_uses_correlation():
    S = np.array([[1.0, 0.8], [0.8, 1.0]])
    along = mahalanobis_squared(np.zeros((1, 2)), S[None], np.array([[1.0, 1.0]]), np.zeros((2, 2)))
    across = mahalanobis_squared(np.zeros((1, 2)), S[None], np.array([[1.0, -1.0]]), np.zeros((2, 2)))
    y = np.array([1.0, 1.0])
    np.testing.assert_allclose(along[0, 0], y @ np.linalg.inv(S) @ y)
    assert across[0, 0] > 5 * along[0, 0]


def test_per_detection_covariance_changes_distance():
    d2 = mahalanobis_squared(np.zeros((1, 2)), np.eye(2)[None] * 0.01, np.array([[0.3, 0.0]] * 2),
                             np.stack([np.eye(2) * 0.01, np.eye(2) * 0.08]))
    np.testing.assert_allclose(d2[0], [0.09 / 0.02, 0.09 / 0.09])


def test_detection_outside_gate_is_not_matched():
    d2 = np.array([[9.3]])
    result = associate(d2, gate_threshold(0.99))
    assert result.matches == []
    assert result.unmatched_tracks == [0] and result.unmatched_detections == [0]
    assert associate(np.array([[9.1]]), gate_threshold(0.99)).matches == [(0, 0)]


def test_hungarian_resolves_crossed_pairs_by_total_cost():
    # Greedy would give track 0 detection 0 (cost 1) and leave track 1 with cost 8;
    # the optimum is the crossed pairing (2 + 2).
    d2 = np.array([[1.0, 2.0], [2.0, 8.0]])
    result = associate(d2, 9.0)
    assert sorted(result.matches) == [(0, 1), (1, 0)]


def test_assignment_prefers_more_matches_inside_gate():
    # Track 0 could take detection 0 cheaply, but then track 1 (which only gates detection 0)
    # would be unmatched; two inside-gate matches beat one.
    d2 = np.array([[0.5, 3.0], [1.0, np.inf]])
    result = associate(d2, 9.0)
    assert sorted(result.matches) == [(0, 1), (1, 0)]


def test_more_detections_than_tracks_leaves_extras_unmatched():
    d2 = np.array([[0.2, 4.0, 50.0]])
    result = associate(d2, 9.0)
    assert result.matches == [(0, 0)]
    assert result.unmatched_detections == [1, 2]


def test_empty_inputs_give_empty_association():
    assert associate(np.zeros((0, 3)), 9.0).unmatched_detections == [0, 1, 2]
    assert associate(np.zeros((2, 0)), 9.0).unmatched_tracks == [0, 1]


def test_nan_distance_is_never_matched():
    assert associate(np.array([[np.nan]]), 9.0).matches == []


def reference_assignment(d2, threshold):
    """The plain Hungarian solution restricted to in-gate pairs (no fast path)."""
    inside = np.isfinite(d2) & (d2 <= threshold)
    cost = np.where(inside, d2, threshold * (min(d2.shape) + 1) + 1.0)
    rows, cols = linear_sum_assignment(cost)
    keep = inside[rows, cols]
    return rows[keep].tolist(), cols[keep].tolist()


@pytest.mark.parametrize("seed", range(30))
def test_assignment_with_disjoint_gates_shortcut_equals_hungarian(seed):
    rng = np.random.default_rng(seed)
    n, m = rng.integers(1, 8, size=2)
    d2 = rng.uniform(0.0, 30.0, size=(n, m))        # sparse or crowded gates, depending on seed
    d2[rng.random((n, m)) < 0.1] = np.nan
    rows, cols = assign(d2, 9.21)
    assert (rows.tolist(), cols.tolist()) == reference_assignment(d2, 9.21)


def test_shared_noise_mahalanobis_from_inverse_equals_general_form():
    rng = np.random.default_rng(2)
    A = rng.normal(size=(3, 2, 2))
    cov = A @ np.swapaxes(A, 1, 2) + 0.05 * np.eye(2)
    tracks, dets = rng.normal(size=(3, 2)), rng.normal(size=(4, 2))
    R = np.array([[0.02, 0.005], [0.005, 0.03]])
    general = mahalanobis_squared(tracks, cov, dets, np.broadcast_to(R, (4, 2, 2)))
    np.testing.assert_allclose(mahalanobis_squared(tracks, cov, dets, R), general, rtol=1e-12)
    np.testing.assert_allclose(mahalanobis_squared_inv(tracks, np.linalg.inv(cov + R), dets),
                               general, rtol=1e-12)
