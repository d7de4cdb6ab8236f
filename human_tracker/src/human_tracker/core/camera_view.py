"""Where the camera can see a person at one instant (the tracker's camera false-positive check)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np

from human_tracker.core.tracker_params import TrackerParams


@dataclass(frozen=True)
class CameraView:
    """Where the camera can see a person at one instant, in the tracker's fixed frame.

    Attributes
    ----------
    origin : tuple of float
        Camera position (x, y), m.
    yaw : float
        Direction of the optical axis projected on the ground plane, rad.
    half_fov : float
        Half of the usable horizontal field of view (edge margin already removed), rad.
    min_range, max_range : float
        Horizontal distance band in which the camera is expected to see a person, m.
    """

    origin: Tuple[float, float]
    yaw: float
    half_fov: float
    min_range: float
    max_range: float

    @classmethod
    def from_optical_frame(cls, rotation: np.ndarray, translation: np.ndarray,
                           params: TrackerParams) -> "CameraView":
        """View of a camera whose optical frame (z forward, x right) has the given pose.

        Parameters
        ----------
        rotation : np.ndarray, shape (3, 3)
            Rotation optical frame -> fixed frame.
        translation : np.ndarray, shape (3,)
            Optical frame origin in the fixed frame, m.
        params : TrackerParams
            Supplies FoV, margin and range band.
        """
        axis = np.asarray(rotation, dtype=float)[:, 2]          # optical z in the fixed frame
        return cls(origin=(float(translation[0]), float(translation[1])),
                   yaw=math.atan2(axis[1], axis[0]),
                   half_fov=math.radians(params.camera_hfov_deg / 2.0 - params.camera_fov_margin_deg),
                   min_range=params.camera_min_range, max_range=params.camera_max_range)

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Which of the positions ``xy`` (N, 2; m, fixed frame) lie inside the view (bool, N)."""
        d = np.asarray(xy, dtype=float).reshape(-1, 2) - np.asarray(self.origin)
        rng = np.hypot(d[:, 0], d[:, 1])
        bearing = np.arctan2(d[:, 1], d[:, 0]) - self.yaw
        bearing = (bearing + np.pi) % (2.0 * np.pi) - np.pi
        return (rng >= self.min_range) & (rng <= self.max_range) & (np.abs(bearing) <= self.half_fov)
