"""The leg detector judged on the real labelled recordings of ../shared (ROS-free core of
``scripts/evaluate_legs_real`` and of the classifier's model selection in ``train_leg_classifier``).

Every scan of the data set is clustered and featurised once (:func:`prepare_scans`); then any
leg-probability source (the shipped ONNX model or a refitted forest) is scored at three levels:

- per cluster (:func:`cluster_table`): labelled legs of the positive recordings against every
  cluster of the empty-room recording; unmatched clusters of the positive recordings are not used;
- per person (:func:`person_scores`): the detector's people (pairing included) on the positive
  scans, scored with :mod:`~human_tracker.core.person_recall`, plus detections per scan;
- false people (same function): people reported on the empty-room scans, per scan.

Which scans count is chosen with a mask: the held-out final block of every recording (the model
card's split), the training blocks, or one recording.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, Iterable, List, Optional, Sequence

import numpy as np

from human_tracker.core.cluster_metrics import binary_metrics
from human_tracker.core.leg_bags import LabelledScan
from human_tracker.core.leg_dataset import cluster_labels, is_held_out
from human_tracker.core.leg_detector import LegDetector
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.person_recall import people_found
from human_tracker.core.recent_people import RecentPeople
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan

#: m; a labelled person is found when a reported person is this close to its leg segment (issue 10).
PERSON_MATCH_RADIUS = 0.35


@dataclass(frozen=True)
class PreparedScan:
    """One real scan with its clusters, classifier input and cluster labels.

    Attributes
    ----------
    item : LabelledScan
        The scan, its labelled legs (None on the empty-room recording), recording and index.
    clusters : ScanClusters
    features : np.ndarray, shape (K, len(FEATURE_NAMES))
    labels : np.ndarray, shape (K,)
        1 leg, 0 not a leg, :data:`~human_tracker.core.leg_dataset.UNLABELLED` unknown.
    held_out : bool
        In the final ``test_fraction`` block of its recording.
    """

    item: LabelledScan
    clusters: ScanClusters
    features: np.ndarray
    labels: np.ndarray
    held_out: bool

    @property
    def is_negative(self) -> bool:
        """A scan of the empty-room recording (every cluster is a non-leg)."""
        return self.item.labels is None


def prepare_scans(items: Iterable[LabelledScan], detector: LegDetector, test_fraction: float = 0.2,
                  match_tolerance: float = 0.05) -> List[PreparedScan]:
    """Cluster (with the detector's parameters) and featurise every scan, and label its clusters."""
    out = []
    for item in items:
        clusters = detector.cluster(item.scan)
        features = detector.features(item.scan, clusters)
        out.append(PreparedScan(item, clusters, features,
                                cluster_labels(clusters, item.labels, match_tolerance),
                                is_held_out(item.index, item.sequence_length, test_fraction)))
    return out


def stacked(scans: Sequence[PreparedScan]):
    """(features, labels, recording, held_out) of all clusters of ``scans``, row-aligned."""
    if not scans:
        return np.zeros((0, 0)), np.zeros(0, int), np.zeros(0, str), np.zeros(0, bool)
    features = np.vstack([s.features for s in scans])
    labels = np.concatenate([s.labels for s in scans])
    groups = np.concatenate([np.full(s.labels.size, s.item.sequence, dtype=object) for s in scans])
    held = np.concatenate([np.full(s.labels.size, s.held_out) for s in scans])
    return features, labels, groups.astype(str), held


def scan_probabilities(scans: Sequence[PreparedScan], detector: LegDetector) -> List[np.ndarray]:
    """The detector's leg probability per cluster of every scan (NaN beyond its range), one
    classifier call for all scans."""
    if not scans:
        return []
    features = np.vstack([s.features for s in scans])
    flat = detector.classify(features)
    bounds = np.cumsum([0] + [s.labels.size for s in scans])
    return [flat[a:b] for a, b in zip(bounds[:-1], bounds[1:])]


def cluster_table(scans: Sequence[PreparedScan], probabilities: Sequence[np.ndarray],
                  thresholds: Sequence[float]) -> List[dict]:
    """:func:`~human_tracker.core.cluster_metrics.binary_metrics` at each threshold over the labelled
    clusters of ``scans`` (clusters the detector does not classify count as rejected)."""
    y, p = cluster_arrays(scans, probabilities)
    return [binary_metrics(y, p, t) for t in thresholds]


def cluster_arrays(scans: Sequence[PreparedScan], probabilities: Sequence[np.ndarray]):
    """(labels, probabilities) of the usable clusters of ``scans``; NaN probabilities become 0."""
    if not scans:
        return np.zeros(0, int), np.zeros(0)
    y = np.concatenate([s.labels for s in scans])
    p = np.nan_to_num(np.concatenate(list(probabilities)), nan=0.0)
    usable = y >= 0
    return y[usable], p[usable]


def scan_people(scan: PreparedScan, probabilities: np.ndarray, detector: LegDetector,
                params: Optional[LegDetectorParams] = None,
                recent: Optional[RecentPeople] = None) -> np.ndarray:
    """Positions (P, 2) of the people the detector reports on ``scan`` given its cluster
    probabilities (``params`` overrides the detector's pairing parameters; ``recent`` is the memory
    of recent confident people of this recording, updated, None = stateless)."""
    params = detector.params if params is None else params
    legs = LegDetector.legs_at(scan.clusters, probabilities, params.leg_probability_threshold)
    people = LegDetector.people_with(legs, params, recent, scan.item.stamp)
    return np.array([d.position[:2] for d in people], dtype=float).reshape(-1, 2)


def recording_memory(params: LegDetectorParams) -> RecentPeople:
    """A fresh memory of recent people with the detector's ``lone_leg_track_*`` parameters."""
    return RecentPeople(params.lone_leg_track_memory, params.lone_leg_track_radius)


@dataclass(frozen=True)
class PersonScores:
    """Person-level scores over a set of scans.

    Attributes
    ----------
    found, labelled : int
        Labelled people found / labelled (positive scans).
    positive_scans : int
    detections : int
        People reported on the positive scans.
    negative_scans : int
    false_people : int
        People reported on the empty-room scans.
    """

    found: int = 0
    labelled: int = 0
    positive_scans: int = 0
    detections: int = 0
    negative_scans: int = 0
    false_people: int = 0

    @property
    def recall(self) -> float:
        return self.found / self.labelled if self.labelled else float("nan")

    @property
    def detections_per_scan(self) -> float:
        return self.detections / self.positive_scans if self.positive_scans else float("nan")

    @property
    def false_people_per_scan(self) -> float:
        return self.false_people / self.negative_scans if self.negative_scans else float("nan")


def person_scores(scans: Sequence[PreparedScan], probabilities: Sequence[np.ndarray],
                  detector: LegDetector, params: Optional[LegDetectorParams] = None,
                  radius: float = PERSON_MATCH_RADIUS) -> PersonScores:
    """Person recall, detections per positive scan and false people per empty-room scan.

    ``scans`` in time order per recording: the detector's memory of recent people
    (``lone_leg_track_memory``) runs over each recording's scans and starts empty at every recording.
    """
    params = detector.params if params is None else params
    found = labelled = n_pos = dets = n_neg = false = 0
    recent, sequence = recording_memory(params), None
    for scan, p in zip(scans, probabilities):
        if scan.item.sequence != sequence:
            recent, sequence = recording_memory(params), scan.item.sequence
        xy = scan_people(scan, p, detector, params, recent)
        if scan.is_negative:
            n_neg += 1
            false += xy.shape[0]
            continue
        if scan.item.labels.shape[0] == 0:
            continue
        f, n = people_found(xy, scan.item.labels, radius, params.max_leg_pair_distance)
        found += f
        labelled += n
        n_pos += 1
        dets += xy.shape[0]
    return PersonScores(found, labelled, n_pos, dets, n_neg, false)


def select(scans: Sequence[PreparedScan], held_out: Optional[bool] = None,
           recordings: Optional[Iterable[str]] = None) -> List[int]:
    """Indices of the scans in the held-out blocks (True), the training blocks (False) or both
    (None), optionally only of ``recordings``."""
    wanted = None if recordings is None else set(recordings)
    return [i for i, s in enumerate(scans)
            if (held_out is None or s.held_out == held_out)
            and (wanted is None or s.item.sequence in wanted)]


def recordings(scans: Sequence[PreparedScan]) -> List[str]:
    """Distinct recordings (``bag:topic``) of ``scans``, sorted."""
    return sorted({s.item.sequence for s in scans})


def per_recording(scans: Sequence[PreparedScan], probabilities: Sequence[np.ndarray],
                  detector: LegDetector, threshold: float,
                  indices_of: Callable[[str], List[int]]) -> Dict[str, dict]:
    """Cluster recall/FPR and person scores of every recording over the scans ``indices_of(name)``."""
    out = {}
    for name in recordings(scans):
        idx = indices_of(name)
        sub = [scans[i] for i in idx]
        probs = [probabilities[i] for i in idx]
        metrics = binary_metrics(*cluster_arrays(sub, probs), threshold)
        out[name] = dict(clusters=metrics, people=person_scores(sub, probs, detector),
                         negative=bool(sub and sub[0].is_negative), scans=len(sub))
    return out
