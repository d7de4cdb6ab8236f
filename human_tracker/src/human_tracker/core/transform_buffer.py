"""A small ROS-free transform tree with time interpolation (what tf2 does, for offline bag replay).

Frames form a tree (each child has one parent). Dynamic edges keep every sample and are interpolated
at the requested time (linear in translation, slerp in rotation); static edges hold at every time.
Lookups outside an edge's sampled interval fail with the reason unless within ``max_extrapolation``.
Also holds :func:`transform_batch`, the rigid transform of a detection batch into another frame,
shared by the fusion node (with tf2's transforms) and the bag evaluation (with this buffer's).
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field, replace
from typing import Dict, List, Tuple

import numpy as np

from human_tracker.core.types import SOURCE_CAMERA, Detection, DetectionBatch
from social_common.rotation import quaternion_to_matrix


class TransformLookupError(LookupError):
    """No transform between two frames at the requested time; the message says why."""


def slerp(q0: np.ndarray, q1: np.ndarray, s: float) -> np.ndarray:
    """Spherical linear interpolation between unit quaternions (x, y, z, w), ``s`` in [0, 1]."""
    q0 = np.asarray(q0, dtype=float)
    q1 = np.asarray(q1, dtype=float)
    dot = float(q0 @ q1)
    if dot < 0.0:                       # take the short way round
        q1, dot = -q1, -dot
    if dot > 0.9995:                    # nearly parallel: linear is exact enough and stable
        q = q0 + s * (q1 - q0)
        return q / np.linalg.norm(q)
    theta = math.acos(dot)
    return (math.sin((1 - s) * theta) * q0 + math.sin(s * theta) * q1) / math.sin(theta)


@dataclass(frozen=True)
class RigidTransform:
    """Maps coordinates in ``child`` to ``parent``: ``p_parent = rotation @ p_child + translation``.

    Attributes
    ----------
    rotation : np.ndarray, shape (3, 3)
    translation : np.ndarray, shape (3,)
        m.
    parent, child : str
        Frame ids.
    """

    rotation: np.ndarray
    translation: np.ndarray
    parent: str = ""
    child: str = ""

    @classmethod
    def from_quaternion(cls, translation, quaternion, parent: str = "", child: str = ""
                        ) -> "RigidTransform":
        """From a translation (m) and a quaternion (x, y, z, w)."""
        return cls(quaternion_to_matrix(quaternion), np.asarray(translation, dtype=float).reshape(3),
                   parent, child)

    @classmethod
    def identity(cls, frame: str = "") -> "RigidTransform":
        return cls(np.eye(3), np.zeros(3), frame, frame)

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Transform points (N, 3) or (3,) from ``child`` into ``parent`` coordinates."""
        p = np.asarray(points, dtype=float)
        return p @ self.rotation.T + self.translation

    def inverse(self) -> "RigidTransform":
        rt = self.rotation.T
        return RigidTransform(rt, -rt @ self.translation, self.child, self.parent)

    def compose(self, other: "RigidTransform") -> "RigidTransform":
        """``self ∘ other``: first ``other`` (other.child -> other.parent = self.child), then self."""
        return RigidTransform(self.rotation @ other.rotation,
                              self.rotation @ other.translation + self.translation,
                              self.parent, other.child)


@dataclass
class _Edge:
    parent: str
    static: bool
    stamps: List[float] = field(default_factory=list)
    translations: List[np.ndarray] = field(default_factory=list)
    quaternions: List[np.ndarray] = field(default_factory=list)

    def insert(self, stamp: float, t: np.ndarray, q: np.ndarray) -> None:
        if self.static:
            self.stamps, self.translations, self.quaternions = [stamp], [t], [q]
            return
        i = bisect.bisect_right(self.stamps, stamp)
        if i > 0 and self.stamps[i - 1] == stamp:          # same stamp again: latest wins
            self.translations[i - 1], self.quaternions[i - 1] = t, q
            return
        self.stamps.insert(i, stamp)
        self.translations.insert(i, t)
        self.quaternions.insert(i, q)

    def at(self, stamp: float, max_extrapolation: float, child: str) -> Tuple[np.ndarray, np.ndarray]:
        if self.static:
            return self.translations[0], self.quaternions[0]
        first, last = self.stamps[0], self.stamps[-1]
        if stamp < first - max_extrapolation or stamp > last + max_extrapolation:
            raise TransformLookupError(
                f"{self.parent} -> {child}: no transform at t={stamp:.3f} s (have "
                f"{first:.3f} .. {last:.3f} s, extrapolation limit {max_extrapolation:.3f} s)")
        if stamp <= first:
            return self.translations[0], self.quaternions[0]
        if stamp >= last:
            return self.translations[-1], self.quaternions[-1]
        i = bisect.bisect_right(self.stamps, stamp)
        t0, t1 = self.stamps[i - 1], self.stamps[i]
        s = (stamp - t0) / (t1 - t0)
        trans = (1 - s) * self.translations[i - 1] + s * self.translations[i]
        return trans, slerp(self.quaternions[i - 1], self.quaternions[i], s)


