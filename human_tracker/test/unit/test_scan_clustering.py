"""Scan clustering: gaps, invalid beams, negative increments, 360-degree wrap-around, bad geometry."""
import math

import numpy as np
import pytest

from human_tracker.core.scan_clustering import (cluster_scan, covers_full_circle,
                                                scan_geometry_problem)

INC = math.radians(0.5)


def scan_with_objects(n=361, angle_min=-math.pi / 2, objects=((100, 110, 2.0),)):
    """Ranges of n beams, inf everywhere except constant-range arcs [first, last) at range r."""
    ranges = np.full(n, np.inf)
    for first, last, r in objects:
        ranges[first:last] = r
    return ranges, angle_min


def test_two_objects_separated_by_more_than_the_gap_are_two_clusters():
    # Two arcs at 2 m, adjacent beams are 2 m * 0.5 deg = 1.7 cm apart; a range step of 0.5 m splits.
    ranges, amin = scan_with_objects(objects=((100, 110, 2.0), (110, 120, 2.5)))
    c = cluster_scan(ranges, amin, INC, 0.1, 10.0, gap=0.13)
    assert c.n_clusters == 2
    assert list(c.counts) == [10, 10]
    np.testing.assert_array_equal(c.beam_indices[:10], np.arange(100, 110))


def test_points_closer_than_the_gap_stay_one_cluster():
    ranges, amin = scan_with_objects(objects=((100, 110, 2.0), (110, 120, 2.1)))
    assert cluster_scan(ranges, amin, INC, 0.1, 10.0, gap=0.13).n_clusters == 1
    assert cluster_scan(ranges, amin, INC, 0.1, 10.0, gap=0.05).n_clusters == 2


def test_nan_inf_and_out_of_range_beams_are_skipped_without_splitting_an_object():
    ranges, amin = scan_with_objects(objects=((100, 112, 2.0),))
    ranges[103] = np.nan
    ranges[105] = np.inf
    ranges[107] = 0.01   # below range_min
    ranges[200:205] = 30.0   # above range_max: not an object
    c = cluster_scan(ranges, amin, INC, 0.1, 10.0)
    assert c.n_clusters == 1
    assert c.counts[0] == 9
    assert not np.isin([103, 105, 107], c.beam_indices).any()
    assert np.all(np.isfinite(c.points))


def test_clusters_smaller_than_min_points_are_dropped():
    ranges, amin = scan_with_objects(objects=((100, 102, 2.0), (150, 160, 3.0)))
    c = cluster_scan(ranges, amin, INC, 0.1, 10.0, min_points=3)
    assert c.n_clusters == 1 and c.counts[0] == 10


@pytest.mark.parametrize("ranges", [np.zeros(0), np.full(100, np.nan), np.full(100, np.inf)])
def test_empty_or_all_invalid_scan_gives_no_clusters(ranges):
    c = cluster_scan(ranges, -1.0, INC, 0.1, 10.0)
    assert c.n_clusters == 0
    assert c.points.shape == (0, 2)
    assert c.centroids().shape == (0, 2)


def test_negative_increment_gives_the_same_clusters_in_counter_clockwise_order():
    ranges, amin = scan_with_objects(objects=((100, 110, 2.0), (140, 150, 3.0)))
    forward = cluster_scan(ranges, amin, INC, 0.1, 10.0)
    # The same physical scan recorded clockwise: beam i is at angle amax - i * INC.
    amax = amin + INC * (ranges.size - 1)
    backward = cluster_scan(ranges[::-1], amax, -INC, 0.1, 10.0)
    assert backward.n_clusters == forward.n_clusters == 2
    np.testing.assert_allclose(backward.points, forward.points, atol=1e-9)
    angles = np.arctan2(backward.points[:10, 1], backward.points[:10, 0])
    assert np.all(np.diff(angles) > 0)


def test_object_across_the_seam_of_a_360_degree_scan_is_one_cluster():
    n = 720   # 0.5 deg beams over 360 deg, beam 0 at -180 deg
    ranges = np.full(n, np.inf)
    ranges[:5] = 2.0
    ranges[-5:] = 2.0
    ranges[300:310] = 3.0
    c = cluster_scan(ranges, -math.pi, INC, 0.1, 10.0, min_points=3)
    assert covers_full_circle(n, INC)
    assert c.n_clusters == 2
    seam = int(np.argmax(c.counts))
    assert c.counts[seam] == 10
    # The merged cluster is contiguous and in angle order across the seam (about -x).
    assert np.all(np.hypot(*np.diff(c.cluster_points(seam), axis=0).T) < 0.13)
    np.testing.assert_allclose(c.centroids()[seam], [-2.0, 0.0], atol=0.01)


def test_seam_fragments_below_min_points_merge_into_a_valid_cluster():
    ranges = np.full(720, np.inf)
    ranges[:2] = 2.0
    ranges[-2:] = 2.0
    c = cluster_scan(ranges, -math.pi, INC, 0.1, 10.0, min_points=3)
    assert c.n_clusters == 1 and c.counts[0] == 4


