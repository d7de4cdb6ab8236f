"""Yaw / quaternion / rotation-matrix conversions (quaternions as (x, y, z, w), angles in rad).

The one place the Python packages convert between a planar heading and a quaternion, or a
quaternion and a rotation matrix; ROS glue copies the tuple into a ``geometry_msgs/Quaternion``.
"""
from __future__ import annotations

import math
from typing import Tuple

import numpy as np

Quaternion = Tuple[float, float, float, float]


def quaternion_from_yaw(yaw: float) -> Quaternion:
    """(x, y, z, w) of a rotation about z by ``yaw`` (rad)."""
    return 0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """Yaw (rad, in (-pi, pi]) of the quaternion (x, y, z, w): the heading of its x axis in the plane."""
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def transform_points_2d(xy, x: float, y: float, yaw: float) -> np.ndarray:
    """Planar points (N, 2) given in a frame at (x, y, yaw) in the parent frame, expressed in the parent
    (rotate by yaw, then translate); (0, 2) for no points."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.stack([x + c * xy[:, 0] - s * xy[:, 1], y + s * xy[:, 0] + c * xy[:, 1]], axis=1)


def quaternion_from_yaw_pitch_roll(yaw: float, pitch: float, roll: float) -> Quaternion:
    """(x, y, z, w) of the intrinsic z-y'-x'' rotation (yaw about z, then pitch, then roll), rad."""
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def quaternion_to_matrix(q) -> np.ndarray:
    """Rotation matrix (3, 3) of the quaternion ``q = (x, y, z, w)`` (normalised here)."""
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
