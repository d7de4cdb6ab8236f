"""The shared ray caster against analytic cases: walls, circles, occlusion, rays behind the origin."""
import math

import numpy as np
import pytest

from social_common.raycast import cast_rays

NO_SEGS = (np.zeros((0, 2)), np.zeros((0, 2)))
NO_CIRCLES = np.zeros((0, 3))


def unit(angle):
    return np.array([[math.cos(angle), math.sin(angle)]])


def test_beam_perpendicular_to_wall_reads_wall_distance():
    seg_a, seg_b = np.array([[3.0, -5.0]]), np.array([[3.0, 5.0]])
    assert cast_rays(np.zeros(2), unit(0.0), seg_a, seg_b, NO_CIRCLES)[0] == pytest.approx(3.0)


def test_oblique_beam_reads_wall_distance_over_cosine():
    seg_a, seg_b = np.array([[3.0, -5.0]]), np.array([[3.0, 5.0]])
    angle = math.radians(40.0)
    assert cast_rays(np.zeros(2), unit(angle), seg_a, seg_b, NO_CIRCLES)[0] == pytest.approx(3.0 / math.cos(angle))


def test_beam_parallel_to_or_past_the_end_of_a_wall_misses_it():
    seg_a, seg_b = np.array([[3.0, -1.0]]), np.array([[3.0, 1.0]])
    dirs = np.vstack([unit(math.radians(60.0)), unit(math.pi / 2), unit(math.pi)])
    assert np.all(np.isinf(cast_rays(np.zeros(2), dirs, seg_a, seg_b, NO_CIRCLES)))


def test_circle_at_an_angle_reads_centre_distance_minus_radius():
    angle, dist, radius = math.radians(-35.0), 4.0, 0.06
    circles = np.array([[dist * math.cos(angle), dist * math.sin(angle), radius]])
    assert cast_rays(np.zeros(2), unit(angle), *NO_SEGS, circles)[0] == pytest.approx(dist - radius)


def test_beam_offset_from_circle_centre_hits_its_chord():
    # Centre at (2, 0.03), r = 0.05: the x-axis beam enters at x = 2 - sqrt(r^2 - 0.03^2) = 1.96.
    circles = np.array([[2.0, 0.03, 0.05]])
    assert cast_rays(np.zeros(2), unit(0.0), *NO_SEGS, circles)[0] == pytest.approx(1.96)


def test_nearer_obstacle_occludes_farther_one():
    seg_a, seg_b = np.array([[5.0, -5.0]]), np.array([[5.0, 5.0]])
    circles = np.array([[2.0, 0.0, 0.1]])
    assert cast_rays(np.zeros(2), unit(0.0), seg_a, seg_b, circles)[0] == pytest.approx(1.9)
    # Wall in front of the circle hides the circle.
    near_a, near_b = np.array([[1.0, -5.0]]), np.array([[1.0, 5.0]])
    assert cast_rays(np.zeros(2), unit(0.0), near_a, near_b, circles)[0] == pytest.approx(1.0)


def test_obstacles_behind_the_sensor_are_not_hit():
    circles = np.array([[-2.0, 0.0, 0.1]])
    assert math.isinf(cast_rays(np.zeros(2), unit(0.0), *NO_SEGS, circles)[0])
