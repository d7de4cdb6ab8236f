"""Asynchronous multi-target tracker fusing LiDAR leg detections and camera person detections.

Each :class:`~human_tracker.core.types.DetectionBatch` (already in the fixed frame) is applied at its
own stamp: every track is predicted to that stamp with the constant-velocity model, the batch is
associated (Mahalanobis gate + Hungarian) and the matched tracks are updated with that sensor's
measurement noise. Time never runs backwards inside the filter:

* batches go through a short reorder buffer (:class:`~human_tracker.core.reorder_buffer.ReorderBuffer`,
  released ``reorder_window`` seconds of stamp time behind the newest stamp seen) and are applied in
  stamp order, so a camera frame that arrives after a newer
  scan (MoveNet latency) is still used;
* a batch older than the last applied stamp all the same is rejected (``out_of_order``, counted in
  :attr:`Tracker.stats`), never used to predict backwards;
* a batch more than ``clock_jump_back`` older or ``max_future_jump`` newer than the tracker's time
  (the newest stamp accepted) is *off the time line*: not used (``off_time_line``) but held as
  evidence. Only ``clock_jump_confirm`` consecutive off-time-line batches agreeing with each other
  (a bag loop, a sim restart) reset the tracker: all tracks and queued batches are dropped and the
  held batches are applied (``clock_jump_reset``). One badly stamped batch (+-100 s, stamp 0)
  therefore changes nothing, and its stamp never becomes the tracker's time.

The Kalman predict/update goes through one of the two banks of :mod:`human_tracker.core.kalman_bank`
(``kalman_backend``). :class:`~human_tracker.core.camera_view.CameraView` is re-exported here for
the existing ``from human_tracker.core.tracker import CameraView``.

A camera batch comes with the :class:`CameraView` of the camera at its stamp; tracks that the LiDAR
alone has seen, standing inside that view, count a camera miss when the camera does not report
them, and are rejected as false positives after ``camera_miss_limit`` of them in a row (see
:mod:`human_tracker.core.track`). A batch that is not ``complete`` (a camera frame without usable
depth: it could not have seen the person) counts no misses at all, for either sensor.
"""
from __future__ import annotations

import dataclasses
import math
from collections import Counter
from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from human_tracker.core.association import (assign, gate_threshold, mahalanobis_squared,
                                            mahalanobis_squared_inv)
from human_tracker.core.camera_occlusion import occluded
from human_tracker.core.camera_view import CameraView
from human_tracker.core.kalman_bank import kalman_bank
from human_tracker.core.motion_model import (DIM_Z, inverse_2x2, predict_many, process_noise,
                                             transition_matrix)
from human_tracker.core.reorder_buffer import ReorderBuffer
from human_tracker.core.track import REJECTED_CAMERA_FALSE_POSITIVE, Track, TrackState, position_std
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, DetectionBatch

#: Track storage rows allocated up front (doubled when full).
_INITIAL_CAPACITY = 32

#: :attr:`UpdateResult.status` values.
APPLIED = "applied"
REJECTED_OUT_OF_ORDER = "out_of_order"
REJECTED_OFF_TIME_LINE = "off_time_line"
REJECTED_INVALID_STAMP = "invalid_stamp"
REJECTED_UNKNOWN_SOURCE = "unknown_source"
RESET_CLOCK_JUMP = "clock_jump_reset"


