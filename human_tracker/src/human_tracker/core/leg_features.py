"""Geometric features of scan clusters for the leg classifier (ROS-free, vectorised over clusters).

The feature set follows Arras et al., "Using Boosted Features for the Detection of People in 2D
Range Data" (ICRA 2007) as used by angusleigh/leg_tracker, computed for all clusters of a scan at once
with segment reductions over :class:`~human_tracker.core.scan_clustering.ScanClusters`. Differences
from leg_tracker: the fitted circle radius is a real feature (leg_tracker writes 0), mean curvature
is signed by the turning direction (convex towards the laser is positive), means over triples are
true means, and the two background-dependent occlusion flags are left out.
"""
from __future__ import annotations

from typing import Tuple

import numpy as np

from human_tracker.core.scan_clustering import ScanClusters

#: Column order of :func:`compute_features`; stored in the ONNX model's metadata and checked on load.
FEATURE_NAMES: Tuple[str, ...] = (
    "n_points",                  # number of points
    "std",                       # m, sqrt(sum |p - mean|^2 / (n - 1))
    "mean_abs_median_dev",       # m, mean distance of the points from the (x, y) median
    "width",                     # m, first point to last point
    "linearity",                 # m^2, sum of squared distances to the best-fit line
    "circularity",               # m^2, sum of squared radial residuals to the best-fit circle
    "radius",                    # m, radius of the best-fit circle (capped at RADIUS_CAP)
    "boundary_length",           # m, polyline length through the points
    "boundary_regularity",       # m, standard deviation of the polyline segment lengths
    "mean_curvature",            # 1/m, mean signed inverse circumradius of consecutive triples
    "mean_angular_difference",   # rad, mean angle next / p / prev over inner points, in [0, 2 pi)
    "inscribed_angle_mean",      # rad, mean angle last-point / p / first-point over inner points
    "inscribed_angle_std",       # rad, its standard deviation (0 on a circular arc)
    "distance",                  # m, range of the (x, y) median from the laser
    "distance_per_point",        # m, distance / n_points
)

#: Radius reported for (almost) collinear clusters, whose best-fit circle is unbounded (m).
RADIUS_CAP = 10.0

_EPS = 1e-12


def _segment_sum(values: np.ndarray, ids: np.ndarray, k: int) -> np.ndarray:
    """Sum ``values`` (n,) per cluster id (n,) into (k,)."""
    return np.bincount(ids, weights=values, minlength=k)


