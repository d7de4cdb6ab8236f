"""Memory of the people the leg detector reported confidently in the last moments (ROS-free).

A lone leg-like cluster in a furnished room is more often a chair or table leg than a person, so
the detector reports a lone leg of modest probability only where a person was seen confidently a
moment ago (a pair of legs, or a lone leg at the strict ``lone_leg_probability_threshold``): a
walker whose far leg is hidden for a few scans keeps being reported, a chair leg in an empty room
does not. Only confident people refresh the memory (a lone leg reported because of the memory does
not), so a phantom cannot keep itself alive. Positions are in the scan frame: over the memory (about
a second) a moving robot shifts them by its own motion, which ``lone_leg_track_radius`` absorbs.
"""
from __future__ import annotations

from typing import Optional

import numpy as np


class RecentPeople:
    """Positions of confident people with their stamps, forgotten after ``memory`` seconds.

    Parameters
    ----------
    memory : float
        s; an entry older than this is forgotten. 0 disables the memory (:meth:`near` is all False).
    radius : float
        m; a position is near an entry this close.
    """

    def __init__(self, memory: float, radius: float) -> None:
        self.memory = float(memory)
        self.radius = float(radius)
        self.reset()

    def reset(self) -> None:
        """Forget everything (a new recording, a jump back in time)."""
        self._xy = np.zeros((0, 2))
        self._stamps = np.zeros(0)
        self._last: Optional[float] = None

    def _advance(self, stamp: float) -> None:
        if self._last is not None and stamp < self._last:
            self.reset()        # time went backwards (bag loop, new recording): nothing is recent
        self._last = stamp
        keep = stamp - self._stamps <= self.memory
        self._xy, self._stamps = self._xy[keep], self._stamps[keep]

    def near(self, stamp: float, positions: np.ndarray) -> np.ndarray:
        """(n,) bool: which of ``positions`` (n, 2) lie within ``radius`` of a person remembered at
        ``stamp`` (s)."""
        xy = np.asarray(positions, dtype=float).reshape(-1, 2)
        if self.memory <= 0 or not np.isfinite(stamp):
            return np.zeros(xy.shape[0], dtype=bool)
        self._advance(float(stamp))
        if self._xy.shape[0] == 0 or xy.shape[0] == 0:
            return np.zeros(xy.shape[0], dtype=bool)
        d = np.linalg.norm(xy[:, None, :] - self._xy[None, :, :], axis=2)
        return d.min(axis=1) <= self.radius

    def remember(self, stamp: float, positions: np.ndarray) -> None:
        """Add the confident people ``positions`` (n, 2) seen at ``stamp`` (s)."""
        xy = np.asarray(positions, dtype=float).reshape(-1, 2)
        if self.memory <= 0 or not np.isfinite(stamp):
            return
        self._advance(float(stamp))
        self._xy = np.vstack((self._xy, xy))
        self._stamps = np.concatenate((self._stamps, np.full(xy.shape[0], float(stamp))))

    def __len__(self) -> int:
        return int(self._xy.shape[0])
