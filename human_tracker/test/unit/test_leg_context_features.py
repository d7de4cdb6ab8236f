"""Scene-context features on synthetic scans with known geometry."""
import numpy as np
import pytest

from human_tracker.core.leg_context_features import (CONTEXT_FEATURE_NAMES, EDGE_JUMP_CAP,
                                                     NEIGHBOUR_DISTANCE_CAP, context_features)
from human_tracker.core.leg_features import FEATURE_NAMES, SHAPE_FEATURE_NAMES, scan_features
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan
from human_tracker.core.synthetic_scan import render_synthetic_scan

COL = {name: i for i, name in enumerate(CONTEXT_FEATURE_NAMES)}


def clustered(scan):
    return cluster_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                        scan.range_max)


def nearest_cluster(clusters, xy):
    return int(np.argmin(np.linalg.norm(clusters.centroids() - np.asarray(xy), axis=1)))


def test_free_standing_leg_has_the_wall_far_behind_it_on_both_sides():
    scan = render_synthetic_scan([(2.0, 0.0, 0.06)], [(5.0, -4.0, 5.0, 4.0)])
    clusters = clustered(scan)
    f = context_features(clusters, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    leg = nearest_cluster(clusters, (1.95, 0.0))
    # The beams beside the leg hit the wall about 3 m behind it: capped at EDGE_JUMP_CAP.
    assert f[leg, COL["edge_jump_min"]] == pytest.approx(EDGE_JUMP_CAP)
    assert f[leg, COL["edge_jump_max"]] == pytest.approx(EDGE_JUMP_CAP)
    # Each wall piece beside the leg's shadow has the leg 3 m in front at one end (capped negative
    # jump) and no return past the wall's far end (free space) at the other.
    wall = [k for k in range(clusters.n_clusters) if k != leg]
    assert len(wall) == 2
    for k in wall:
        assert f[k, COL["edge_jump_min"]] == pytest.approx(-EDGE_JUMP_CAP)
        assert f[k, COL["edge_jump_max"]] == pytest.approx(EDGE_JUMP_CAP)


def test_neighbour_features_count_a_chairs_legs_but_not_a_lone_post():
    chair = [(2.0 + dx, dy, 0.025) for dx in (0.0, 0.4) for dy in (-0.2, 0.2)]
    post = (2.0, 3.0, 0.05)
    scan = render_synthetic_scan(chair + [post])
    clusters = clustered(scan)
    f = context_features(clusters, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    front = nearest_cluster(clusters, (1.99, 0.2))
    lone = nearest_cluster(clusters, (1.95, 3.0))
    assert f[front, COL["clusters_within_radius"]] >= 2
    assert f[front, COL["nearest_cluster_distance"]] == pytest.approx(0.4, abs=0.05)
    assert f[lone, COL["clusters_within_radius"]] == 0
    assert f[lone, COL["nearest_cluster_distance"]] > 2.5


def test_context_does_not_depend_on_the_scan_direction():
    scan = render_synthetic_scan([(2.0, 0.3, 0.06), (2.0, -0.3, 0.06)], [(4.0, -3.0, 4.0, 3.0)])
    fwd = clustered(scan)
    f1 = context_features(fwd, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    rev_ranges = scan.ranges[::-1]
    angle_min = scan.angle_min + scan.angle_increment * (scan.ranges.size - 1)
    rev = cluster_scan(rev_ranges, angle_min, -scan.angle_increment, scan.range_min, scan.range_max)
    f2 = context_features(rev, rev_ranges, scan.range_min, scan.range_max, -scan.angle_increment)
    np.testing.assert_allclose(f1, f2, atol=1e-9)


def test_single_cluster_and_empty_scan():
    scan = render_synthetic_scan([(2.0, 0.0, 0.06)])
    clusters = clustered(scan)
    f = context_features(clusters, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    assert f.shape == (1, len(CONTEXT_FEATURE_NAMES))
    assert f[0, COL["nearest_cluster_distance"]] == NEIGHBOUR_DISTANCE_CAP
    assert context_features(ScanClusters.empty(), scan.ranges, 0.03, 11.0, 0.006).shape == \
        (0, len(CONTEXT_FEATURE_NAMES))


def test_scan_features_are_shape_then_context_columns():
    scan = render_synthetic_scan([(2.0, 0.3, 0.06), (2.0, -0.3, 0.06)], [(4.0, -3.0, 4.0, 3.0)])
    clusters = clustered(scan)
    full = scan_features(clusters, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    assert full.shape == (clusters.n_clusters, len(FEATURE_NAMES))
    assert FEATURE_NAMES == SHAPE_FEATURE_NAMES + CONTEXT_FEATURE_NAMES


def test_wider_neighbourhood_of_a_chair_against_a_person_in_free_space():
    chair = [(2.0 + dx, dy, 0.025) for dx in (0.0, 0.45) for dy in (-0.22, 0.22)]
    person = [(2.0, 3.0, 0.06), (2.1, 3.3, 0.06)]
    scan = render_synthetic_scan(chair + person)
    clusters = clustered(scan)
    f = context_features(clusters, scan.ranges, scan.range_min, scan.range_max, scan.angle_increment)
    front = nearest_cluster(clusters, (1.99, 0.22))
    leg = nearest_cluster(clusters, (1.95, 3.0))
    # The chair's front leg: its other legs are the 2nd and 3rd neighbours, all within 1.2 m.
    assert f[front, COL["second_nearest_cluster_distance"]] < 0.6
    assert f[front, COL["third_nearest_cluster_distance"]] < 0.7
    assert f[front, COL["clusters_within_wide_radius"]] >= 2
    # The person's leg: one neighbour (the other leg), the chair farther than 2 m.
    assert f[leg, COL["nearest_cluster_distance"]] < 0.4
    assert f[leg, COL["second_nearest_cluster_distance"]] > 2.0
    assert f[leg, COL["clusters_within_wide_radius"]] == 1
    assert f[leg, COL["clusters_within_room_radius"]] == 1
    # Capped where there are fewer clusters than neighbours asked for.
    single = clustered(render_synthetic_scan([(2.0, 0.0, 0.06)]))
    g = context_features(single, render_synthetic_scan([(2.0, 0.0, 0.06)]).ranges, 0.03, 11.0, 0.006)
    assert g[0, COL["third_nearest_cluster_distance"]] == NEIGHBOUR_DISTANCE_CAP
