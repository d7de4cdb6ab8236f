"""Cluster features against hand-computed values for simple shapes."""
import math

import numpy as np
import pytest

from human_tracker.core import leg_features as lf
from human_tracker.core.leg_features import (SHAPE_FEATURE_NAMES, RADIUS_CAP, compute_features,
                                             leg_centres)
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan
from human_tracker.core.synthetic_scan import render_synthetic_scan

COL = {name: i for i, name in enumerate(SHAPE_FEATURE_NAMES)}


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
    assert together.shape == (4, len(SHAPE_FEATURE_NAMES))
    assert np.all(np.isfinite(together))


def test_no_clusters_give_an_empty_feature_matrix():
    assert compute_features(ScanClusters.empty()).shape == (0, len(SHAPE_FEATURE_NAMES))


def test_square_line_has_unit_obliquity_and_a_grazing_wall_a_large_one():
    y = np.linspace(-0.5, 0.5, 11)
    square = np.column_stack((np.full_like(y, 2.0), y))
    f = compute_features(clusters_of(square))[0]
    subtended = 2 * math.atan(0.5 / 2.0)
    assert f[COL["projected_width"]] == pytest.approx(2.0 * subtended)
    # Mean spacing 0.1 m over the spacing of 10 beam intervals across the subtended angle at 2 m.
    assert f[COL["spacing_obliquity"]] == pytest.approx(0.1 / (2.0 * subtended / 10))
    assert f[COL["boundary_regularity_ratio"]] == pytest.approx(0.0, abs=1e-12)
    x = np.linspace(2.0, 3.0, 11)
    grazing = np.column_stack((x, np.full_like(x, 0.3)))   # wall almost along the rays
    assert compute_features(clusters_of(grazing))[0][COL["spacing_obliquity"]] > 5.0


LD19 = dict(n_beams=450, angle_min=-math.pi, angle_increment=2 * math.pi / 450, range_max=12.0)


def single_cluster(circle, **layout):
    scan = render_synthetic_scan([circle], **layout)
    clusters = cluster_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                            scan.range_max)
    assert clusters.n_clusters == 1
    return clusters


def test_resolution_free_features_agree_between_768_beam_and_ld19_scans_of_one_leg():
    leg = (1.5, 0.2, 0.06)
    fine = compute_features(single_cluster(leg))[0]        # 0.35 deg
    coarse = compute_features(single_cluster(leg, **LD19))[0]   # 0.8 deg
    assert fine[COL["n_points"]] >= 2 * coarse[COL["n_points"]]   # density-dependent
    # projected_width spans first to last point: they differ by about one beam spacing.
    beam_gap = 1.5 * (LD19["angle_increment"] - 0.006135923)
    assert abs(fine[COL["projected_width"]] - coarse[COL["projected_width"]]) <= beam_gap + 0.005
    assert coarse[COL["spacing_obliquity"]] == pytest.approx(fine[COL["spacing_obliquity"]], rel=0.2)


def test_leg_centre_of_a_clean_arc_is_the_circle_centre_not_the_centroid():
    pts = arc_facing_laser(center=(2.0, 0.5), radius=0.06, half_angle=1.3, n=12)
    clusters = clusters_of(pts)
    np.testing.assert_allclose(leg_centres(clusters)[0], [2.0, 0.5], atol=1e-9)
    assert np.hypot(*(clusters.centroids()[0] - [2.0, 0.5])) > 0.04


def test_leg_centre_of_a_three_point_cluster_is_the_centroid_pushed_along_the_ray():
    # Too few points for a trusted fit: push by pi/4 * half the projected width (n points = n beams).
    pts = np.array([[2.0, -0.04], [1.96, 0.0], [2.0, 0.04]])
    centroid = pts.mean(axis=0)
    dist = np.hypot(*centroid)
    subtended = 2 * math.atan2(0.04, 2.0)
    radius = 0.5 * dist * subtended * 3 / 2
    expected = centroid + centroid / dist * (math.pi / 4) * radius
    np.testing.assert_allclose(leg_centres(clusters_of(pts))[0], expected, atol=1e-12)


def test_leg_centre_of_a_wall_is_pushed_at_most_by_the_largest_leg_radius():
    y = np.linspace(-0.5, 0.5, 11)
    wall = np.column_stack((np.full_like(y, 2.0), y))
    centre = leg_centres(clusters_of(wall))[0]
    np.testing.assert_allclose(centre, [2.0 + lf.CENTROID_DEPTH_FACTOR * lf.LEG_RADIUS_MAX, 0.0],
                               atol=1e-9)


@pytest.mark.parametrize("layout, noise, max_median", [({}, 0.005, 0.012), (LD19, 0.01, 0.02)],
                         ids=["768-beam", "LD19"])
def test_leg_centres_remove_the_centroid_bias_of_noisy_round_legs(layout, noise, max_median):
    rng = np.random.default_rng(4)
    centroid_err, centre_err = [], []
    for _ in range(150):
        d, bearing, r = rng.uniform(0.8, 3.0), rng.uniform(-1.5, 1.5), rng.uniform(0.05, 0.07)
        truth = np.array([d * math.cos(bearing), d * math.sin(bearing)])
        scan = render_synthetic_scan([(*truth, r)], noise_std=noise, rng=rng, **layout)
        clusters = cluster_scan(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                                scan.range_max)
        if clusters.n_clusters != 1:
            continue
        centroid_err.append(np.hypot(*(clusters.centroids()[0] - truth)))
        centre_err.append(np.hypot(*(leg_centres(clusters)[0] - truth)))
    assert len(centre_err) > 100
    # The visible arc's centroid sits ~pi/4 r (4-5.5 cm) in front of the centre.
    assert np.median(centroid_err) > 0.04
    assert np.median(centre_err) < max_median
    assert np.percentile(centre_err, 90) < 0.03


def test_no_clusters_have_no_leg_centres():
    assert leg_centres(ScanClusters.empty()).shape == (0, 2)


def test_cluster_covariances_equal_numpy_cov_per_cluster():
    rng = np.random.default_rng(8)
    sets = [rng.normal([2.0, 0.0], 0.05, (6, 2)), rng.normal([1.0, 1.0], 0.02, (3, 2))]
    cov = lf.cluster_covariances(clusters_of(*sets))
    for c, pts in zip(cov, sets):
        np.testing.assert_allclose(c, np.cov(pts, rowvar=False), atol=1e-15)
    assert lf.cluster_covariances(ScanClusters.empty()).shape == (0, 2, 2)