class TransformBuffer:
    """Time-indexed transform tree.

    Parameters
    ----------
    max_extrapolation : float
        How far outside an edge's sampled interval a lookup still returns its end value, s.
    """

    def __init__(self, max_extrapolation: float = 0.0) -> None:
        self.max_extrapolation = float(max_extrapolation)
        self._edges: Dict[str, _Edge] = {}

    def set_transform(self, parent: str, child: str, stamp: float, translation, quaternion,
                      static: bool = False) -> None:
        """Add one sample of ``parent -> child`` (translation m, quaternion x, y, z, w).

        Non-finite samples and self-loops are refused with ``ValueError``; a child re-parented to a
        new parent drops its old history (the tree must stay a tree).
        """
        parent, child = parent.lstrip("/"), child.lstrip("/")
        t = np.asarray(translation, dtype=float).reshape(3)
        q = np.asarray(quaternion, dtype=float).reshape(4)
        if parent == child:
            raise ValueError(f"transform {parent} -> {child} is a self-loop")
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(q)) and np.linalg.norm(q) > 1e-9
                and math.isfinite(stamp)):
            raise ValueError(f"transform {parent} -> {child} at t={stamp} is not finite")
        edge = self._edges.get(child)
        if edge is None or edge.parent != parent or edge.static != static:
            edge = self._edges[child] = _Edge(parent=parent, static=static)
        edge.insert(float(stamp), t, q / np.linalg.norm(q))

    def frames(self) -> List[str]:
        """All known frame ids."""
        return sorted(set(self._edges) | {e.parent for e in self._edges.values()})

    def _chain(self, frame: str) -> List[str]:
        chain = [frame]
        while chain[-1] in self._edges:
            chain.append(self._edges[chain[-1]].parent)
            if len(chain) > len(self._edges) + 1:
                raise TransformLookupError(f"transform tree has a cycle through {frame}")
        return chain

    def _to_ancestor(self, chain: List[str], stamp: float) -> RigidTransform:
        """Transform from ``chain[0]`` to the last frame of ``chain`` at ``stamp``."""
        result = RigidTransform.identity(chain[0])
        for child in chain[:-1]:
            edge = self._edges[child]
            t, q = edge.at(stamp, self.max_extrapolation, child)
            result = RigidTransform.from_quaternion(t, q, edge.parent, child).compose(result)
        return result

    def lookup(self, target_frame: str, source_frame: str, stamp: float) -> RigidTransform:
        """Transform mapping ``source_frame`` coordinates to ``target_frame`` at ``stamp`` (s).

        Raises
        ------
        TransformLookupError
            Unknown frame, frames in unconnected trees, or ``stamp`` outside the data.
        """
        target, source = target_frame.lstrip("/"), source_frame.lstrip("/")
        if target == source:
            return RigidTransform.identity(target)
        known = set(self.frames())
        for name in (target, source):
            if name not in known:
                raise TransformLookupError(f"frame {name!r} does not exist (known: "
                                           f"{', '.join(sorted(known)) or 'none'})")
        up_source, up_target = self._chain(source), self._chain(target)
        common = next((f for f in up_source if f in set(up_target)), None)
        if common is None:
            raise TransformLookupError(f"frames {source!r} and {target!r} are not connected")
        src = self._to_ancestor(up_source[:up_source.index(common) + 1], stamp)
        tgt = self._to_ancestor(up_target[:up_target.index(common) + 1], stamp)
        return replace(tgt.inverse().compose(src), parent=target, child=source)


def transform_batch(batch: DetectionBatch, transform: RigidTransform, target_frame: str
                    ) -> DetectionBatch:
    """Express ``batch`` in ``target_frame`` given the transform ``batch.frame_id -> target``.

    Positions are transformed rigidly. Covariances follow the message convention: a LiDAR
    detection's 2x2 is over the (x, y) of its (z-up) frame; a camera detection's 2x2 is over the
    (x, z) of its optical frame (lateral, depth; the optical y axis is vertical). Either is embedded
    in 3-D with zero variance along the remaining axis, rotated, and the target's (x, y) block kept.
    """
    R = transform.rotation
    dets = []
    for d in batch.detections:
        C3 = np.zeros((3, 3))
        axes = [0, 2] if d.source == SOURCE_CAMERA else [0, 1]
        C3[np.ix_(axes, axes)] = d.covariance
        dets.append(Detection(position=transform.apply(d.position),
                              covariance=(R @ C3 @ R.T)[:2, :2], confidence=d.confidence,
                              source=d.source))
    return DetectionBatch(stamp=batch.stamp, frame_id=target_frame, source=batch.source,
                          complete=batch.complete,
                          detections=dets)