@dataclass(frozen=True)
class UpdateResult:
    """What became of one batch.

    Attributes
    ----------
    stamp : float
        Batch stamp, s.
    source : int
        Batch source.
    status : str
        ``applied``, ``clock_jump_reset`` (applied after a reset), ``out_of_order``,
        ``invalid_stamp``, ``unknown_source`` (these three: not used at all) or ``off_time_line``
        (not used now; held as evidence of a clock jump and applied if the jump is confirmed).
    matched : int
        Detections that updated a track.
    created : tuple of int
        Ids of the tracks started from this batch.
    deleted : tuple of (int, str)
        Ids of the tracks deleted while applying it, with the reason.
    rejected : tuple of int
        Ids of the tracks this (camera) batch rejected as LiDAR false positives.
    ignored_detections : int
        Detections with non-finite values, skipped.
    tracker_time : float or None
        ``off_time_line``: the tracker's time the batch was compared with, s.
    evidence : int
        ``off_time_line``: consecutive agreeing off-time-line batches so far (this one included);
        ``clock_jump_reset``: the number that confirmed the jump.
    """

    stamp: float
    source: int
    status: str
    matched: int = 0
    created: Tuple[int, ...] = ()
    deleted: Tuple[Tuple[int, str], ...] = ()
    rejected: Tuple[int, ...] = ()
    ignored_detections: int = 0
    tracker_time: Optional[float] = None
    evidence: int = 0

    @property
    def applied(self) -> bool:
        """The batch was used by the filter."""
        return self.status in (APPLIED, RESET_CLOCK_JUMP)


