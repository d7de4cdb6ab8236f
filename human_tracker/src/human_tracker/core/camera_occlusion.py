"""Which tracks the camera cannot see because another tracked person stands in front of them.

The false-positive correction (:mod:`human_tracker.core.track`) counts a camera miss for a LiDAR-only
track that stands inside the camera's view and is not detected. A person standing behind another one
(a group in conversation, a queue) is inside the view but hidden, and would be rejected as furniture
although the LiDAR, 360 degrees and at leg height, sees their legs between the others'. So a track
whose line of sight from the camera passes within ``radius`` of a nearer track's position (that
track's body) is *occluded*: the camera is not expected to see it and no miss is counted.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np


def occluded(origin: Sequence[float], targets: np.ndarray, others: np.ndarray, radius: float
             ) -> np.ndarray:
    """Which ``targets`` are hidden from ``origin`` by a body of ``radius`` at one of ``others``.

    Parameters
    ----------
    origin : (x, y)
        Camera position, m.
    targets : np.ndarray, shape (N, 2)
        Positions to test, m.
    others : np.ndarray, shape (M, 2)
        Positions of the tracked people that may stand in the way (``targets`` may be among them:
        a position never hides itself), m.
    radius : float
        Half width of a body, m (0: nothing is ever occluded).

    Returns
    -------
    np.ndarray of bool, shape (N,)
        True where some other body is nearer the camera than the target and its centre lies within
        ``radius`` of the sight line from the camera to the target.
    """
    targets = np.asarray(targets, dtype=float).reshape(-1, 2)
    others = np.asarray(others, dtype=float).reshape(-1, 2)
    if radius <= 0.0 or not len(targets) or not len(others):
        return np.zeros(len(targets), dtype=bool)
    o = np.asarray(origin, dtype=float)[:2]
    ray = targets - o                                          # (N, 2)
    length = np.hypot(ray[:, 0], ray[:, 1])
    unit = ray / np.maximum(length, 1e-9)[:, None]
    rel = others - o                                           # (M, 2)
    along = unit @ rel.T                                       # (N, M): distance along the sight line
    across = np.abs(unit[:, 0:1] * rel[None, :, 1] - unit[:, 1:2] * rel[None, :, 0])
    # Nearer than the target by more than a body: not the target itself, not a body behind it.
    in_front = (along > 0.0) & (along < length[:, None] - radius)
    return (in_front & (across < radius)).any(axis=1)
