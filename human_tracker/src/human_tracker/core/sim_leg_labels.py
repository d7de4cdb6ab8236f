"""Labels of the clusters of a scan whose true leg circles are known (a simulated scan).

A cluster is a leg when at least :data:`SIM_MIN_LEG_FRACTION` of its points lie on the circle of one
single leg (within ``on_leg_tolerance``), not a leg when at most :data:`SIM_MAX_LEG_FRACTION` of its
points lie on any leg, and left out otherwise (two legs merged into one cluster, a leg touching a
chair). Needs no simulator: the recordings come from tracker_tools (social_sim), the tests use
synthetic scans.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Tuple

import numpy as np

from human_tracker.core.leg_features import FEATURE_NAMES, scan_features
from human_tracker.core.leg_params import LEG_DEFAULTS
from human_tracker.core.scan import Scan
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan

#: A simulated cluster is a leg when at least this fraction of its points lie on one leg's circle.
SIM_MIN_LEG_FRACTION = 0.8
#: ... and certainly not a leg when at most this fraction of its points lie on any leg.
SIM_MAX_LEG_FRACTION = 0.2


@dataclass(frozen=True)
class SimScan:
    """One simulated scan with the true legs.

    Attributes
    ----------
    scan : Scan
        Laser frame.
    legs : np.ndarray, shape (K, 2)
        True leg centres, m, laser frame (all people, visible or not).
    leg_radius : np.ndarray, shape (K,)
        m.
    visible : np.ndarray, shape (K,), bool
        Some beam hits the leg.
    person_ids : np.ndarray, shape (K,)
        Owner of each leg.
    sequence : str
        Recording name (e.g. tracker_tools' ``SimRun.name``).
    stamp : float
        Simulation time of the scan (s); NaN when unknown.
    """

    scan: Scan
    legs: np.ndarray
    leg_radius: np.ndarray
    visible: np.ndarray
    person_ids: np.ndarray
    sequence: str
    stamp: float = float("nan")


def label_sim_clusters(item: SimScan, gap: float = LEG_DEFAULTS.cluster_distance,
                       min_points: int = LEG_DEFAULTS.min_points_per_cluster,
                       on_leg_tolerance: float = 0.03) -> Tuple[np.ndarray, np.ndarray, ScanClusters,
                                                                np.ndarray]:
    """Features and labels of the unambiguous clusters of one simulated scan.

    Parameters
    ----------
    item : SimScan
    gap, min_points : float, int
        Clustering (m, points).
    on_leg_tolerance : float
        m; a point is on a leg when its distance to the leg's circle is at most this.

    Returns
    -------
    features : np.ndarray, shape (k, len(FEATURE_NAMES))
    labels : np.ndarray, shape (k,), int
        1 = leg (>= :data:`SIM_MIN_LEG_FRACTION` of the points on one leg), 0 = not a leg
        (<= :data:`SIM_MAX_LEG_FRACTION` on legs); the ambiguous clusters in between are left out.
    clusters : ScanClusters
        All clusters of the scan.
    kept : np.ndarray, shape (k,)
        Index into ``clusters`` of each returned row.
    """
    s = item.scan
    clusters = cluster_scan(s.ranges, s.angle_min, s.angle_increment, s.range_min, s.range_max,
                            gap=gap, min_points=min_points)
    nc = clusters.n_clusters
    if nc == 0:
        return np.zeros((0, len(FEATURE_NAMES))), np.zeros(0, dtype=int), clusters, np.zeros(0, int)
    ids = clusters.cluster_ids
    counts = clusters.counts.astype(float)
    if item.legs.shape[0]:
        off = np.abs(np.linalg.norm(clusters.points[:, None, :] - item.legs[None, :, :], axis=2)
                     - item.leg_radius[None, :])
        nearest = np.argmin(off, axis=1)
        on_leg = off[np.arange(off.shape[0]), nearest] <= on_leg_tolerance
        per_leg = np.bincount(ids[on_leg] * item.legs.shape[0] + nearest[on_leg],
                              minlength=nc * item.legs.shape[0]).reshape(nc, -1)
        any_fraction = per_leg.sum(axis=1) / counts
        one_fraction = per_leg.max(axis=1) / counts
    else:
        any_fraction = one_fraction = np.zeros(nc)
    positive = one_fraction >= SIM_MIN_LEG_FRACTION
    negative = any_fraction <= SIM_MAX_LEG_FRACTION
    kept = np.flatnonzero(positive | negative)
    features = scan_features(clusters, s.ranges, s.range_min, s.range_max, s.angle_increment)[kept]
    return features, positive[kept].astype(int), clusters, kept
