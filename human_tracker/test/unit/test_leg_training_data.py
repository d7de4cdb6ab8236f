"""Labelling of simulated clusters from the true leg circles (no social_sim needed: synthetic scans)."""
import numpy as np

from human_tracker.core.leg_features import FEATURE_NAMES
from human_tracker.core.sim_leg_labels import SimScan, label_sim_clusters
from human_tracker.core.synthetic_scan import render_synthetic_scan


def sim_scan(legs, radius, segments=()):
    scan = render_synthetic_scan([(x, y, r) for (x, y), r in zip(legs, radius)], segments,
                                 noise_std=0.003, rng=np.random.default_rng(2))
    legs = np.array(legs, dtype=float).reshape(-1, 2)
    return SimScan(scan, legs, np.array(radius, dtype=float), np.ones(len(legs), bool),
                   np.arange(len(legs)) // 2, "test")


def test_separate_legs_are_positives_and_wall_pieces_are_negatives():
    item = sim_scan([(2.0, 0.3), (2.0, -0.3)], [0.06, 0.06], segments=[(4.0, -3.0, 4.0, 3.0)])
    features, labels, clusters, kept = label_sim_clusters(item)
    assert kept.size == clusters.n_clusters >= 3   # the legs' shadows split the wall
    assert labels.sum() == 2
    for k, label in zip(kept, labels):
        on_wall = np.all(clusters.cluster_points(int(k))[:, 0] > 3.5)
        assert label == (0 if on_wall else 1)
    assert features.shape == (kept.size, len(FEATURE_NAMES))


def test_two_touching_legs_merged_into_one_cluster_are_left_out():
    # Surfaces 2 cm apart: one cluster half on each leg, neither a clean leg nor a non-leg.
    item = sim_scan([(2.0, 0.07), (2.0, -0.07)], [0.06, 0.06])
    _, labels, clusters, kept = label_sim_clusters(item)
    assert clusters.n_clusters == 1 and clusters.counts[0] > 12
    assert kept.size == 0 and labels.size == 0


def test_scan_without_people_has_only_negatives():
    item = sim_scan([], [], segments=[(3.0, -2.0, 3.0, 2.0), (0.5, 2.0, 3.0, 2.0)])
    _, labels, clusters, kept = label_sim_clusters(item)
    assert kept.size == clusters.n_clusters > 0 and not labels.any()