def test_a_270_degree_scan_never_merges_its_ends():
    n = 541   # 270 deg
    ranges = np.full(n, np.inf)
    ranges[:5] = 0.5
    ranges[-5:] = 0.5
    c = cluster_scan(ranges, -3 * math.pi / 4, INC, 0.01, 10.0)
    assert not covers_full_circle(n, INC)
    assert c.n_clusters == 2


def test_scan_geometry_problem_accepts_consistent_scans_and_names_the_mismatch():
    assert scan_geometry_problem(768, -2.356194, 2.350058, 0.0061359) is None
    # One beam more or less than (max - min) / inc + 1: drivers disagree on angle_max.
    assert scan_geometry_problem(769, -2.356194, 2.350058, 0.0061359) is None
    assert scan_geometry_problem(768, 2.350058, -2.356194, -0.0061359) is None
    problem = scan_geometry_problem(700, -2.356194, 2.350058, 0.0061359)
    assert problem is not None and "700 ranges" in problem and "768" in problem
    assert "empty" in scan_geometry_problem(0, -1.0, 1.0, 0.01)
    assert "0" in scan_geometry_problem(10, -1.0, 1.0, 0.0)
    assert "non-finite" in scan_geometry_problem(10, float("nan"), 1.0, 0.01)
    assert scan_geometry_problem(10, -1.0, 1.0, -0.01) is not None   # wrong sign of increment


# --- D3 (issue 12): float32 scan angles, both 360-degree conventions -------------------------------
F32 = np.float32


def f32_layout(n, angle_min, span, last_is_angle_max=True):
    """Angles of an n-beam scan as a driver publishes them (float32 message fields), as Python floats.

    ``last_is_angle_max``: angle_max = angle_min + (n - 1) inc (the last beam); otherwise
    angle_max = angle_min + n inc (one increment past it, the usual 360-degree form).
    """
    inc = span / (n - 1 if last_is_angle_max else n)
    angle_max = angle_min + (n - 1 if last_is_angle_max else n) * inc
    return n, float(F32(angle_min)), float(F32(angle_max)), float(F32(inc))


def test_ld19_layout_minus_pi_to_pi_with_450_beams_is_accepted():
    # angle_max = angle_min + n * inc: 451 implied beams in exact arithmetic, 450.99997 in float32.
    assert scan_geometry_problem(450, float(F32(-math.pi)), float(F32(math.pi)),
                                 float(F32(2 * math.pi / 450))) is None


@pytest.mark.parametrize("n", [360, 720, 1440])
@pytest.mark.parametrize("last_is_angle_max", [True, False])
def test_rplidar_layouts_0_to_2pi_are_accepted_in_both_conventions(n, last_is_angle_max):
    # The full circle split into n beams: angle_max = 2 pi (one past the last beam) or 2 pi - inc.
    inc = 2 * math.pi / n
    angle_max = 2 * math.pi - (inc if last_is_angle_max else 0.0)
    assert scan_geometry_problem(n, 0.0, float(F32(angle_max)), float(F32(inc))) is None
    # ... and clockwise (negative increment), as some RPLIDAR drivers publish it
    assert scan_geometry_problem(n, float(F32(angle_max)), 0.0, float(F32(-inc))) is None


@pytest.mark.parametrize("n", [1081, 1080, 721])
def test_hokuyo_layouts_plus_minus_135_deg_are_accepted(n):
    # UST-10LX / UTM-30LX: 1081 beams over 270 deg, angle_max = the last beam; 1080 = one short.
    assert scan_geometry_problem(*f32_layout(n, -math.radians(135), math.radians(270))) is None
    assert scan_geometry_problem(*f32_layout(n, -math.radians(135), math.radians(270), False)) is None


def test_one_beam_short_sweep_400_to_499_beams_in_float32_is_accepted():
    # The documented tolerance (one beam) at its edge: n beams, angles implying n + 1 (was: 83 of 100
    # refused by the float32 rounding).
    refused = [n for n in range(400, 500)
               for angle_min, span in ((-math.pi, 2 * math.pi), (0.0, 2 * math.pi), (-2.0, 4.0))
               if scan_geometry_problem(*f32_layout(n, angle_min, span, last_is_angle_max=False))]
    assert refused == []
    # float32 arithmetic in the driver: angle_max = angle_min + n * inc computed in float32
    for n in range(400, 500):
        inc = F32(2 * math.pi / n)
        assert scan_geometry_problem(n, float(F32(-math.pi)), float(F32(-math.pi) + F32(n) * inc),
                                     float(inc)) is None, n


def test_float32_slack_never_accepts_two_beams_off():
    for n in range(400, 500):
        for delta in (-2, 2):
            args = f32_layout(n, -math.pi, 2 * math.pi)
            assert scan_geometry_problem(n + delta, *args[1:]) is not None, (n, delta)
    # Hokuyo with a long beam array
    args = f32_layout(1081, -math.radians(135), math.radians(270))
    assert scan_geometry_problem(1083, *args[1:]) is not None
    assert scan_geometry_problem(1079, *args[1:]) is not None
