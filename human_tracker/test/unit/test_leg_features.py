"""Cluster features against hand-computed values for simple shapes."""
import math

import numpy as np
import pytest

from human_tracker.core.leg_features import FEATURE_NAMES, RADIUS_CAP, compute_features
from human_tracker.core.scan_clustering import ScanClusters

COL = {name: i for i, name in enumerate(FEATURE_NAMES)}


def clusters_of(*point_sets):
    """ScanClusters holding the given (n_i, 2) point arrays as clusters, in order."""
    pts = np.vstack(point_sets)
    counts = np.array([len(p) for p in point_sets])
    starts = np.concatenate(([0], np.cumsum(counts)[:-1]))
    return ScanClusters(pts, np.hypot(*pts.T), np.arange(len(pts)), starts, counts)


def arc_facing_laser(center=(2.0, 0.0), radius=0.07, half_angle=1.2, n=15):
    """Points on the near side of a circle (the side a laser at the origin sees), counter-clockwise
    as seen from the laser (increasing bearing)."""
    # The near side faces the origin: angles around pi (relative to the centre), from pi + half to
    # pi - half so that the bearing from the origin increases.
    phi = np.linspace(math.pi + half_angle, math.pi - half_angle, n)
    return np.column_stack((center[0] + radius * np.cos(phi), center[1] + radius * np.sin(phi)))


def test_points_on_a_circle_give_its_radius_and_curvature():
    r = 0.07
    f = compute_features(clusters_of(arc_facing_laser(radius=r)))[0]
    assert f[COL["radius"]] == pytest.approx(r, rel=1e-6)
    assert f[COL["circularity"]] == pytest.approx(0.0, abs=1e-12)
    # Every triple of points on a circle has circumradius r; convex towards the laser is positive.
    assert f[COL["mean_curvature"]] == pytest.approx(1.0 / r, rel=1e-6)
    # Inscribed angle theorem: the same angle at every point of the arc.
    assert f[COL["inscribed_angle_std"]] == pytest.approx(0.0, abs=1e-9)
    # On the minor arc of central angle 2*h the inscribed angle is pi - h; it is measured
    # counter-clockwise from the last point's direction to the first's, i.e. as the reflex pi + h.
    assert f[COL["inscribed_angle_mean"]] == pytest.approx(math.pi + 1.2, rel=1e-6)
    assert f[COL["mean_angular_difference"]] > math.pi


def test_concave_arc_has_negative_curvature():
    # The far side of a circle around the laser (like the inside of a round wall).
    phi = np.linspace(-0.3, 0.3, 12)
    pts = np.column_stack((3.0 * np.cos(phi), 3.0 * np.sin(phi)))
    f = compute_features(clusters_of(pts))[0]
    assert f[COL["mean_curvature"]] == pytest.approx(-1.0 / 3.0, rel=1e-6)
    assert f[COL["radius"]] == pytest.approx(3.0, rel=1e-6)


def test_evenly_spaced_line_is_linear_with_capped_radius_and_regular_boundary():
    y = np.linspace(-0.5, 0.5, 11)
    pts = np.column_stack((np.full_like(y, 2.0), y))
    f = compute_features(clusters_of(pts))[0]
    assert f[COL["linearity"]] == pytest.approx(0.0, abs=1e-12)
    assert f[COL["radius"]] == RADIUS_CAP
    assert f[COL["width"]] == pytest.approx(1.0)
    assert f[COL["boundary_length"]] == pytest.approx(1.0)
    assert f[COL["boundary_regularity"]] == pytest.approx(0.0, abs=1e-12)
    assert f[COL["mean_curvature"]] == pytest.approx(0.0, abs=1e-9)
    # Straight: each turn and each inscribed angle is pi.
    assert f[COL["mean_angular_difference"]] == pytest.approx(math.pi)
    assert f[COL["inscribed_angle_mean"]] == pytest.approx(math.pi)
    assert f[COL["distance"]] == pytest.approx(2.0)


def test_three_point_cluster_matches_hand_computation():
    pts = np.array([[1.0, 0.0], [1.1, 0.1], [1.0, 0.2]])
    f = compute_features(clusters_of(pts))[0]
    mean = pts.mean(axis=0)
    assert f[COL["n_points"]] == 3
    assert f[COL["std"]] == pytest.approx(math.sqrt(np.sum((pts - mean) ** 2) / 2))
    median = np.array([1.0, 0.1])
    assert f[COL["mean_abs_median_dev"]] == pytest.approx(np.mean(np.hypot(*(pts - median).T)))
    assert f[COL["width"]] == pytest.approx(0.2)
    side = math.hypot(0.1, 0.1)
    assert f[COL["boundary_length"]] == pytest.approx(2 * side)
    # Right angle at the middle point; circumradius of a right triangle = hypotenuse / 2 = 0.1.
    assert f[COL["radius"]] == pytest.approx(0.1, rel=1e-6)
    assert abs(f[COL["mean_curvature"]]) == pytest.approx(10.0, rel=1e-6)
    assert f[COL["distance"]] == pytest.approx(math.hypot(1.0, 0.1))
    assert f[COL["distance_per_point"]] == pytest.approx(math.hypot(1.0, 0.1) / 3)
    # 2x2 scatter: the smallest eigenvalue is the squared distance to the best line.
    c = pts - mean
    assert f[COL["linearity"]] == pytest.approx(np.linalg.eigvalsh(c.T @ c)[0])


def test_vectorised_features_equal_features_of_each_cluster_alone():
    rng = np.random.default_rng(3)
    sets = [arc_facing_laser(center=(1.5, -0.4), n=9) + rng.normal(0, 0.004, (9, 2)),
            np.column_stack((np.full(20, 3.0), np.linspace(0, 1, 20))) + rng.normal(0, 0.01, (20, 2)),
            rng.normal([2.0, 1.0], 0.05, (5, 2)),
            np.array([[1.0, 0.0], [1.0, 0.0], [1.0, 0.01]])]   # duplicate points: no NaN
    together = compute_features(clusters_of(*sets))
    alone = np.vstack([compute_features(clusters_of(s)) for s in sets])
    np.testing.assert_allclose(together, alone, rtol=1e-9, atol=1e-12)
    assert together.shape == (4, len(FEATURE_NAMES))
    assert np.all(np.isfinite(together))


def test_no_clusters_give_an_empty_feature_matrix():
    assert compute_features(ScanClusters.empty()).shape == (0, len(FEATURE_NAMES))
