"""Vectorised 2-D geometry primitives shared by the world, robot, pedestrian and sensor models.

All functions take plain numpy arrays in metres; shapes are given per argument. Nothing here keeps state.
"""
from __future__ import annotations

import math

import numpy as np


def closest_points_on_segments(points: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray) -> np.ndarray:
    """Closest point on every segment to every point.

    Parameters
    ----------
    points : np.ndarray, shape (N, 2)
        Query points, m.
    seg_a, seg_b : np.ndarray, shape (M, 2)
        Segment end points, m.

    Returns
    -------
    np.ndarray, shape (N, M, 2)
        Closest points, m.
    """
    e = seg_b - seg_a                                        # (M, 2)
    ee = np.einsum("ij,ij->i", e, e)                         # (M,)
    ee = np.where(ee > 0.0, ee, 1.0)                         # degenerate segment -> its end point
    rel = points[:, None, :] - seg_a[None, :, :]             # (N, M, 2)
    s = np.clip(np.einsum("nmk,mk->nm", rel, e) / ee, 0.0, 1.0)
    return seg_a[None, :, :] + s[..., None] * e[None, :, :]


def point_segment_distances(points: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray) -> np.ndarray:
    """Euclidean distance (m) from every point (N, 2) to every segment (M, 2)-(M, 2); shape (N, M)."""
    if len(seg_a) == 0:
        return np.full((len(points), 0), np.inf)
    closest = closest_points_on_segments(points, seg_a, seg_b)
    return np.linalg.norm(points[:, None, :] - closest, axis=2)


def segments_intersect(p0: np.ndarray, p1: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray) -> np.ndarray:
    """Whether motion segments p0->p1 (N, 2) properly cross segments a->b (M, 2); bool (N, M).

    Touching at an end point counts as crossing (closed intervals), so a path through a polygon
    vertex is caught.
    """
    d = p1 - p0                                              # (N, 2)
    e = seg_b - seg_a                                        # (M, 2)
    denom = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]
    w = seg_a[None, :, :] - p0[:, None, :]                   # (N, M, 2)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * e[None, :, 1] - w[..., 1] * e[None, :, 0]) / denom
        s = (w[..., 0] * d[:, None, 1] - w[..., 1] * d[:, None, 0]) / denom
    return (denom != 0.0) & (t >= 0.0) & (t <= 1.0) & (s >= 0.0) & (s <= 1.0)


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd rule containment of points (N, 2) in a simple polygon (K, 2); bool (N,)."""
    x, y = points[:, 0:1], points[:, 1:2]
    xa, ya = polygon[:, 0], polygon[:, 1]
    xb, yb = np.roll(xa, -1), np.roll(ya, -1)
    crosses = (ya > y) != (yb > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = xa + (y - ya) * (xb - xa) / (yb - ya)
    return np.count_nonzero(crosses & (x < x_cross), axis=1) % 2 == 1


def polygon_edges(polygon: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """End points (K, 2), (K, 2) of the closed polygon's edges."""
    return polygon, np.roll(polygon, -1, axis=0)


def rotation(yaw: float) -> np.ndarray:
    """2x2 rotation matrix for ``yaw`` (rad, counter-clockwise)."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


def transform_points(points: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Map points (N, 2) from a frame at pose (x, y, yaw) into its parent frame."""
    return points @ rotation(yaw).T + np.array([x, y])


def inverse_transform_points(points: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Map points (N, 2) from the parent frame into the frame at pose (x, y, yaw)."""
    return (points - np.array([x, y])) @ rotation(yaw)


def compose(pose_a: tuple[float, float, float], pose_b: tuple[float, float, float]) -> tuple[float, float, float]:
    """Pose ``a * b``: ``b`` (x, y, yaw) given in frame ``a``, expressed in ``a``'s parent."""
    ax, ay, ayaw = pose_a
    bx, by, byaw = pose_b
    c, s = math.cos(ayaw), math.sin(ayaw)
    return ax + c * bx - s * by, ay + s * bx + c * by, wrap_angle(ayaw + byaw)


def wrap_angle(angle: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
