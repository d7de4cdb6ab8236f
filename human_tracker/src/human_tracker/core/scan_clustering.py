"""Scan clustering: a 2D laser scan -> contiguous clusters of valid beams (ROS-free).

Valid beams (finite range inside ``[range_min, range_max]``) are walked in increasing-angle order and a
new cluster starts wherever the Euclidean distance between two consecutive valid points exceeds the
gap. A scan with a negative ``angle_increment`` is reversed first, so clusters always run
counter-clockwise and the order-dependent features (curvature, angular difference) keep their sign.
For 360-degree scans (e.g. LD19) the last cluster and the first one are merged when they meet across
the +-180 degree seam. Clusters are contiguous slices of one point array, which lets the feature code
use segment reductions instead of Python loops.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from human_tracker.core.leg_params import LEG_DEFAULTS

#: Tolerance (beams) when checking ``len(ranges)`` against angle_min/max/increment: drivers disagree on
#: whether ``angle_max`` is the last beam's angle (``angle_min + (n - 1) inc``) or one increment past
#: it (``angle_min + n inc``, e.g. LD19: -pi..pi with 450 beams). Float32 rounding comes on top (see
#: :func:`beam_count_epsilon`).
BEAM_COUNT_TOLERANCE = 1
#: float32 machine epsilon (2^-23): LaserScan angles are float32.
FLOAT32_EPS = float(np.finfo(np.float32).eps)


@dataclass(frozen=True)
class ScanClusters:
    """Clusters of one scan, each a contiguous slice of ``points``.

    Attributes
    ----------
    points : np.ndarray, shape (M, 2)
        x, y in metres in the scan frame of every point that belongs to a kept cluster, cluster by
        cluster, each in counter-clockwise order.
    ranges : np.ndarray, shape (M,)
        Range of each point in metres.
    beam_indices : np.ndarray, shape (M,)
        Index of each point in the original ``ranges`` array.
    starts : np.ndarray, shape (K,)
        Index into ``points`` of each cluster's first point.
    counts : np.ndarray, shape (K,)
        Number of points of each cluster (>= the minimum cluster size).
    """

    points: np.ndarray
    ranges: np.ndarray
    beam_indices: np.ndarray
    starts: np.ndarray
    counts: np.ndarray

    @property
    def n_clusters(self) -> int:
        """Number of clusters K."""
        return int(self.counts.size)

    @property
    def cluster_ids(self) -> np.ndarray:
        """Cluster index (0..K-1) of every point, shape (M,)."""
        return np.repeat(np.arange(self.n_clusters), self.counts)

    def cluster_points(self, k: int) -> np.ndarray:
        """Points (n_k, 2) of cluster ``k`` in metres, scan frame."""
        start = int(self.starts[k])
        return self.points[start:start + int(self.counts[k])]

    def centroids(self) -> np.ndarray:
        """Mean point (K, 2) of every cluster in metres, scan frame."""
        if self.n_clusters == 0:
            return np.zeros((0, 2))
        return np.add.reduceat(self.points, self.starts, axis=0) / self.counts[:, None]

    @staticmethod
    def empty() -> "ScanClusters":
        """A scan without clusters."""
        return ScanClusters(np.zeros((0, 2)), np.zeros(0), np.zeros(0, dtype=np.int64),
                            np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64))


def beam_count_epsilon(angle_min: float, angle_max: float, angle_increment: float) -> float:
    """Float32 rounding slack of the beam count implied by a scan's angles, beams.

    ``(angle_max - angle_min) / angle_increment`` computed from float32-rounded angles is off by at
    most ``2^-24 (|angle_min| + |angle_max| + |angle_max - angle_min|) / |angle_increment|`` beams;
    this returns 16 times that (float32 arithmetic in the driver, e.g. ``angle_min + n * inc``), plus
    1e-6. For a 450-beam LD19 scan it is about 1e-3 beams, far below one beam.
    """
    span = abs(angle_max - angle_min)
    return 1e-6 + 8.0 * FLOAT32_EPS * (abs(angle_min) + abs(angle_max) + span) / abs(angle_increment)


def scan_geometry_problem(n_ranges: int, angle_min: float, angle_max: float,
                          angle_increment: float) -> Optional[str]:
    """Say what is wrong with a scan's geometry, or ``None`` when it is consistent.

    Parameters
    ----------
    n_ranges : int
        ``len(ranges)``.
    angle_min, angle_max, angle_increment : float
        Scan angles in radians (``angle_increment`` may be negative for clockwise scanners).

    Returns
    -------
    str or None
        A human-readable reason (empty scan, non-finite or zero increment, beam count inconsistent
        with the angles), or ``None``.
    """
    if n_ranges == 0:
        return "empty scan (0 ranges)"
    if not all(math.isfinite(v) for v in (angle_min, angle_max, angle_increment)):
        return (f"non-finite scan angles (angle_min={angle_min}, angle_max={angle_max}, "
                f"angle_increment={angle_increment})")
    if angle_increment == 0.0:
        return "angle_increment is 0"
    if n_ranges == 1:
        return None
    # float64 throughout; the message fields are float32, so each angle carries a relative rounding
    # error of up to 2^-24 (and drivers often compute angle_max in float32 arithmetic): allow for it.
    angle_min, angle_max, angle_increment = float(angle_min), float(angle_max), float(angle_increment)
    expected = (angle_max - angle_min) / angle_increment + 1.0
    if expected < 0 or abs(n_ranges - expected) > BEAM_COUNT_TOLERANCE + beam_count_epsilon(
            angle_min, angle_max, angle_increment):
        return (f"{n_ranges} ranges but angle_min={angle_min:.6f}, angle_max={angle_max:.6f}, "
                f"angle_increment={angle_increment:.8f} imply {expected:.1f} beams")
    return None


def covers_full_circle(n_ranges: int, angle_increment: float) -> bool:
    """True when ``n_ranges`` beams of ``angle_increment`` rad span (about) 360 degrees."""
    return n_ranges * abs(angle_increment) >= 2.0 * math.pi - 1.5 * abs(angle_increment)


def valid_beam_mask(ranges: np.ndarray, range_min: float, range_max: float) -> np.ndarray:
    """True for beams with a finite range inside ``[range_min, range_max]`` (m), shape (N,)."""
    with np.errstate(invalid="ignore"):
        return np.isfinite(ranges) & (ranges >= range_min) & (ranges <= range_max)


def cluster_scan(ranges: np.ndarray, angle_min: float, angle_increment: float, range_min: float,
                 range_max: float, gap: float = LEG_DEFAULTS.cluster_distance,
                 min_points: int = LEG_DEFAULTS.min_points_per_cluster) -> ScanClusters:
    """Cluster the valid beams of a scan by the Euclidean gap between consecutive points.

    Parameters
    ----------
    ranges : array_like, shape (N,)
        Ranges in metres; NaN, inf and values outside ``[range_min, range_max]`` are skipped.
    angle_min : float
        Angle of beam 0 in radians, scan frame (x forward, counter-clockwise positive).
    angle_increment : float
        Angle between beams in radians; may be negative. Must be non-zero and finite (check with
        :func:`scan_geometry_problem` first).
    range_min, range_max : float
        Valid range interval of the sensor in metres.
    gap : float
        A new cluster starts where two consecutive valid points are farther apart than this (m);
        default the leg detector's ``cluster_distance``.
    min_points : int
        Clusters with fewer points are dropped.

    Returns
    -------
    ScanClusters
        Possibly empty (empty or all-invalid scan).
    """
    r = np.asarray(ranges, dtype=float).ravel()
    n = r.size
    idx = np.flatnonzero(valid_beam_mask(r, range_min, range_max))
    if angle_increment < 0:
        idx = idx[::-1]
    if idx.size == 0:
        return ScanClusters.empty()
    rv = r[idx]
    ang = angle_min + idx * angle_increment
    pts = np.column_stack((rv * np.cos(ang), rv * np.sin(ang)))

    step = np.hypot(*(pts[1:] - pts[:-1]).T)
    starts = np.concatenate(([0], np.flatnonzero(step > gap) + 1))
    counts = np.diff(np.concatenate((starts, [idx.size])))

    if starts.size > 1 and covers_full_circle(n, angle_increment) \
            and np.hypot(*(pts[-1] - pts[0])) <= gap:
        # The last cluster continues into the first across the seam: rotate it to the front.
        last = int(starts[-1])
        order = np.concatenate((np.arange(last, idx.size), np.arange(last)))
        pts, rv, idx = pts[order], rv[order], idx[order]
        counts = np.concatenate(([counts[-1] + counts[0]], counts[1:-1]))
        starts = np.concatenate(([0], np.cumsum(counts)[:-1]))

    keep = counts >= min_points
    if not np.any(keep):
        return ScanClusters.empty()
    point_keep = np.repeat(keep, counts)
    counts = counts[keep]
    return ScanClusters(points=pts[point_keep], ranges=rv[point_keep], beam_indices=idx[point_keep],
                        starts=np.concatenate(([0], np.cumsum(counts)[:-1])).astype(np.int64),
                        counts=counts.astype(np.int64))
