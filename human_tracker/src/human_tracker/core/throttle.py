"""Throttled, counted warnings with one throttle per problem kind (ROS-free).

``rospy.logwarn_throttle`` keys its throttle by the calling line, so two kinds of problem reported
from one line share it and the second kind stays hidden for the whole period. :class:`KindThrottle`
keeps one period per *kind* (any hashable, e.g. ``("off_time_line", "/camera_people")``) and counts
the occurrences it suppressed, so every report says how often the problem happened meanwhile.
"""
from __future__ import annotations

import time
from typing import Callable, Dict, Hashable, Optional


class KindThrottle:
    """Decides when to report each kind of problem, and counts them.

    Parameters
    ----------
    period : float
        Least time between two reports of the same kind, s.
    clock : callable
        Returns the time in s (default: ``time.monotonic``, so ROS or sim time jumps do not matter).
    """

    def __init__(self, period: float, clock: Callable[[], float] = time.monotonic) -> None:
        self.period = float(period)
        self._clock = clock
        self._last: Dict[Hashable, float] = {}
        self._pending: Dict[Hashable, int] = {}
        self.totals: Dict[Hashable, int] = {}

    def __call__(self, kind: Hashable, count: int = 1) -> Optional[int]:
        """Record ``count`` occurrences of ``kind``.

        Returns
        -------
        int or None
            When a report of this kind is due now: the occurrences since the last report (these
            included); else None (they are counted for the next report).
        """
        self.totals[kind] = self.totals.get(kind, 0) + count
        pending = self._pending.get(kind, 0) + count
        now = self._clock()
        last = self._last.get(kind)
        if last is not None and now - last < self.period:
            self._pending[kind] = pending
            return None
        self._last[kind] = now
        self._pending[kind] = 0
        return pending


def counted(message: str, count: int) -> str:
    """``message`` plus how often it happened since the last report (when more than once)."""
    return message if count <= 1 else f"{message} [{count} times since the last such warning]"
