"""Geometric features of scan clusters for the leg classifier (ROS-free, vectorised over clusters).

The feature set follows Arras et al., "Using Boosted Features for the Detection of People in 2D
Range Data" (ICRA 2007) as used by angusleigh/leg_tracker, computed for all clusters of a scan at once
with segment reductions over :class:`~human_tracker.core.scan_clustering.ScanClusters`. Differences
from leg_tracker: the fitted circle radius is a real feature (leg_tracker writes 0), mean curvature
is signed by the turning direction (convex towards the laser is positive), means over triples are
true means, and the two background-dependent occlusion flags are left out.

Three extra features do not depend on the scanner's angular resolution, so that one model serves the
768-beam 0.35-degree lasers of the real training data and the 450-beam 0.8-degree LD19:
``projected_width`` (range times the angle the cluster subtends), ``spacing_obliquity`` (mean point
spacing over the spacing of beams hitting a surface square to the ray, i.e. 1 / cos of the incidence
angle) and ``boundary_regularity_ratio`` (segment-length standard deviation over their mean). The point
count, boundary length and regularity and ``distance_per_point`` scale with the beam density; they stay
(the Arras set) because within one scanner they tell how reliable the shape features are.

:func:`leg_centres` estimates where a leg's axis is: the cluster centroid lies on the visible arc's
side, about pi/4 of the radius nearer the laser than the centre.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from human_tracker.core.leg_context_features import CONTEXT_FEATURE_NAMES, context_features
from human_tracker.core.scan_clustering import ScanClusters

#: Column order of :func:`compute_features` (the shape of each cluster on its own).
SHAPE_FEATURE_NAMES: Tuple[str, ...] = (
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
    "projected_width",           # m, distance * angle subtended by first and last point at the laser
    "spacing_obliquity",         # 1, mean segment length / (distance * subtended angle / (n - 1))
    "boundary_regularity_ratio",  # 1, boundary_regularity / mean segment length
)

#: Column order of :func:`scan_features`, the classifier's input: the shape features, then the
#: scene-context features of :mod:`~human_tracker.core.leg_context_features`. Stored in the ONNX
#: model's metadata and checked on load.
FEATURE_NAMES: Tuple[str, ...] = SHAPE_FEATURE_NAMES + CONTEXT_FEATURE_NAMES

#: Radius reported for (almost) collinear clusters, whose best-fit circle is unbounded (m).
RADIUS_CAP = 10.0

#: Largest ``spacing_obliquity`` reported (a surface almost along the ray; also guards against a
#: zero subtended angle).
OBLIQUITY_CAP = 50.0

#: Radii (m) a human leg (or trouser leg) can have at LiDAR height; a fitted circle outside is not trusted.
LEG_RADIUS_MIN = 0.025
LEG_RADIUS_MAX = 0.12

#: Largest RMS radial residual of a trusted circle fit, as a fraction of its radius.
MAX_RELATIVE_FIT_RMS = 0.25

#: A trusted fit needs this many points (fewer noisy points make the algebraic fit unstable).
MIN_FIT_POINTS = 5

#: Mean depth of the points of a beam-sampled visible half circle behind its front, over the radius:
#: mean of sqrt(1 - u^2) for u uniform in [-1, 1].
CENTROID_DEPTH_FACTOR = math.pi / 4.0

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


@dataclass(frozen=True)
class _Moments:
    """Per-cluster sums shared by the features and the circle fit (centred coordinates)."""

    mean: np.ndarray       # (K, 2) m, centroid
    centred: np.ndarray    # (M, 2) m, point minus its cluster's centroid
    sxx: np.ndarray        # (K,) m^2
    syy: np.ndarray
    sxy: np.ndarray


def _moments(clusters: ScanClusters) -> _Moments:
    p, starts = clusters.points, clusters.starts
    mean = np.add.reduceat(p, starts, axis=0) / clusters.counts[:, None].astype(float)
    c = p - mean[clusters.cluster_ids]
    return _Moments(mean, c, np.add.reduceat(c[:, 0] ** 2, starts), np.add.reduceat(c[:, 1] ** 2, starts),
                    np.add.reduceat(c[:, 0] * c[:, 1], starts))


@dataclass(frozen=True)
class _CircleFit:
    """Algebraic circle fit per cluster; ``offset`` is the centre relative to the centroid."""

    offset: np.ndarray       # (K, 2) m
    radius: np.ndarray       # (K,) m, uncapped (meaningless where degenerate)
    sq_residual: np.ndarray  # (K,) m^2, sum of squared radial residuals
    degenerate: np.ndarray   # (K,) bool, (almost) collinear points: no finite circle


def _fit_circles(clusters: ScanClusters, m: _Moments) -> _CircleFit:
    """Kasa fit in centred coordinates: |c - q|^2 = R^2 is linear in (q, e) with e = R^2 - |q|^2;
    centring makes the normal equations block-diagonal, leaving a 2x2 solve per cluster."""
    starts, ids, c = clusters.starts, clusters.cluster_ids, m.centred
    z = c[:, 0] ** 2 + c[:, 1] ** 2
    bx = 0.5 * np.add.reduceat(c[:, 0] * z, starts)
    by = 0.5 * np.add.reduceat(c[:, 1] * z, starts)
    det = m.sxx * m.syy - m.sxy ** 2
    degenerate = det <= 1e-9 * np.maximum((m.sxx + m.syy) ** 2, _EPS)
    safe_det = np.where(degenerate, 1.0, det)
    qx = np.where(degenerate, 0.0, (m.syy * bx - m.sxy * by) / safe_det)
    qy = np.where(degenerate, 0.0, (m.sxx * by - m.sxy * bx) / safe_det)
    e = np.add.reduceat(z, starts) / clusters.counts.astype(float)
    radius = np.sqrt(np.maximum(e + qx ** 2 + qy ** 2, 0.0))
    resid = radius[ids] - np.hypot(c[:, 0] - qx[ids], c[:, 1] - qy[ids])
    return _CircleFit(np.column_stack((qx, qy)), radius, np.add.reduceat(resid ** 2, starts), degenerate)


def leg_centres(clusters: ScanClusters) -> np.ndarray:
    """Estimated leg axis of every cluster, assuming it is the visible arc of a round leg.

    The fitted circle's centre is used when the fit is trustworthy: at least
    :data:`MIN_FIT_POINTS` points, radius in [:data:`LEG_RADIUS_MIN`, :data:`LEG_RADIUS_MAX`], RMS
    residual at most :data:`MAX_RELATIVE_FIT_RMS` of the radius, and the centre beyond the centroid
    as seen from the laser (a convex arc). Otherwise the centroid is pushed away from the laser along
    its ray by :data:`CENTROID_DEPTH_FACTOR` times a radius estimated from the cluster's projected
    width (half of it, n points counted as n beam spacings, clipped to the plausible leg radii):
    the centroid of a beam-sampled half circle lies that far in front of the centre.

    Parameters
    ----------
    clusters : ScanClusters
        Clusters in the scan frame (m), at least 3 points each.

    Returns
    -------
    np.ndarray, shape (K, 2)
        m, scan frame.
    """
    if clusters.n_clusters == 0:
        return np.zeros((0, 2))
    m = _moments(clusters)
    fit = _fit_circles(clusters, m)
    dist = np.maximum(np.hypot(*m.mean.T), _EPS)
    ray = m.mean / dist[:, None]
    rms = np.sqrt(fit.sq_residual / clusters.counts)
    depth = np.sum(fit.offset * ray, axis=1)
    good = (~fit.degenerate & (clusters.counts >= MIN_FIT_POINTS)
            & (fit.radius >= LEG_RADIUS_MIN) & (fit.radius <= LEG_RADIUS_MAX)
            & (rms <= MAX_RELATIVE_FIT_RMS * fit.radius) & (depth > 0.0))
    first = clusters.points[clusters.starts]
    last = clusters.points[clusters.starts + clusters.counts - 1]
    # Each point stands for one beam, so n points span n (not n - 1) beam spacings.
    n = clusters.counts.astype(float)
    half_width = 0.5 * dist * _subtended_angle(first, last) * n / np.maximum(n - 1.0, 1.0)
    radius = np.clip(half_width, LEG_RADIUS_MIN, LEG_RADIUS_MAX)
    pushed = m.mean + ray * (CENTROID_DEPTH_FACTOR * radius)[:, None]
    return np.where(good[:, None], m.mean + fit.offset, pushed)


def cluster_covariances(clusters: ScanClusters) -> np.ndarray:
    """Sample covariance (K, 2, 2) of every cluster's points in m^2, scan frame (n - 1 normalised)."""
    if clusters.n_clusters == 0:
        return np.zeros((0, 2, 2))
    m = _moments(clusters)
    dof = np.maximum(clusters.counts - 1.0, 1.0)
    return np.stack((np.column_stack((m.sxx, m.sxy)), np.column_stack((m.sxy, m.syy))),
                    axis=1) / dof[:, None, None]


