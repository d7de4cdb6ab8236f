"""Mahalanobis gate (chi-square, 2 dof) and Hungarian assignment."""
import numpy as np
from scipy.stats import chi2

from human_tracker.core.association import associate, gate_threshold, mahalanobis_squared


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