class Tracker:
    """Multi-person tracker (see the module docstring).

    Parameters
    ----------
    params : TrackerParams
        Validated parameters.
    """

    def __init__(self, params: TrackerParams = TrackerParams()) -> None:
        params.validate()
        self.params = params
        self.tracks: List[Track] = []
        # States of all tracks, row i = self.tracks[i]; each track's KalmanFilter holds views
        # into these rows, so vectorised in-place predict/update are the filters' own state.
        self._X = np.zeros((_INITIAL_CAPACITY, 4))
        self._P = np.zeros((_INITIAL_CAPACITY, 4, 4))
        self.time: Optional[float] = None           # stamp of the last applied batch, s
        self.stats: Counter = Counter()
        self._gate = gate_threshold(params.gate_probability)
        self._R = {SOURCE_LIDAR: np.eye(DIM_Z) * params.r_lidar_std ** 2,
                   SOURCE_CAMERA: np.eye(DIM_Z) * params.r_camera_std ** 2}
        self._R_extra = {SOURCE_LIDAR: np.eye(DIM_Z) * params.lidar_extra_std ** 2,
                         SOURCE_CAMERA: np.eye(DIM_Z) * params.camera_extra_std ** 2}
        self._next_id = 1
        self._bank = kalman_bank(params.kalman_backend)
        self._buffer = ReorderBuffer()               # (batch, view) by stamp
        self._newest: Optional[float] = None         # newest stamp submitted, s
        self._spare_filters: list = []               # KalmanFilters of deleted tracks, for reuse
        self._jump: list = []                        # off-time-line (batch, view), consecutive

    # --- public API --------------------------------------------------------------------------
    def submit(self, batch: DetectionBatch, camera_view: Optional[CameraView] = None
               ) -> List[UpdateResult]:
        """Queue ``batch`` and apply every queued batch older than the reorder window.

        Parameters
        ----------
        batch : DetectionBatch
            Detections already in the fixed frame.
        camera_view : CameraView, optional
            For camera batches: the camera's view at ``batch.stamp`` (enables the false-positive
            correction for this frame).

        Returns
        -------
        list of UpdateResult
            One per batch applied or rejected during this call (possibly none, possibly older
            batches released by this one).
        """
        stamp = float(batch.stamp)
        if not math.isfinite(stamp):
            return [self._reject(batch, REJECTED_INVALID_STAMP)]
        if self._newest is not None and not self._on_time_line(stamp, self._newest):
            return self._off_time_line(batch, camera_view)
        self._jump = []                  # the time line lives on: the jump evidence so far is void
        self._newest = stamp if self._newest is None else max(self._newest, stamp)
        if self.params.reorder_window <= 0.0:
            return [self.update(batch, camera_view)]
        self._buffer.push(stamp, (batch, camera_view))
        return self.flush(self._newest - self.params.reorder_window)

    def _on_time_line(self, stamp: float, reference: float) -> bool:
        """``stamp`` is within ``clock_jump_back`` behind / ``max_future_jump`` ahead of ``reference``."""
        return (reference - self.params.clock_jump_back <= stamp
                <= reference + self.params.max_future_jump)

    def _off_time_line(self, batch: DetectionBatch, view: Optional[CameraView]
                       ) -> List[UpdateResult]:
        """Hold an off-time-line batch; reset onto its time line once enough batches agree."""
        stamp = float(batch.stamp)
        if self._jump and not self._on_time_line(stamp, max(float(b.stamp) for b, _ in self._jump)):
            self._jump = []              # disagrees with the evidence so far: start over from it
        self._jump.append((batch, view))
        self.stats[f"rejected_{REJECTED_OFF_TIME_LINE}"] += 1
        evidence = len(self._jump)
        if evidence < self.params.clock_jump_confirm:
            return [UpdateResult(stamp=stamp, source=int(batch.source), status=REJECTED_OFF_TIME_LINE,
                                 tracker_time=self._newest, evidence=evidence)]
        held = sorted(self._jump, key=lambda bv: float(bv[0].stamp))
        # Queued batches belong to the old time line: drop them with the tracks.
        self.reset("clock_jump")
        self._newest = float(held[-1][0].stamp)
        results = []
        for k, (b, v) in enumerate(held):
            if b.source not in self._R:
                results.append(self._reject(b, REJECTED_UNKNOWN_SOURCE))
            elif k and self.time is not None and float(b.stamp) < self.time:
                results.append(self._reject(b, REJECTED_OUT_OF_ORDER))
            else:
                r = self._apply(b, v, RESET_CLOCK_JUMP if not k else APPLIED)
                results.append(dataclasses.replace(r, evidence=evidence) if not k else r)
        return results

    def flush(self, until: Optional[float] = None) -> List[UpdateResult]:
        """Apply queued batches with stamp <= ``until`` (s; None: all) in stamp order."""
        return [self.update(batch, view) for batch, view in self._buffer.pop_until(until)]

    def update(self, batch: DetectionBatch, camera_view: Optional[CameraView] = None
               ) -> UpdateResult:
        """Apply ``batch`` now, bypassing the reorder buffer (batches must come in stamp order).

        No time-line check either (offline replay of a stamp-sorted bag): a batch more than
        ``clock_jump_back`` older than :attr:`time` resets at once. Live input goes through
        :meth:`submit`. See :meth:`submit` for the parameters.
        """
        stamp = float(batch.stamp)
        if not math.isfinite(stamp):
            return self._reject(batch, REJECTED_INVALID_STAMP)
        if batch.source not in self._R:
            return self._reject(batch, REJECTED_UNKNOWN_SOURCE)
        status = APPLIED
        if self.time is not None and stamp < self.time - self.params.clock_jump_back:
            self.reset("clock_jump")
            status = RESET_CLOCK_JUMP
        elif self.time is not None and stamp < self.time:
            return self._reject(batch, REJECTED_OUT_OF_ORDER)
        return self._apply(batch, camera_view, status)

    def confirmed(self, stamp: Optional[float] = None) -> List[TrackState]:
        """Confirmed tracks, predicted to ``stamp`` (s) when it is later than :attr:`time`.

        Prediction here does not change the tracker; tracks that would be deleted at ``stamp``
        (too old, too uncertain) are left out.
        """
        rows = [i for i, t in enumerate(self.tracks) if t.confirmed]
        tracks = [self.tracks[i] for i in rows]
        if self.time is None or not tracks:
            return []
        if stamp is None or stamp <= self.time:
            return self._limit_speed([t.snapshot(self.time) for t in tracks])
        dt = stamp - self.time
        X, P = predict_many(self._X[rows], self._P[rows], transition_matrix(dt),
                            process_noise(dt, self.params.sigma_a))
        return self._limit_speed([t.snapshot(stamp, X[i], P[i]) for i, t in enumerate(tracks)
                                  if stamp - t.last_hit <= t.max_age
                                  and position_std(P[i]) <= self.params.max_position_std])

    def _limit_speed(self, states: List[TrackState]) -> List[TrackState]:
        """Scale velocities above ``max_speed`` down to it (counted as ``clamped_speed``)."""
        limit = self.params.max_speed
        out = []
        for s in states:
            speed = math.hypot(float(s.state[2]), float(s.state[3]))
            if speed > limit:
                state = s.state.copy()
                state[2:] *= limit / speed
                s = dataclasses.replace(s, state=state)
                self.stats["clamped_speed"] += 1
            out.append(s)
        return out

    def all_tracks(self) -> List[TrackState]:
        """Every live track (tentative ones included) at :attr:`time`."""
        return [t.snapshot(self.time) for t in self.tracks]

    def reset(self, reason: str) -> None:
        """Drop every track and queued batch (ids keep counting up, so none is ever reused)."""
        self.stats[f"reset_{reason}"] += 1
        self.tracks = []           # storage rows are simply reused
        self._buffer.clear()
        self._jump = []
        self.time = None
        self._newest = None

    # --- internals ---------------------------------------------------------------------------
    def _reject(self, batch: DetectionBatch, status: str) -> UpdateResult:
        self.stats[f"rejected_{status}"] += 1
        return UpdateResult(stamp=float(batch.stamp), source=int(batch.source), status=status)

    def _valid_detections(self, batch: DetectionBatch
                          ) -> Tuple[np.ndarray, Optional[np.ndarray], np.ndarray]:
        """Finite detections of the batch.

        Returns
        -------
        (z, R_each, conf) : positions (M, 2) in m; their own covariances (M, 2, 2) in m^2 when
        ``use_detection_covariance`` (else None: the sensor's R applies); confidences (M,).
        """
        dets = batch.detections
        if not dets:
            return np.zeros((0, DIM_Z)), None, np.zeros(0)
        xy = np.array([d.position for d in dets])[:, :DIM_Z]
        conf = np.array([d.confidence for d in dets], dtype=float)
        if not math.isfinite(xy.sum() + conf.sum()):     # rare: find the bad ones
            valid = np.isfinite(xy).all(axis=1) & np.isfinite(conf)
            if not valid.all():
                self.stats["invalid_detections"] += int((~valid).sum())
                dets = [d for d, ok in zip(dets, valid) if ok]
                xy, conf = xy[valid], conf[valid]
        if not self.params.use_detection_covariance:
            return xy, None, conf
        C = np.array([d.covariance for d in dets], dtype=float).reshape(-1, DIM_Z, DIM_Z)
        ok = _are_covariances(C)
        if ok.all():
            return xy, C + self._R_extra[batch.source], conf
        self.stats["invalid_detection_covariance"] += int((~ok).sum())
        R = np.where(ok[:, None, None], np.where(ok[:, None, None], C, 0.0) + self._R_extra[batch.source],
                     self._R[batch.source])
        return xy, R, conf

    def _apply(self, batch: DetectionBatch, view: Optional[CameraView], status: str) -> UpdateResult:
        stamp = float(batch.stamp)
        source = int(batch.source)
        z, R_each, conf = self._valid_detections(batch)
        deleted: List[Tuple[int, str]] = []
        matched = 0
        rejected: List[int] = []
        unmatched_dets = range(len(z))
        if not batch.complete:
            self.stats["incomplete_batches"] += 1
        if self.tracks:
            self._predict(stamp)
            # Expired tracks go before association: an old track must not absorb a new person.
            self._delete_dead(stamp, deleted)
        n = len(self.tracks)
        if n:
            X, P = self._X[:n], self._P[:n]
            ti = di = ()
            S_inv = None
            if len(z):
                if R_each is None:           # one R for the batch: one S^-1 per track
                    S_inv = inverse_2x2(P[:, :DIM_Z, :DIM_Z] + self._R[source])
                    d2 = mahalanobis_squared_inv(X[:, :DIM_Z], S_inv, z)
                else:
                    d2 = mahalanobis_squared(X[:, :DIM_Z], P[:, :DIM_Z, :DIM_Z], z, R_each)
                ti, di = assign(d2, self._gate)
            matched = len(ti)
            hit_rows: List[int] = []
            if matched:
                V = self._update(ti, di, z, R_each, S_inv, source)[:, 2:]
                # Prediction leaves the velocity unchanged: only updated tracks change speed.
                speeds = np.hypot(V[:, 0], V[:, 1]).tolist()
                hit_rows = ti.tolist()
                tracks = self.tracks
                for t, c, v in zip(hit_rows, conf[di].tolist(), speeds):
                    tracks[t].record_hit(stamp, source, c, v)
                if matched < len(z):
                    taken = set(di.tolist())
                    unmatched_dets = [d for d in range(len(z)) if d not in taken]
                else:
                    unmatched_dets = []
            if matched < n and batch.complete:
                hit = set(hit_rows)
                rejected = self._record_misses([i for i in range(n) if i not in hit], X, source,
                                               view)
        created = []
        R = self._R[source]
        for d in unmatched_dets:
            kf = self._spare_filters.pop() if self._spare_filters else None
            track = Track(self._next_id, z[d], R if R_each is None else R_each[d], stamp, source,
                          conf[d], self.params, kf)
            self._next_id += 1
            self._append(track)
            created.append(track.track_id)
        self.stats["tracks_created"] += len(created)
        self.time = stamp
        self.stats["batches_applied"] += 1
        return UpdateResult(stamp=stamp, source=source, status=status, matched=matched,
                            created=tuple(created), deleted=tuple(deleted),
                            rejected=tuple(rejected),
                            ignored_detections=len(batch.detections) - len(z))

    def _append(self, track: Track) -> None:
        n = len(self.tracks)
        if n == len(self._X):                       # full: double the storage, rebind all views
            X, P = np.zeros((2 * n, 4)), np.zeros((2 * n, 4, 4))
            X[:n], P[:n] = self._X[:n], self._P[:n]
            self._X, self._P = X, P
            for i, t in enumerate(self.tracks):
                t.use_storage(X[i], P[i])
        track.use_storage(self._X[n], self._P[n])
        self.tracks.append(track)

    def _predict(self, stamp: float) -> None:
        """Predict every track to ``stamp``, in place (the filters' own states)."""
        n = len(self.tracks)
        X, P = self._X[:n], self._P[:n]
        dt = stamp - self.time
        Q = process_noise(dt, self.params.sigma_a)
        self._bank.predict(self.tracks, X, P, dt, Q)

    def _update(self, ti: np.ndarray, di: np.ndarray, z: np.ndarray, R_each: Optional[np.ndarray],
                S_inv: Optional[np.ndarray], source: int) -> np.ndarray:
        """Update tracks ``ti`` with detections ``di`` (R: ``R_each`` or the sensor's).

        Returns the updated states of those tracks, shape (len(ti), 4).
        """
        n = len(self.tracks)
        return self._bank.update(self.tracks, self._X[:n], self._P[:n], ti, di, z, self._R[source], R_each,
                                 S_inv)

    def _record_misses(self, unmatched: List[int], X: np.ndarray, source: int,
                       view: Optional[CameraView]) -> List[int]:
        """Count misses of the unmatched tracks (rows); returns the ids rejected as false positives."""
        if source == SOURCE_LIDAR:
            # The scan covers the tracker's whole neighbourhood (its range is not modelled).
            for i in unmatched:
                self.tracks[i].record_miss()
            return []
        if view is None:
            return []
        rejected = []
        inside = view.contains(X[unmatched, :DIM_Z])
        if inside.any() and self.params.camera_occlusion_radius > 0.0:
            inside &= ~occluded(view.origin, X[unmatched, :DIM_Z], X[:len(self.tracks), :DIM_Z],
                                self.params.camera_occlusion_radius)
        inside = inside.tolist()
        for i in (i for i, seen in zip(unmatched, inside) if seen):
            if self.tracks[i].record_camera_miss():
                rejected.append(self.tracks[i].track_id)
                self.stats[f"rejected_{REJECTED_CAMERA_FALSE_POSITIVE}"] += 1
        return rejected

    def _delete_dead(self, stamp: float, deleted: List[Tuple[int, str]]) -> None:
        """Drop the tracks that must die at ``stamp`` (appending (id, reason) to ``deleted``)."""
        p = self.params
        tracks = self.tracks
        P = self._P[:len(tracks)]
        # Cheap pre-selection, exact decision by Track.deletion_reason: an age beyond the smaller
        # of the two max ages, or a position variance that may exceed the limit (Gershgorin: the
        # largest eigenvalue of the xy block is at most max(Pxx, Pyy) + |Pxy|).
        min_age = min(p.max_age, p.tentative_max_age)
        bound = np.maximum(P[:, 0, 0], P[:, 1, 1]) + np.abs(P[:, 0, 1])
        limit = p.max_position_std ** 2 * (1.0 - 1e-9)
        suspects = set(np.flatnonzero(bound > limit).tolist()) if bound.max() > limit else ()
        dead = []
        for i, t in enumerate(tracks):
            if stamp - t.last_hit > min_age or i in suspects:
                reason = t.deletion_reason(stamp)
                if reason is not None:
                    dead.append(i)
                    deleted.append((t.track_id, reason))
                    self.stats[f"deleted_{reason}"] += 1
        if not dead:
            return
        if self._bank.reuses_filters:              # only x, P of these filters were written
            self._spare_filters.extend(tracks[i].kf for i in dead)
        keep = np.ones(len(tracks), dtype=bool)
        keep[dead] = False
        m = len(tracks) - len(dead)
        self._X[:m], self._P[:m] = self._X[:len(tracks)][keep], P[keep]   # compact (copies first)
        self.tracks = [t for t, k in zip(tracks, keep.tolist()) if k]
        for i, t in enumerate(self.tracks):
            t.kf.x, t.kf.P = self._X[i][:, None], self._P[i]