def _angle_at(mid: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Counter-clockwise angle in [0, 2 pi) at ``mid`` from direction ``a - mid`` to ``b - mid`` (rad)."""
    va, vb = a - mid, b - mid
    cross = va[:, 0] * vb[:, 1] - va[:, 1] * vb[:, 0]
    dot = va[:, 0] * vb[:, 0] + va[:, 1] * vb[:, 1]
    return np.mod(np.arctan2(cross, dot), 2.0 * np.pi)


def _segment_median(values: np.ndarray, ids: np.ndarray, starts: np.ndarray,
                    counts: np.ndarray) -> np.ndarray:
    """Median of ``values`` within each contiguous cluster (cluster ids sorted ascending)."""
    ordered = values[np.lexsort((values, ids))]
    return 0.5 * (ordered[starts + (counts - 1) // 2] + ordered[starts + counts // 2])


def compute_features(clusters: ScanClusters) -> np.ndarray:
    """Feature matrix of all clusters of a scan.

    Parameters
    ----------
    clusters : ScanClusters
        Clusters in the scan frame (metres); every cluster must have at least 3 points.

    Returns
    -------
    np.ndarray, shape (K, len(FEATURE_NAMES)), float64
        One row per cluster, columns in :data:`FEATURE_NAMES` order.
    """
    k = clusters.n_clusters
    if k == 0:
        return np.zeros((0, len(FEATURE_NAMES)))
    p = clusters.points
    starts, n = clusters.starts, clusters.counts
    ends = starts + n - 1
    ids = clusters.cluster_ids
    nf = n.astype(float)

    mean = np.add.reduceat(p, starts, axis=0) / nf[:, None]
    c = p - mean[ids]
    sxx = np.add.reduceat(c[:, 0] ** 2, starts)
    syy = np.add.reduceat(c[:, 1] ** 2, starts)
    sxy = np.add.reduceat(c[:, 0] * c[:, 1], starts)
    std = np.sqrt((sxx + syy) / np.maximum(nf - 1.0, 1.0))

    median = np.column_stack((_segment_median(p[:, 0], ids, starts, n),
                              _segment_median(p[:, 1], ids, starts, n)))
    mad = np.add.reduceat(np.hypot(*(p - median[ids]).T), starts) / nf

    width = np.hypot(*(p[starts] - p[ends]).T)

    # Best-fit line: the smallest eigenvalue of the scatter matrix is the sum of squared distances.
    half_diff = 0.5 * (sxx - syy)
    linearity = np.maximum(0.5 * (sxx + syy) - np.sqrt(half_diff ** 2 + sxy ** 2), 0.0)

    # Algebraic (Kasa) circle fit in centred coordinates: |c - q|^2 = R^2 is linear in (q, e) with
    # e = R^2 - |q|^2; centring makes the normal equations block-diagonal, leaving a 2x2 solve.
    z = c[:, 0] ** 2 + c[:, 1] ** 2
    bx = 0.5 * np.add.reduceat(c[:, 0] * z, starts)
    by = 0.5 * np.add.reduceat(c[:, 1] * z, starts)
    det = sxx * syy - sxy ** 2
    degenerate = det <= 1e-9 * np.maximum((sxx + syy) ** 2, _EPS)
    safe_det = np.where(degenerate, 1.0, det)
    qx = np.where(degenerate, 0.0, (syy * bx - sxy * by) / safe_det)
    qy = np.where(degenerate, 0.0, (sxx * by - sxy * bx) / safe_det)
    e = np.add.reduceat(z, starts) / nf
    radius = np.sqrt(np.maximum(e + qx ** 2 + qy ** 2, 0.0))
    resid = radius[ids] - np.hypot(c[:, 0] - qx[ids], c[:, 1] - qy[ids])
    circularity = np.where(degenerate, linearity, np.add.reduceat(resid ** 2, starts))
    radius = np.where(degenerate, RADIUS_CAP, np.minimum(radius, RADIUS_CAP))

    # Polyline through consecutive points of the same cluster.
    seg_ok = ids[1:] == ids[:-1]
    seg_ids = ids[:-1][seg_ok]
    seg_len = np.hypot(*(p[1:] - p[:-1])[seg_ok].T)
    n_seg = np.maximum(nf - 1.0, 1.0)
    boundary_length = _segment_sum(seg_len, seg_ids, k)
    seg_mean = boundary_length / n_seg
    boundary_regularity = np.sqrt(_segment_sum((seg_len - seg_mean[seg_ids]) ** 2, seg_ids, k)
                                  / n_seg)

    # Consecutive triples (prev, mid, next).
    tri_ok = ids[2:] == ids[:-2]
    tri_ids = ids[:-2][tri_ok]
    prev, mid, nxt = p[:-2][tri_ok], p[1:-1][tri_ok], p[2:][tri_ok]
    n_tri = np.maximum(nf - 2.0, 1.0)
    turn = _angle_at(mid, nxt, prev)
    mean_angular_difference = _segment_sum(turn, tri_ids, k) / n_tri
    v1, v2 = prev - mid, nxt - mid
    cross = v1[:, 0] * v2[:, 1] - v1[:, 1] * v2[:, 0]
    sides = np.hypot(*v1.T) * np.hypot(*v2.T) * np.hypot(*(nxt - prev).T)
    # Circumradius R = abc / (4 area) and 2 area = |cross|, so 1/R = 2 cross / abc (signed).
    curvature = np.where(sides > _EPS, 2.0 * cross / np.maximum(sides, _EPS), 0.0)
    mean_curvature = _segment_sum(curvature, tri_ids, k) / n_tri

    # Inscribed angle at every inner point between the cluster's first and last points.
    pos_in_cluster = np.arange(p.shape[0]) - starts[ids]
    inner = (pos_in_cluster > 0) & (pos_in_cluster < n[ids] - 1)
    inner_ids = ids[inner]
    inscribed = _angle_at(p[inner], p[ends][inner_ids], p[starts][inner_ids])
    n_inner = np.maximum(nf - 2.0, 1.0)
    iav = _segment_sum(inscribed, inner_ids, k) / n_inner
    iav_std = np.sqrt(_segment_sum((inscribed - iav[inner_ids]) ** 2, inner_ids, k) / n_inner)

    distance = np.hypot(median[:, 0], median[:, 1])

    return np.column_stack((nf, std, mad, width, linearity, circularity, radius, boundary_length,
                            boundary_regularity, mean_curvature, mean_angular_difference, iav,
                            iav_std, distance, distance / nf))
