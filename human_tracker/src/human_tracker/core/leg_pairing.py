"""Leg pairing: classified leg clusters -> person detections (ROS-free).

Two legs whose centres are within ``max_leg_pair_distance`` are one person at their midpoint; the
person's confidence ``1 - (1 - p1)(1 - p2)`` is higher than either leg's, because two independent
leg-shaped clusters side by side are rarer in clutter than one. Pairs are formed greedily, closest
first, so each leg belongs to at most one person. A leg without a partner (the other one occluded) is
a person of lower confidence ``p * lone_leg_confidence_scale`` whose body centre is somewhere beside
the leg, hence its extra position variance; it is reported only when its probability reaches
``lone_leg_probability_threshold``, which may be set stricter than a paired leg's: on real scans of
furnished rooms a single leg-like cluster is more often a chair or table leg than two side by side
are (the model card's "Thresholds" table shows what a stricter value costs in person recall).
A lone leg below that strict threshold (but a leg) is still reported when ``near_recent`` says it
lies near a person reported confidently a moment ago (:mod:`~human_tracker.core.recent_people`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.types import SOURCE_LIDAR, Detection


@dataclass(frozen=True)
class Leg:
    """One cluster classified as a leg.

    Attributes
    ----------
    position : np.ndarray, shape (2,)
        Estimated leg centre (axis) in metres, scan frame (see
        :func:`~human_tracker.core.leg_features.leg_centres`).
    covariance : np.ndarray, shape (2, 2)
        Sample covariance of the cluster's points (their spread) in m^2, scan frame.
    probability : float
        Classifier probability that the cluster is a leg, 0..1.
    cluster_index : int
        Index of the cluster in the scan's :class:`~human_tracker.core.scan_clustering.ScanClusters`.
    """

    position: np.ndarray
    covariance: np.ndarray
    probability: float
    cluster_index: int


def pair_legs(legs: List[Leg], params: LegDetectorParams,
              near_recent: Optional[np.ndarray] = None) -> List[Detection]:
    """Group legs into person detections (:func:`pair_legs_confident` without the confident flags)."""
    return pair_legs_confident(legs, params, near_recent)[0]


def pair_legs_confident(legs: List[Leg], params: LegDetectorParams,
                        near_recent: Optional[np.ndarray] = None
                        ) -> Tuple[List[Detection], List[bool]]:
    """Group legs into person detections.

    Parameters
    ----------
    legs : list of Leg
        Legs of one scan, scan frame.
    params : LegDetectorParams
        Uses ``max_leg_pair_distance``, ``lone_leg_confidence_scale``, ``publish_lone_legs``,
        ``lone_leg_probability_threshold``,
        ``position_std_floor`` and ``lone_leg_position_std``.
    near_recent : np.ndarray of bool, shape (len(legs),), optional
        Which legs lie near a person reported confidently a moment ago; such a lone leg is reported
        from ``leg_probability_threshold`` on instead of ``lone_leg_probability_threshold``.
        None: no leg is.

    Returns
    -------
    people : list of Detection
        Persons (z = 0) in the scan frame, ``SOURCE_LIDAR``; pairs first, closest pair first.
    confident : list of bool
        Per person: a pair, or a lone leg at or above ``lone_leg_probability_threshold`` (what may
        refresh the detector's memory of recent people); False for a lone leg reported only
        because of ``near_recent``.
    """
    n = len(legs)
    if n == 0:
        return [], []
    pos = np.array([leg.position for leg in legs], dtype=float)
    floor = params.position_std_floor ** 2 * np.eye(2)
    dist = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=2)
    ii, jj = np.triu_indices(n, k=1)
    close = dist[ii, jj] <= params.max_leg_pair_distance
    ii, jj = ii[close], jj[close]
    order = np.argsort(dist[ii, jj], kind="stable")

    used = np.zeros(n, dtype=bool)
    people: List[Detection] = []
    for i, j in zip(ii[order], jj[order]):
        if used[i] or used[j]:
            continue
        used[i] = used[j] = True
        a, b = legs[i], legs[j]
        # Midpoint of two independent centre estimates: Var = (C1 + C2) / 4.
        cov = 0.25 * (a.covariance + b.covariance) + floor
        conf = 1.0 - (1.0 - a.probability) * (1.0 - b.probability)
        mid = 0.5 * (a.position + b.position)
        people.append(Detection(np.array([mid[0], mid[1], 0.0]), cov, float(conf), SOURCE_LIDAR))
    confident = [True] * len(people)

    if params.publish_lone_legs:
        lone_var = params.lone_leg_position_std ** 2 * np.eye(2)
        for i in np.flatnonzero(~used):
            leg = legs[i]
            strong = leg.probability >= params.lone_leg_probability_threshold
            if not strong and not (near_recent is not None and bool(near_recent[i])):
                continue
            confident.append(bool(strong))
            people.append(Detection(np.array([leg.position[0], leg.position[1], 0.0]),
                                    leg.covariance + floor + lone_var,
                                    float(leg.probability * params.lone_leg_confidence_scale),
                                    SOURCE_LIDAR))
    return people, confident