def _are_covariances(C: np.ndarray) -> np.ndarray:
    """Which of the 2x2 matrices ``C`` (M, 2, 2) are finite, symmetric and positive definite."""
    with np.errstate(invalid="ignore", over="ignore"):
        a, b, c, d = C[:, 0, 0], C[:, 0, 1], C[:, 1, 0], C[:, 1, 1]
        return (np.isfinite(C).all(axis=(1, 2)) & (np.abs(b - c) <= 1e-9 * (1.0 + np.abs(b)))
                & (a > 0.0) & (a * d - b * c > 0.0))


def drop_implausible(batch: DetectionBatch, max_range: float) -> Tuple[DetectionBatch, int]:
    """Batch without the detections farther than ``max_range`` (m) from its frame's origin.

    Call it on a batch still in its sensor's frame (the origin is the sensor). Non-finite positions
    are left for the tracker (it skips and counts them). Returns (batch, number dropped).
    """
    if not batch.detections:
        return batch, 0
    xyz = np.array([d.position for d in batch.detections], dtype=float)
    with np.errstate(invalid="ignore", over="ignore"):
        far = np.linalg.norm(np.where(np.isfinite(xyz), xyz, 0.0) / max_range, axis=1) > 1.0
    if not far.any():
        return batch, 0
    kept = [d for d, f in zip(batch.detections, far.tolist()) if not f]
    return dataclasses.replace(batch, detections=kept), int(far.sum())
