"""ROS-free transform tree: chains, interpolation, static edges, errors, batch transformation."""
import math

import numpy as np
import pytest

from human_tracker.core.transform_buffer import (RigidTransform, TransformBuffer,
                                                 TransformLookupError, quaternion_to_matrix, slerp,
                                                 transform_batch)
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch


def yaw_q(yaw):
    return [0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)]


def test_quaternion_to_matrix_of_yaw_rotates_x_to_y():
    np.testing.assert_allclose(quaternion_to_matrix(yaw_q(math.pi / 2)) @ [1, 0, 0], [0, 1, 0],
                               atol=1e-12)


def test_slerp_halfway_is_half_the_angle():
    q = slerp(np.array(yaw_q(0.0)), np.array(yaw_q(1.0)), 0.5)
    np.testing.assert_allclose(q, yaw_q(0.5), atol=1e-12)


def test_chain_of_static_and_dynamic_edges_composes():
    buf = TransformBuffer()
    buf.set_transform("odom", "base_link", 0.0, [1.0, 0.0, 0.0], yaw_q(math.pi / 2))
    buf.set_transform("odom", "base_link", 1.0, [1.0, 0.0, 0.0], yaw_q(math.pi / 2))
    buf.set_transform("base_link", "laser", 0.0, [0.2, 0.0, 0.3], yaw_q(0.0), static=True)
    T = buf.lookup("odom", "laser", 0.5)
    # A point 1 m ahead of the laser: 1.2 m ahead of base, base faces +y at (1, 0).
    np.testing.assert_allclose(T.apply([1.0, 0.0, 0.0]), [1.0, 1.2, 0.3], atol=1e-12)
    np.testing.assert_allclose(buf.lookup("laser", "odom", 0.5).apply([1.0, 1.2, 0.3]),
                               [1.0, 0.0, 0.0], atol=1e-12)


def test_dynamic_edge_is_interpolated_in_time():
    buf = TransformBuffer()
    buf.set_transform("odom", "base_link", 2.0, [2.0, 0.0, 0.0], yaw_q(1.0))
    buf.set_transform("odom", "base_link", 0.0, [0.0, 0.0, 0.0], yaw_q(0.0))   # out of order insert
    T = buf.lookup("odom", "base_link", 0.5)
    np.testing.assert_allclose(T.translation, [0.5, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(T.rotation, quaternion_to_matrix(yaw_q(0.25)), atol=1e-12)


def test_lookup_between_sibling_frames_goes_through_common_parent():
    buf = TransformBuffer()
    buf.set_transform("base_link", "laser", 0.0, [0.2, 0.0, 0.0], yaw_q(0.0), static=True)
    buf.set_transform("base_link", "camera", 0.0, [0.1, 0.0, 0.0], yaw_q(0.0), static=True)
    np.testing.assert_allclose(buf.lookup("camera", "laser", 5.0).apply([0, 0, 0]), [0.1, 0, 0])


def test_lookup_outside_data_fails_with_reason():
    buf = TransformBuffer(max_extrapolation=0.1)
    buf.set_transform("odom", "base_link", 1.0, [0, 0, 0], yaw_q(0.0))
    buf.set_transform("odom", "base_link", 2.0, [1, 0, 0], yaw_q(0.0))
    np.testing.assert_allclose(buf.lookup("odom", "base_link", 2.05).translation, [1, 0, 0])
    with pytest.raises(TransformLookupError, match="no transform at t=2.500"):
        buf.lookup("odom", "base_link", 2.5)


def test_unknown_and_unconnected_frames_fail_with_reason():
    buf = TransformBuffer()
    buf.set_transform("odom", "base_link", 0.0, [0, 0, 0], yaw_q(0.0), static=True)
    buf.set_transform("map2", "other", 0.0, [0, 0, 0], yaw_q(0.0), static=True)
    with pytest.raises(TransformLookupError, match="'laser' does not exist"):
        buf.lookup("odom", "laser", 0.0)
    with pytest.raises(TransformLookupError, match="not connected"):
        buf.lookup("odom", "other", 0.0)


def test_non_finite_transform_is_refused():
    buf = TransformBuffer()
    with pytest.raises(ValueError, match="not finite"):
        buf.set_transform("odom", "base_link", 0.0, [np.nan, 0, 0], yaw_q(0.0))


def test_leading_slash_frame_ids_are_the_same_frame():
    buf = TransformBuffer()
    buf.set_transform("/odom", "/laser", 0.0, [1, 0, 0], yaw_q(0.0), static=True)
    np.testing.assert_allclose(buf.lookup("odom", "laser", 0.0).translation, [1, 0, 0])


def test_transform_batch_moves_positions_and_rotates_covariance():
    T = RigidTransform.from_quaternion([1.0, 2.0, 0.0], yaw_q(math.pi / 2), "odom", "laser")
    batch = DetectionBatch(stamp=3.0, frame_id="laser", source=SOURCE_LIDAR, detections=[
        Detection(position=[2.0, 0.0, 0.0], covariance=np.diag([0.04, 0.01]), confidence=0.7,
                  source=SOURCE_LIDAR)])
    out = transform_batch(batch, T, "odom")
    assert out.frame_id == "odom" and out.stamp == 3.0
    np.testing.assert_allclose(out.detections[0].position, [1.0, 4.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(out.detections[0].covariance, np.diag([0.01, 0.04]), atol=1e-12)
    assert out.detections[0].confidence == 0.7


def test_camera_covariance_over_optical_x_z_lands_on_the_ground_plane():
    # base_link <- camera_color_optical_frame: optical z forward = base x, optical x right = base -y.
    R = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    T = RigidTransform(R, np.array([0.15, 0.0, 0.5]), "base_link", "camera_color_optical_frame")
    lateral_var, depth_var = 0.01, 0.09
    batch = DetectionBatch(stamp=1.0, frame_id="camera_color_optical_frame", source=SOURCE_CAMERA, detections=[
        Detection(position=[0.0, 0.0, 3.0], covariance=np.diag([lateral_var, depth_var]), confidence=0.9,
                  source=SOURCE_CAMERA)])
    out = transform_batch(batch, T, "base_link")
    np.testing.assert_allclose(out.detections[0].position, [3.15, 0.0, 0.5], atol=1e-12)
    # Depth uncertainty is along base x, lateral along base y: none is lost to the vertical axis.
    np.testing.assert_allclose(out.detections[0].covariance, np.diag([depth_var, lateral_var]), atol=1e-12)
