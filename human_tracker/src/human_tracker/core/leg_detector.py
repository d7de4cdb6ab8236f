"""Leg detector pipeline: scan arrays -> clusters -> features -> leg probabilities -> persons (ROS-free).

The node converts ``sensor_msgs/LaserScan`` to :class:`Scan`, calls :meth:`LegDetector.detect` and
publishes the result; the benchmark calls the stages one by one to time them.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from human_tracker.core.leg_classifier import LegClassifier
from human_tracker.core.leg_features import (FEATURE_NAMES, cluster_covariances, leg_centres,
                                             scan_features)
from human_tracker.core.leg_pairing import Leg, pair_legs_confident
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.recent_people import RecentPeople
from human_tracker.core.scan import Scan
from human_tracker.core.scan_clustering import (ScanClusters, cluster_scan, scan_geometry_problem,
                                                valid_beam_mask)
from human_tracker.core.types import Detection

_DISTANCE_COLUMN = FEATURE_NAMES.index("distance")


@dataclass(frozen=True)
class LegDetectionResult:
    """Everything the detector found in one scan.

    Attributes
    ----------
    people : list of Detection
        Person detections in the scan frame (empty when nobody or when the scan was rejected).
    legs : list of Leg
        Clusters classified as legs.
    clusters : ScanClusters
        All clusters of the scan.
    probabilities : np.ndarray, shape (K,)
        Leg probability per cluster; NaN for clusters beyond ``max_detect_distance`` (not classified).
    n_valid_beams : int
        Beams with a finite range inside [range_min, range_max].
    problem : str or None
        Why the scan was rejected as malformed (then everything else is empty), else None.
    """

    people: List[Detection] = field(default_factory=list)
    legs: List[Leg] = field(default_factory=list)
    clusters: ScanClusters = field(default_factory=ScanClusters.empty)
    probabilities: np.ndarray = field(default_factory=lambda: np.zeros(0))
    n_valid_beams: int = 0
    problem: Optional[str] = None


def count_valid_beams(scan: Scan) -> int:
    """Beams of ``scan`` with a finite range inside [range_min, range_max]."""
    return int(np.count_nonzero(valid_beam_mask(scan.ranges, scan.range_min, scan.range_max)))


class LegDetector:
    """Detect persons from their legs in 2D laser scans.

    Parameters
    ----------
    params : LegDetectorParams
        Validated parameters.
    classifier : LegClassifier
        The leg/non-leg model (anything with ``predict_proba(features) -> (K,)``).
    """

    def __init__(self, params: LegDetectorParams, classifier: LegClassifier) -> None:
        params.validate()
        self.params = params
        self.classifier = classifier
        self.recent = RecentPeople(params.lone_leg_track_memory, params.lone_leg_track_radius)

    def reset(self) -> None:
        """Forget the recent people (a new recording or sensor)."""
        self.recent.reset()

    def people(self, legs: List[Leg], stamp: Optional[float] = None) -> List[Detection]:
        """Stage 5: legs -> people (pairing), with the memory of recent confident people.

        With a finite ``stamp`` (s) a lone leg below ``lone_leg_probability_threshold`` is reported
        when it lies within ``lone_leg_track_radius`` of a person reported confidently (a pair, or a
        lone leg at that threshold) in the last ``lone_leg_track_memory`` s, and this scan's
        confident people are remembered. Without a stamp the detector is stateless (no such lone
        legs, nothing remembered).
        """
        return self.people_with(legs, self.params, self.recent, stamp)

    @staticmethod
    def people_with(legs: List[Leg], params: LegDetectorParams, recent: Optional[RecentPeople],
                    stamp: Optional[float]) -> List[Detection]:
        """:meth:`people` with other parameters and memory (evaluation, model selection); ``recent``
        None = stateless."""
        if recent is None or stamp is None:
            return pair_legs_confident(legs, params)[0]
        near = recent.near(float(stamp), np.array([leg.position for leg in legs]).reshape(-1, 2))
        people, confident = pair_legs_confident(legs, params, near)
        recent.remember(float(stamp), np.array([d.position[:2] for d, c in zip(people, confident) if c])
                        .reshape(-1, 2))
        return people

    def cluster(self, scan: Scan) -> ScanClusters:
        """Stage 1: clusters of the valid beams (scan must be well formed, see :meth:`detect`)."""
        return cluster_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                            scan.range_max, gap=self.params.cluster_distance,
                            min_points=self.params.min_points_per_cluster)

    def features(self, scan: Scan, clusters: ScanClusters) -> np.ndarray:
        """Stage 2: the classifier's input rows (shape + scene context) of ``clusters`` of ``scan``."""
        return scan_features(clusters, scan.ranges, scan.range_min, scan.range_max,
                             scan.angle_increment)

    def classify(self, features: np.ndarray) -> np.ndarray:
        """Stage 3: leg probability per feature row, NaN beyond ``max_detect_distance``."""
        probabilities = np.full(features.shape[0], np.nan)
        near = features[:, _DISTANCE_COLUMN] <= self.params.max_detect_distance
        probabilities[near] = self.classifier.predict_proba(features[near])
        return probabilities

    def legs(self, clusters: ScanClusters, probabilities: np.ndarray) -> List[Leg]:
        """Stage 4: clusters whose probability reaches the threshold, with leg centre and spread.

        The position is :func:`~human_tracker.core.leg_features.leg_centres`' estimate of the leg
        axis, not the centroid of the visible arc (which lies ~0.8 leg radii nearer the laser).
        """
        return self.legs_at(clusters, probabilities, self.params.leg_probability_threshold)

    @staticmethod
    def legs_at(clusters: ScanClusters, probabilities: np.ndarray, threshold: float) -> List[Leg]:
        """:meth:`legs` at another probability ``threshold`` (evaluation, model selection)."""
        with np.errstate(invalid="ignore"):
            chosen = np.flatnonzero(probabilities >= threshold)
        if chosen.size == 0:
            return []
        centres = leg_centres(clusters)[chosen]
        covariances = cluster_covariances(clusters)[chosen]
        return [Leg(position=centres[i], covariance=covariances[i], probability=float(probabilities[k]),
                    cluster_index=int(k)) for i, k in enumerate(chosen)]

    def detect(self, scan: Scan, stamp: Optional[float] = None) -> LegDetectionResult:
        """Run the whole pipeline on one scan.

        Parameters
        ----------
        scan : Scan
            Scan in its own frame.
        stamp : float, optional
            s, the scan's time; enables the memory of recent people (see :meth:`people`). Scans of
            one sensor in time order.

        Returns
        -------
        LegDetectionResult
            With ``problem`` set (and no detections) when the scan is empty or its beam count does
            not match its angles; an all-invalid scan is not a problem, just ``n_valid_beams == 0``.
        """
        problem = scan_geometry_problem(scan.ranges.size, scan.angle_min, scan.angle_max,
                                        scan.angle_increment)
        if problem is not None:
            return LegDetectionResult(problem=problem)
        n_valid = count_valid_beams(scan)
        clusters = self.cluster(scan)
        features = self.features(scan, clusters)
        probabilities = self.classify(features)
        legs = self.legs(clusters, probabilities)
        return LegDetectionResult(people=self.people(legs, stamp), legs=legs, clusters=clusters,
                                  probabilities=probabilities, n_valid_beams=n_valid)
