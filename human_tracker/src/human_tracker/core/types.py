"""Plain data types shared by the human_tracker cores (detectors produce them, the tracker eats them).

Everything is ROS-free: the ROS glue converts ``human_tracker/Detections`` messages to and from these.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List

import numpy as np

#: Same values as the ``Detection.msg`` constants.
SOURCE_LIDAR = 1
SOURCE_CAMERA = 2


@dataclass(frozen=True)
class Detection:
    """One person (or leg pair) seen by one sensor.

    Parameters
    ----------
    position : np.ndarray, shape (3,)
        Position in metres, in the frame of the enclosing :class:`DetectionBatch`.
    covariance : np.ndarray, shape (2, 2)
        Covariance of (x, y) in m^2, same frame.
    confidence : float
        0..1.
    source : int
        ``SOURCE_LIDAR`` or ``SOURCE_CAMERA``.
    """

    position: np.ndarray
    covariance: np.ndarray
    confidence: float
    source: int

    def __post_init__(self) -> None:
        object.__setattr__(self, "position", np.asarray(self.position, dtype=float).reshape(3))
        object.__setattr__(self, "covariance", np.asarray(self.covariance, dtype=float).reshape(2, 2))


@dataclass
class DetectionBatch:
    """All detections of one sensor frame.

    Parameters
    ----------
    stamp : float
        Measurement time in seconds (ROS time as float).
    frame_id : str
        Frame the positions are expressed in.
    source : int
        ``SOURCE_LIDAR`` or ``SOURCE_CAMERA``.
    detections : list of Detection
    complete : bool
        True (the default) when the sensor could have seen every person in its view, so a person
        missing from ``detections`` is evidence that nobody is there. False for a frame that could
        not have (a camera frame without usable depth at a person it saw, or at all): its detections
        are used, but the tracker counts no misses for it (Detections.msg ``coverage``).
    """

    stamp: float
    frame_id: str
    source: int
    detections: List[Detection] = field(default_factory=list)
    complete: bool = True
