"""2-D LiDAR emulation: every beam cast against the segments and circles of the world at once
(:func:`social_common.raycast.cast_rays`: nearest positive hit wins, occlusion for free).

Range readings follow REP-117:
``+inf`` = no return within ``range_max``, ``-inf`` = closer than ``range_min``, ``NaN`` = dropout
(configurable to ``+inf``). The scan is a snapshot at its stamp (the rotation during one revolution is
not modelled; at 10 Hz and 1 m/s this skews the far side of the scan by at most 0.1 m).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from social_common.params import require
from social_common.raycast import cast_rays


@dataclass(frozen=True)
class LidarParams:
    """LiDAR model; defaults are an LDROBOT LD19 (360 deg, 450 beams = 0.8 deg, 10 Hz, 0.02-12 m).

    For the 768-beam 270 deg scanners of public datasets use ``fov=4.712389, num_beams=768``.
    """

    fov: float = 2.0 * math.pi            # rad, angular span of the scan, centred on the laser x axis
    num_beams: int = 450                  # beams per scan; angle_increment = fov / num_beams
    range_min: float = 0.02               # m, closer returns read -inf
    range_max: float = 12.0               # m, no return beyond it reads +inf
    rate_hz: float = 10.0                 # scans per simulated second
    noise_sigma: float = 0.01             # m, Gaussian range noise (1 sigma)
    dropout_probability: float = 0.01     # fraction of beams that return nothing
    dropout_value: str = "nan"            # "nan" or "inf": what a dropped beam reads
    mount_x: float = 0.0                  # m, laser position in base_link
    mount_y: float = 0.0                  # m
    mount_z: float = 0.2                  # m, scan-plane height (obstacles lower than this are not seen)
    mount_yaw: float = 0.0                # rad, laser x axis relative to base_link x axis

    def validate(self) -> None:
        require(0.0 < self.fov <= 2.0 * math.pi + 1e-9, "fov", f"must be in (0, 2*pi] rad, got {self.fov}")
        require(self.num_beams >= 2, "num_beams", f"must be >= 2, got {self.num_beams}")
        require(0.0 <= self.range_min < self.range_max, "range_min",
                f"must be >= 0 and < range_max ({self.range_max}), got {self.range_min}")
        require(self.rate_hz > 0.0, "rate_hz", f"must be > 0, got {self.rate_hz}")
        require(self.noise_sigma >= 0.0, "noise_sigma", f"must be >= 0, got {self.noise_sigma}")
        require(0.0 <= self.dropout_probability <= 1.0, "dropout_probability",
                f"must be in [0, 1], got {self.dropout_probability}")
        require(self.dropout_value in ("nan", "inf"), "dropout_value",
                f"must be 'nan' or 'inf', got {self.dropout_value!r}")
        require(self.mount_z >= 0.0, "mount_z", f"must be >= 0, got {self.mount_z}")

    @property
    def angle_increment(self) -> float:
        """rad between beams."""
        return self.fov / self.num_beams

    @property
    def angle_min(self) -> float:
        """rad, angle of the first beam in the laser frame."""
        return -self.fov / 2.0

    def beam_angles(self) -> np.ndarray:
        """Beam angles in the laser frame, rad, shape (num_beams,)."""
        return self.angle_min + self.angle_increment * np.arange(self.num_beams)


@dataclass(frozen=True)
class Scan:
    """One simulated scan (the ROS-free twin of sensor_msgs/LaserScan).

    Attributes
    ----------
    stamp : float
        Simulated time of the scan, s.
    ranges : np.ndarray, shape (num_beams,), float32
        m; +inf no return, -inf too close, NaN dropout.
    angle_min, angle_increment : float
        rad, in the ``laser`` frame.
    range_min, range_max : float
        m.
    laser_pose : tuple of float
        (x, y, yaw) of the laser in ``map`` at ``stamp`` (m, m, rad).
    """

    stamp: float
    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    laser_pose: Tuple[float, float, float]


class Lidar:
    """Produces noisy scans from a pose and the obstacle set.

    Parameters
    ----------
    params : LidarParams
    rng : np.random.Generator
        Source of range noise and dropouts (the simulation owns the seed).
    """

    def __init__(self, params: LidarParams, rng: np.random.Generator) -> None:
        params.validate()
        self.params = params
        self._rng = rng
        angles = params.beam_angles()
        self._cos, self._sin = np.cos(angles), np.sin(angles)

    def ideal_ranges(self, laser_pose: Tuple[float, float, float], seg_a: np.ndarray, seg_b: np.ndarray,
                     circles: np.ndarray) -> np.ndarray:
        """Noise-free hit distances (m, ``inf`` = nothing) from ``laser_pose`` (x, y, yaw in map)."""
        x, y, yaw = laser_pose
        c, s = math.cos(yaw), math.sin(yaw)
        directions = np.stack([c * self._cos - s * self._sin, s * self._cos + c * self._sin], axis=1)
        return cast_rays(np.array([x, y]), directions, seg_a, seg_b, circles)

    def scan(self, stamp: float, laser_pose: Tuple[float, float, float], seg_a: np.ndarray,
             seg_b: np.ndarray, circles: np.ndarray) -> Scan:
        """A scan with Gaussian range noise, dropouts and REP-117 out-of-range values."""
        p = self.params
        ranges = self.ideal_ranges(laser_pose, seg_a, seg_b, circles)
        if p.noise_sigma > 0.0:
            ranges = ranges + self._rng.normal(0.0, p.noise_sigma, ranges.shape)
        ranges = np.where(ranges > p.range_max, np.inf, ranges)
        ranges = np.where(ranges < p.range_min, -np.inf, ranges)
        if p.dropout_probability > 0.0:
            dropped = self._rng.random(ranges.shape) < p.dropout_probability
            ranges = np.where(dropped, np.nan if p.dropout_value == "nan" else np.inf, ranges)
        return Scan(stamp, ranges.astype(np.float32), p.angle_min, p.angle_increment, p.range_min,
                    p.range_max, tuple(float(v) for v in laser_pose))
