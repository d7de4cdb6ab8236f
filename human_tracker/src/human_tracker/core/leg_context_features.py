"""Scene-context features of scan clusters: what surrounds a cluster in its scan (ROS-free).

A single-segment feature set (Arras et al. 2007) cannot tell a calf from a chair leg or a table leg
at the same range: on the real leg_tracker recordings such furniture is most of the false positives.
What differs is the neighbourhood, so the classifier also gets:

- ``edge_jump_min`` / ``edge_jump_max``: range of the beam just outside each end of the cluster
  minus the range of the cluster's end point there (the smaller and the larger of the two, so the
  pair does not depend on the scan direction). A free-standing leg has the background far behind it
  on both sides (large positive jumps); a piece of wall broken by a shadow has one side in front of
  it (negative). This is Arras et al.'s occlusion information as two numbers rather than two flags.
  A neighbour beam without a return (no echo within the sensor's range) counts as free space,
  :data:`EDGE_JUMP_CAP`; the end of a limited field of view counts as 0 (unknown).
- ``nearest_cluster_distance``: distance (m) between the cluster's centroid and the nearest other
  cluster's centroid, capped at :data:`NEIGHBOUR_DISTANCE_CAP` (a person's other leg is 0.1-0.8 m
  away; a chair's legs come in fours).
- ``clusters_within_radius``: how many other clusters have their centroid within
  :data:`NEIGHBOUR_RADIUS` of this one (a chair or table gives 3 or more, a person at most 1).
- ``second_nearest_cluster_distance`` / ``third_nearest_cluster_distance``: the same distance to the
  second and third nearest other clusters (capped like the nearest): a person's second neighbour is
  usually beyond their own legs, a chair's or a table's is its next leg 0.4-0.8 m away. Added in
  issue 10 with the two counts below: leave-one-recording-out real recall at 2 % FPR 0.67 -> 0.72.
- ``clusters_within_wide_radius`` / ``clusters_within_room_radius``: other clusters within
  :data:`WIDE_NEIGHBOUR_RADIUS` and :data:`ROOM_NEIGHBOUR_RADIUS` (furniture groups and cluttered
  corners against a person standing in free space).

All four are free of the scanner's angular resolution except that coarser scanners merge more
close objects. Computed for all clusters of a scan at once.
"""
from __future__ import annotations

from typing import Tuple

import numpy as np

from human_tracker.core.scan_clustering import ScanClusters, covers_full_circle, valid_beam_mask

#: Column names of :func:`context_features`, in order.
CONTEXT_FEATURE_NAMES: Tuple[str, ...] = (
    "edge_jump_min",             # m, smaller of the two (neighbour beam range - end point range)
    "edge_jump_max",             # m, larger of the two
    "nearest_cluster_distance",  # m, centroid to the nearest other cluster's centroid (capped)
    "clusters_within_radius",    # 1, other clusters whose centroid is within NEIGHBOUR_RADIUS
    "second_nearest_cluster_distance",  # m, to the second nearest other centroid (capped)
    "third_nearest_cluster_distance",   # m, to the third nearest other centroid (capped)
    "clusters_within_wide_radius",      # 1, other centroids within WIDE_NEIGHBOUR_RADIUS
    "clusters_within_room_radius",      # 1, other centroids within ROOM_NEIGHBOUR_RADIUS
)

#: Largest |edge jump| reported (m); a neighbour beam without a return counts as this much behind.
EDGE_JUMP_CAP = 2.0
#: Largest nearest-cluster distance reported (m).
NEIGHBOUR_DISTANCE_CAP = 3.0
#: Radius (m) within which other clusters are counted (about the extent of a chair).
NEIGHBOUR_RADIUS = 0.6
#: Radii (m) of the two wider counts (a table with its chairs; a corner of the room).
WIDE_NEIGHBOUR_RADIUS = 1.2
ROOM_NEIGHBOUR_RADIUS = 2.0


def _edge_jumps(clusters: ScanClusters, ranges: np.ndarray, range_min: float, range_max: float,
                angle_increment: float) -> np.ndarray:
    """(K, 2) jumps at the first and the last point of every cluster (see the module docstring)."""
    r = np.asarray(ranges, dtype=float).ravel()
    n = r.size
    valid = valid_beam_mask(r, range_min, range_max)
    full = covers_full_circle(n, angle_increment)
    # Clusters run counter-clockwise: the beam before the first point is one step against the
    # scan's angular order, the beam after the last point one step along it.
    step = 1 if angle_increment > 0 else -1
    first = clusters.starts
    last = clusters.starts + clusters.counts - 1
    out = np.zeros((clusters.n_clusters, 2))
    for column, (edge, offset) in enumerate(((first, -step), (last, step))):
        beam = clusters.beam_indices[edge] + offset
        if full:
            beam = np.mod(beam, n)
        inside = (beam >= 0) & (beam < n)
        safe = np.clip(beam, 0, n - 1)
        has_return = inside & valid[safe]
        jump = np.where(has_return, r[safe] - clusters.ranges[edge],
                        np.where(inside, EDGE_JUMP_CAP, 0.0))
        out[:, column] = np.clip(jump, -EDGE_JUMP_CAP, EDGE_JUMP_CAP)
    return out


def context_features(clusters: ScanClusters, ranges: np.ndarray, range_min: float,
                     range_max: float, angle_increment: float) -> np.ndarray:
    """Context features of all clusters of one scan.

    Parameters
    ----------
    clusters : ScanClusters
        Clusters of the scan (from :func:`~human_tracker.core.scan_clustering.cluster_scan` on the
        same ``ranges``).
    ranges : array_like, shape (N,)
        The scan's ranges in metres (all beams, as clustered).
    range_min, range_max : float
        Valid range interval of the sensor (m).
    angle_increment : float
        rad; its sign tells the beam order (clusters run counter-clockwise).

    Returns
    -------
    np.ndarray, shape (K, len(CONTEXT_FEATURE_NAMES)), float64
    """
    k = clusters.n_clusters
    if k == 0:
        return np.zeros((0, len(CONTEXT_FEATURE_NAMES)))
    jumps = _edge_jumps(clusters, ranges, range_min, range_max, angle_increment)
    centroids = clusters.centroids()
    d = np.linalg.norm(centroids[:, None, :] - centroids[None, :, :], axis=2)
    np.fill_diagonal(d, np.inf)
    # The three nearest other clusters (inf where the scan has fewer), capped.
    nearest3 = np.sort(d, axis=1)[:, :3] if k > 1 else np.zeros((k, 0))
    nearest3 = np.hstack((nearest3, np.full((k, 3 - nearest3.shape[1]), np.inf)))
    nearest3 = np.minimum(nearest3, NEIGHBOUR_DISTANCE_CAP)
    counts = [np.count_nonzero(d <= radius, axis=1).astype(float)
              for radius in (NEIGHBOUR_RADIUS, WIDE_NEIGHBOUR_RADIUS, ROOM_NEIGHBOUR_RADIUS)]
    return np.column_stack((jumps.min(axis=1), jumps.max(axis=1), nearest3[:, 0], counts[0],
                            nearest3[:, 1], nearest3[:, 2], counts[1], counts[2]))
