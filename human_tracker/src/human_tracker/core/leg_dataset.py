"""Labelled clusters of the real leg scans: features and labels per cluster and the held-out split.

A cluster (Euclidean gap clustering with the leg detector's own ``cluster_distance`` and
``min_points_per_cluster``, :data:`LEG_DEFAULTS` unless the caller passes others) whose centroid lies
within ``match_tolerance`` of a label is a positive. Unmatched clusters of the positive bags are
left out (the labels only promise which clusters are legs, not that all legs are labelled). Every
cluster of the negative bag is a negative. The split is by scan-index blocks of each recording.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, List, Optional, Tuple

import numpy as np

from human_tracker.core.leg_bags import LabelledScan
from human_tracker.core.leg_features import FEATURE_NAMES, scan_features
from human_tracker.core.leg_params import LEG_DEFAULTS
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan


@dataclass
class ClusterDataset:
    """Features and labels of labelled clusters.

    Attributes
    ----------
    features : np.ndarray, shape (n, len(FEATURE_NAMES))
    labels : np.ndarray, shape (n,), int (1 = leg, 0 = not a leg)
    sequences : np.ndarray, shape (n,), str
        Recording of each cluster (see :class:`LabelledScan`).
    held_out : np.ndarray, shape (n,), bool
        True for clusters of the held-out block (the last scans of each recording).
    """

    features: np.ndarray
    labels: np.ndarray
    sequences: np.ndarray
    held_out: np.ndarray

    @property
    def train(self) -> Tuple[np.ndarray, np.ndarray]:
        """(features, labels) of the training split."""
        return self.features[~self.held_out], self.labels[~self.held_out]

    @property
    def test(self) -> Tuple[np.ndarray, np.ndarray]:
        """(features, labels) of the held-out split."""
        return self.features[self.held_out], self.labels[self.held_out]


def is_held_out(index: int, sequence_length: int, test_fraction: float) -> bool:
    """Whether scan ``index`` of a recording is in its held-out final block of ``test_fraction``."""
    return index >= math.ceil((1.0 - test_fraction) * sequence_length)


def label_clusters(item: LabelledScan, gap: float = LEG_DEFAULTS.cluster_distance,
                   min_points: int = LEG_DEFAULTS.min_points_per_cluster,
                   match_tolerance: float = 0.05) -> Tuple[np.ndarray, np.ndarray]:
    """Features and labels of the usable clusters of one labelled scan.

    Returns
    -------
    features : np.ndarray, shape (k, len(FEATURE_NAMES))
    labels : np.ndarray, shape (k,), int
        Negative-bag scans: all clusters, label 0. Positive-bag scans: only the clusters whose
        centroid is within ``match_tolerance`` (m) of a label, label 1.
    """
    s = item.scan
    clusters = cluster_scan(s.ranges, s.angle_min, s.angle_increment, s.range_min, s.range_max,
                            gap=gap, min_points=min_points)
    features = scan_features(clusters, s.ranges, s.range_min, s.range_max, s.angle_increment)
    labels = cluster_labels(clusters, item.labels, match_tolerance)
    usable = labels >= 0
    return features[usable], labels[usable]


#: :func:`cluster_labels` value of a positive-bag cluster that matches no label (not used).
UNLABELLED = -1


def cluster_labels(clusters: ScanClusters, labels: Optional[np.ndarray],
                   match_tolerance: float = 0.05) -> np.ndarray:
    """Label of every cluster of a scan: 1 leg, 0 not a leg, :data:`UNLABELLED` unknown.

    ``labels`` None (a negative-bag scan): every cluster is 0. Otherwise a cluster whose centroid
    lies within ``match_tolerance`` (m) of a labelled leg is 1 and the others are unknown.
    """
    k = clusters.n_clusters
    if labels is None:
        return np.zeros(k, dtype=int)
    if labels.shape[0] == 0 or k == 0:
        return np.full(k, UNLABELLED, dtype=int)
    d = np.linalg.norm(clusters.centroids()[:, None, :] - labels[None, :, :], axis=2)
    return np.where(d.min(axis=1) <= match_tolerance, 1, UNLABELLED).astype(int)


def build_dataset(items: Iterable[LabelledScan], test_fraction: float = 0.2,
                  gap: float = LEG_DEFAULTS.cluster_distance,
                  min_points: int = LEG_DEFAULTS.min_points_per_cluster,
                  match_tolerance: float = 0.05) -> ClusterDataset:
    """Label the clusters of ``items`` and mark the held-out block of every recording.

    The split is by scan-index blocks, not by random clusters: consecutive scans of a recording are
    nearly identical, so a random split would leak them between train and test.
    """
    feats: List[np.ndarray] = []
    labels: List[np.ndarray] = []
    seqs: List[str] = []
    held: List[bool] = []
    for item in items:
        f, y = label_clusters(item, gap=gap, min_points=min_points, match_tolerance=match_tolerance)
        feats.append(f)
        labels.append(y)
        seqs.extend([item.sequence] * y.size)
        held.extend([is_held_out(item.index, item.sequence_length, test_fraction)] * y.size)
    if not feats:
        return empty_dataset()
    return ClusterDataset(np.vstack(feats), np.concatenate(labels), np.array(seqs),
                          np.array(held, dtype=bool))


def empty_dataset() -> ClusterDataset:
    """A :class:`ClusterDataset` without clusters."""
    return ClusterDataset(np.zeros((0, len(FEATURE_NAMES))), np.zeros(0, dtype=int), np.zeros(0, dtype=str),
                          np.zeros(0, dtype=bool))
