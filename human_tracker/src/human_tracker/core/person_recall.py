"""Person-level scoring of a leg detector on scans with labelled legs (ROS-free).

A scan's labelled legs are grouped into people: with one or two labels they are one person (the
leg itself, or the segment joining the two legs); with more (rare: two people near each other),
labels are paired closest first while at most ``max_leg_span`` apart, and any label left over is a
person of one leg. A labelled person is *found* when some reported person lies within ``radius``
of its segment (or its single leg). The issue's definition, applied per labelled person.
"""
from __future__ import annotations

from typing import List, Tuple

import numpy as np


def point_segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance (m) of every point (n, 2) to the segment from ``a`` to ``b`` (a point when a == b)."""
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    a = np.asarray(a, dtype=float)
    ab = np.asarray(b, dtype=float) - a
    length2 = float(ab @ ab)
    t = np.zeros(p.shape[0]) if length2 <= 1e-18 else np.clip((p - a) @ ab / length2, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * ab), axis=1)


def labelled_people(labels: np.ndarray, max_leg_span: float) -> List[Tuple[np.ndarray, np.ndarray]]:
    """The scan's labelled people as segments ``(a, b)`` (a == b for a person seen as one leg).

    Parameters
    ----------
    labels : np.ndarray, shape (L, 2)
        Labelled leg positions (m).
    max_leg_span : float
        m; with three or more labels, two labels farther apart are not one person's legs.
    """
    legs = np.asarray(labels, dtype=float).reshape(-1, 2)
    n = legs.shape[0]
    if n == 0:
        return []
    if n <= 2:
        return [(legs[0], legs[-1])]
    d = np.linalg.norm(legs[:, None, :] - legs[None, :, :], axis=2)
    ii, jj = np.triu_indices(n, k=1)
    order = np.argsort(d[ii, jj], kind="stable")
    used = np.zeros(n, dtype=bool)
    people = []
    for i, j in zip(ii[order], jj[order]):
        if used[i] or used[j] or d[i, j] > max_leg_span:
            continue
        used[i] = used[j] = True
        people.append((legs[i], legs[j]))
    people.extend((legs[i], legs[i]) for i in np.flatnonzero(~used))
    return people


def people_found(reported: np.ndarray, labels: np.ndarray, radius: float,
                 max_leg_span: float) -> Tuple[int, int]:
    """(found, labelled) people of one scan.

    Parameters
    ----------
    reported : np.ndarray, shape (P, 2)
        Positions of the people the detector reported (m, same frame as the labels).
    labels : np.ndarray, shape (L, 2)
        Labelled legs.
    radius : float
        m; a labelled person is found when a reported person lies this close to its segment.
    max_leg_span : float
        m; see :func:`labelled_people`.
    """
    people = labelled_people(labels, max_leg_span)
    xy = np.asarray(reported, dtype=float).reshape(-1, 2)
    if xy.shape[0] == 0:
        return 0, len(people)
    found = sum(bool(np.any(point_segment_distance(xy, a, b) <= radius)) for a, b in people)
    return found, len(people)
