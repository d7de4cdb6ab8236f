"""The perception layer's laser scan: :class:`Scan` (plain numbers) and its one conversion from a
``sensor_msgs/LaserScan`` (or any object with its fields, e.g. a message read from a bag).

The simulator has its own scan record one layer down (``social_sim.core.raycast.Scan``: stamp and
laser pose in map); everything in human_tracker -- detector, bag replay, training data -- uses this one.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Scan:
    """A 2D laser scan as plain numbers (the fields of ``sensor_msgs/LaserScan`` we use).

    Attributes
    ----------
    ranges : np.ndarray, shape (N,)
        Ranges in metres (NaN/inf allowed: such beams are skipped).
    angle_min, angle_max, angle_increment : float
        Radians in the scan frame; ``angle_increment`` may be negative.
    range_min, range_max : float
        Valid range interval in metres.
    """

    ranges: np.ndarray
    angle_min: float
    angle_max: float
    angle_increment: float
    range_min: float
    range_max: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "ranges", np.asarray(self.ranges, dtype=float).ravel())


def scan_from_message(msg) -> Scan:
    """:class:`Scan` from a ``sensor_msgs/LaserScan`` (ranges copied into a float array)."""
    return Scan(np.asarray(msg.ranges, dtype=float), float(msg.angle_min), float(msg.angle_max),
                float(msg.angle_increment), float(msg.range_min), float(msg.range_max))