def _subtended_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Unsigned angle (rad) between the rays from the laser to points ``a`` and ``b`` (each (K, 2))."""
    cross = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    dot = a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1]
    return np.abs(np.arctan2(cross, dot))


def compute_features(clusters: ScanClusters) -> np.ndarray:
    """Shape features of all clusters of a scan (each cluster on its own; see :func:`scan_features`
    for the classifier's full input).

    Parameters
    ----------
    clusters : ScanClusters
        Clusters in the scan frame (metres); every cluster must have at least 3 points.

    Returns
    -------
    np.ndarray, shape (K, len(SHAPE_FEATURE_NAMES)), float64
        One row per cluster, columns in :data:`SHAPE_FEATURE_NAMES` order.
    """
    k = clusters.n_clusters
    if k == 0:
        return np.zeros((0, len(SHAPE_FEATURE_NAMES)))
    p = clusters.points
    starts, n = clusters.starts, clusters.counts
    ends = starts + n - 1
    ids = clusters.cluster_ids
    nf = n.astype(float)

    m = _moments(clusters)
    sxx, syy, sxy = m.sxx, m.syy, m.sxy
    std = np.sqrt((sxx + syy) / np.maximum(nf - 1.0, 1.0))

    median = np.column_stack((_segment_median(p[:, 0], ids, starts, n),
                              _segment_median(p[:, 1], ids, starts, n)))
    mad = np.add.reduceat(np.hypot(*(p - median[ids]).T), starts) / nf

    width = np.hypot(*(p[starts] - p[ends]).T)

    # Best-fit line: the smallest eigenvalue of the scatter matrix is the sum of squared distances.
    half_diff = 0.5 * (sxx - syy)
    linearity = np.maximum(0.5 * (sxx + syy) - np.sqrt(half_diff ** 2 + sxy ** 2), 0.0)

    fit = _fit_circles(clusters, m)
    circularity = np.where(fit.degenerate, linearity, fit.sq_residual)
    radius = np.where(fit.degenerate, RADIUS_CAP, np.minimum(fit.radius, RADIUS_CAP))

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

    # Resolution-free variants: what the cluster spans, and its spacing relative to the beams'.
    projected_width = distance * _subtended_angle(p[starts], p[ends])
    beam_spacing = projected_width / n_seg
    spacing_obliquity = seg_mean / np.maximum(beam_spacing, _EPS)
    spacing_obliquity = np.minimum(spacing_obliquity, OBLIQUITY_CAP)
    regularity_ratio = boundary_regularity / np.maximum(seg_mean, _EPS)

    return np.column_stack((nf, std, mad, width, linearity, circularity, radius, boundary_length,
                            boundary_regularity, mean_curvature, mean_angular_difference, iav,
                            iav_std, distance, distance / nf, projected_width, spacing_obliquity,
                            regularity_ratio))


def scan_features(clusters: ScanClusters, ranges: np.ndarray, range_min: float, range_max: float,
                  angle_increment: float) -> np.ndarray:
    """The classifier's input for all clusters of one scan: shape and scene-context features.

    Parameters
    ----------
    clusters : ScanClusters
        Clusters of the scan (clustered from the same ``ranges``).
    ranges : array_like, shape (N,)
        All ranges of the scan (m).
    range_min, range_max : float
        Valid range interval (m).
    angle_increment : float
        rad (sign = beam order).

    Returns
    -------
    np.ndarray, shape (K, len(FEATURE_NAMES)), float64
        Columns in :data:`FEATURE_NAMES` order.
    """
    if clusters.n_clusters == 0:
        return np.zeros((0, len(FEATURE_NAMES)))
    return np.hstack((compute_features(clusters),
                      context_features(clusters, ranges, range_min, range_max, angle_increment)))
