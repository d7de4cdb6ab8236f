"""Vectorised closed-form 2-D ray casting against line segments and circles (the one ray caster).

Every ray is intersected with every segment and every circle in one numpy expression (no loops over
obstacles); the nearest positive hit wins, which gives occlusion for free. social_sim's LiDAR and
camera occlusion and human_tracker's synthetic test scans both cast with these functions.
"""
from __future__ import annotations

import numpy as np


def _prepare(origins: np.ndarray, directions: np.ndarray):
    directions = np.asarray(directions, dtype=float)
    origins = np.asarray(origins, dtype=float)
    return origins, directions, origins.ndim == 1


def ray_segment_distances(origins: np.ndarray, directions: np.ndarray, seg_a: np.ndarray,
                          seg_b: np.ndarray) -> np.ndarray:
    """Distance along every ray to every segment, shape (R, M); ``inf`` where the ray misses it.

    Parameters
    ----------
    origins : np.ndarray, shape (2,) or (R, 2)
        Ray origins, m (one shared origin or one per ray).
    directions : np.ndarray, shape (R, 2)
        Unit ray directions.
    seg_a, seg_b : np.ndarray, shape (M, 2)
        Segment end points, m.
    """
    origins, directions, shared = _prepare(origins, directions)
    dx, dy = directions[:, 0:1], directions[:, 1:2]
    e = seg_b - seg_a
    ex, ey = e[:, 0], e[:, 1]
    w = seg_a - origins if shared else seg_a[None, :, :] - origins[:, None, :]
    wx, wy = w[..., 0], w[..., 1]
    denom = dx * ey - dy * ex                                  # (R, M); 0 = parallel
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / denom
        t = (wx * ey - wy * ex) * inv                          # distance along the ray
        s = (wx * dy - wy * dx) * inv                          # position along the segment, 0..1
    return np.where((t > 0.0) & (s >= 0.0) & (s <= 1.0), t, np.inf)


def ray_circle_distances(origins: np.ndarray, directions: np.ndarray, circles: np.ndarray) -> np.ndarray:
    """Distance along every ray to the near side of every circle (x, y, r), shape (R, K); ``inf`` = miss.

    A ray starting inside a circle does not hit it (sensors are never inside obstacles).
    """
    origins, directions, shared = _prepare(origins, directions)
    dx, dy = directions[:, 0:1], directions[:, 1:2]
    c = circles[:, :2] - origins if shared else circles[None, :, :2] - origins[:, None, :]
    cx, cy = c[..., 0], c[..., 1]
    b = dx * cx + dy * cy                                      # projection of the centre on the ray
    disc = b * b - (cx * cx + cy * cy - circles[:, 2] ** 2)
    with np.errstate(invalid="ignore"):
        t = b - np.sqrt(disc)
    return np.where((disc >= 0.0) & (t > 0.0), t, np.inf)


def cast_rays(origins: np.ndarray, directions: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray,
              circles: np.ndarray) -> np.ndarray:
    """Distance along each ray to the nearest segment or circle (occlusion = nearest wins).

    Parameters
    ----------
    origins : np.ndarray, shape (2,) or (R, 2)
        Ray origins, m.
    directions : np.ndarray, shape (R, 2)
        Unit ray directions.
    seg_a, seg_b : np.ndarray, shape (M, 2)
        Segment end points, m.
    circles : np.ndarray, shape (K, 3)
        (x, y, radius), m.

    Returns
    -------
    np.ndarray, shape (R,)
        Hit distance in m; ``inf`` where the ray hits nothing.
    """
    best = np.full(len(directions), np.inf)
    if len(seg_a):
        best = np.minimum(best, ray_segment_distances(origins, directions, seg_a, seg_b).min(axis=1))
    if len(circles):
        best = np.minimum(best, ray_circle_distances(origins, directions, circles).min(axis=1))
    return best
