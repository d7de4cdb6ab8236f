"""Yaw / quaternion / matrix conversions against hand values and each other."""
import math

import numpy as np
import pytest

from social_common.rotation import (quaternion_from_yaw, quaternion_from_yaw_pitch_roll, quaternion_to_matrix,
                                    yaw_from_quaternion)


@pytest.mark.parametrize("yaw", [0.0, 0.3, math.pi / 2, -2.5, math.pi])
def test_yaw_round_trips_through_the_quaternion(yaw):
    q = quaternion_from_yaw(yaw)
    assert q[:2] == (0.0, 0.0)
    assert math.isclose(math.hypot(q[2], q[3]), 1.0)
    assert math.isclose(math.cos(yaw_from_quaternion(*q) - yaw), 1.0, abs_tol=1e-12)


def test_quarter_turn_about_z_maps_x_to_y():
    np.testing.assert_allclose(quaternion_to_matrix(quaternion_from_yaw(math.pi / 2)) @ [1, 0, 0], [0, 1, 0],
                               atol=1e-12)


def test_yaw_pitch_roll_with_only_yaw_equals_the_yaw_quaternion():
    np.testing.assert_allclose(quaternion_from_yaw_pitch_roll(0.7, 0.0, 0.0), quaternion_from_yaw(0.7), atol=1e-15)


def test_yaw_pitch_roll_composes_z_then_y_then_x():
    yaw, pitch, roll = 0.4, -0.3, 0.2
    rz = quaternion_to_matrix(quaternion_from_yaw(yaw))
    c, s = math.cos(pitch), math.sin(pitch)
    ry = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    c, s = math.cos(roll), math.sin(roll)
    rx = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    np.testing.assert_allclose(quaternion_to_matrix(quaternion_from_yaw_pitch_roll(yaw, pitch, roll)), rz @ ry @ rx,
                               atol=1e-12)


def test_yaw_of_a_tilted_frame_is_the_heading_of_its_x_axis():
    q = quaternion_from_yaw_pitch_roll(1.0, 0.2, -0.1)
    x_axis = quaternion_to_matrix(q)[:, 0]
    assert yaw_from_quaternion(*q) == pytest.approx(math.atan2(x_axis[1], x_axis[0]), abs=1e-12)


def test_matrix_normalises_the_quaternion():
    np.testing.assert_allclose(quaternion_to_matrix([0.0, 0.0, 0.0, 3.0]), np.eye(3))


def test_transform_points_2d_rotates_then_translates():
    from social_common.rotation import transform_points_2d
    # A point 1 m ahead of a frame at (2, 3) facing +y is at (2, 4); one 1 m to its left at (1, 3).
    out = transform_points_2d([[1.0, 0.0], [0.0, 1.0]], 2.0, 3.0, math.pi / 2)
    np.testing.assert_allclose(out, [[2.0, 4.0], [1.0, 3.0]], atol=1e-12)
    assert transform_points_2d(np.zeros((0, 2)), 1.0, 1.0, 0.3).shape == (0, 2)
