"""Data association of one sensor batch with the tracks: Mahalanobis gate + Hungarian assignment.

A detection may update a track only when its squared Mahalanobis distance under the innovation
covariance ``S = H P H^T + R`` is inside the chi-square gate with 2 degrees of freedom; among the
pairs inside the gate, the assignment with the smallest total squared distance is chosen
(scipy's ``linear_sum_assignment``), so two people crossing keep their tracks. When no track and no
detection has more than one partner inside the gate (people apart from each other, the usual case)
that assignment is simply every in-gate pair, and the solver is skipped.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np
from scipy.optimize import linear_sum_assignment

from human_tracker.core.motion_model import inverse_2x2


@dataclass(frozen=True)
class Association:
    """Result of :func:`associate`.

    Attributes
    ----------
    matches : list of (int, int)
        (track index, detection index) pairs, each inside the gate.
    unmatched_tracks : list of int
    unmatched_detections : list of int
    """

    matches: List[Tuple[int, int]]
    unmatched_tracks: List[int]
    unmatched_detections: List[int]


def gate_threshold(probability: float) -> float:
    """Chi-square (2 dof) quantile: squared Mahalanobis distance that holds ``probability`` mass.

    For 2 dof the CDF is ``1 - exp(-d2 / 2)``, so the quantile is ``-2 ln(1 - p)`` exactly
    (e.g. 9.21 for p = 0.99).
    """
    if not 0.0 < probability < 1.0:
        raise ValueError(f"gate probability must be in (0, 1), got {probability}")
    return -2.0 * math.log1p(-probability)


def mahalanobis_squared(track_xy: np.ndarray, track_cov: np.ndarray, det_xy: np.ndarray,
                        det_cov: np.ndarray) -> np.ndarray:
    """Squared Mahalanobis distances between predicted track positions and detections.

    Parameters
    ----------
    track_xy : np.ndarray, shape (N, 2)
        Predicted positions (H x), m.
    track_cov : np.ndarray, shape (N, 2, 2)
        Predicted position covariances (H P H^T), m^2.
    det_xy : np.ndarray, shape (M, 2)
        Detected positions, same frame, m.
    det_cov : np.ndarray, shape (2, 2) or (M, 2, 2)
        Measurement covariance R shared by the batch or per detection, m^2.

    Returns
    -------
    np.ndarray, shape (N, M)
        ``d^2 = y^T S^-1 y`` with ``y = z - H x`` and ``S = H P H^T + R``.
    """
    det_cov = np.asarray(det_cov, dtype=float)
    if det_cov.ndim == 2:
        return mahalanobis_squared_inv(track_xy, inverse_2x2(track_cov + det_cov), det_xy)
    S = track_cov[:, None, :, :] + det_cov[None, :, :, :]           # (N, M, 2, 2)
    a, b, d = S[..., 0, 0], S[..., 0, 1], S[..., 1, 1]
    det = a * d - b * b
    dx = det_xy[None, :, 0] - track_xy[:, None, 0]
    dy = det_xy[None, :, 1] - track_xy[:, None, 1]
    return (d * dx * dx - 2.0 * b * dx * dy + a * dy * dy) / det


def mahalanobis_squared_inv(track_xy: np.ndarray, S_inv: np.ndarray, det_xy: np.ndarray
                            ) -> np.ndarray:
    """Squared Mahalanobis distances when the batch shares one ``R``: one ``S^-1`` per track.

    Parameters
    ----------
    track_xy : np.ndarray, shape (N, 2)
        Predicted positions, m.
    S_inv : np.ndarray, shape (N, 2, 2)
        Inverse innovation covariances ``(H P H^T + R)^-1``, 1/m^2.
    det_xy : np.ndarray, shape (M, 2)
        Detected positions, m.

    Returns
    -------
    np.ndarray, shape (N, M)
    """
    y = det_xy[None, :, :] - track_xy[:, None, :]                   # (N, M, 2)
    return ((y @ S_inv) * y).sum(axis=2)


def assign(d2: np.ndarray, threshold: float) -> Tuple[np.ndarray, np.ndarray]:
    """Minimum-cost one-to-one assignment inside the gate, as index arrays.

    Parameters
    ----------
    d2 : np.ndarray, shape (N, M)
        Squared Mahalanobis distances (non-finite entries are never matched).
    threshold : float
        Gate on ``d2``.

    Returns
    -------
    (rows, cols) : np.ndarray of int, each of shape (K,)
        Matched track and detection indices, sorted by track index.
    """
    n_tracks, n_dets = d2.shape
    if not (n_tracks and n_dets):
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    inside = np.isfinite(d2) & (d2 <= threshold)
    if inside.sum(axis=0).max() <= 1 and inside.sum(axis=1).max() <= 1:
        # Disjoint in-gate pairs: the optimal assignment takes all of them.
        return np.nonzero(inside)
    # Outside-gate pairs get a cost larger than any sum of inside-gate costs, so the solver never
    # trades an inside pair for them; they are dropped afterwards.
    cost = np.where(inside, d2, threshold * (min(n_tracks, n_dets) + 1) + 1.0)
    rows, cols = linear_sum_assignment(cost)
    keep = inside[rows, cols]
    return rows[keep], cols[keep]


def associate(d2: np.ndarray, threshold: float) -> Association:
    """Minimum-cost one-to-one assignment of tracks (rows) to detections (columns) inside the gate.

    Parameters
    ----------
    d2 : np.ndarray, shape (N, M)
        Squared Mahalanobis distances (non-finite entries are never matched).
    threshold : float
        Gate on ``d2`` (see :func:`gate_threshold`).
    """
    n_tracks, n_dets = d2.shape
    rows, cols = assign(d2, threshold)
    matches = list(zip(rows.tolist(), cols.tolist()))
    matched_t = {t for t, _ in matches}
    matched_d = {d for _, d in matches}
    return Association(
        matches=matches,
        unmatched_tracks=[i for i in range(n_tracks) if i not in matched_t],
        unmatched_detections=[j for j in range(n_dets) if j not in matched_d])
