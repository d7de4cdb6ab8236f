"""The tracker's reorder buffer: batches held back and released in stamp order.

Items are pushed with their stamp and leave through :meth:`ReorderBuffer.pop_until` in stamp order,
items with equal stamps in the order they were pushed. The buffer itself knows no window: the
tracker releases everything ``reorder_window`` seconds behind the newest stamp it has accepted, so a
camera frame that arrives after a newer scan (MoveNet latency) is still applied before it.
"""
from __future__ import annotations

import heapq
import itertools
from typing import Any, Iterator, List, Optional, Tuple


class ReorderBuffer:
    """Min-heap of (stamp, push sequence, item)."""

    def __init__(self) -> None:
        self._heap: List[Tuple[float, int, Any]] = []
        self._seq = itertools.count()

    def __len__(self) -> int:
        return len(self._heap)

    def push(self, stamp: float, item: Any) -> None:
        """Hold ``item`` (stamp in s)."""
        heapq.heappush(self._heap, (stamp, next(self._seq), item))

    def oldest_stamp(self) -> Optional[float]:
        """Stamp of the next item to leave, s; None when empty."""
        return self._heap[0][0] if self._heap else None

    def pop_until(self, until: Optional[float] = None) -> Iterator[Any]:
        """Items with stamp <= ``until`` (s; None: all), oldest first.

        A generator: each item leaves when the consumer asks for it, so a :meth:`clear` by the
        consumer in between (the tracker resetting on a clock jump) ends the iteration.
        """
        while self._heap and (until is None or self._heap[0][0] <= until):
            yield heapq.heappop(self._heap)[2]

    def clear(self) -> None:
        """Drop every held item (the push sequence keeps counting)."""
        self._heap.clear()
