"""One tracked person: a filterpy KalmanFilter plus the track's life-cycle bookkeeping.

Life cycle: a track starts *tentative* from an unassociated detection and becomes *confirmed* after
``confirm_hits`` detections of confidence at least ``confirm_min_confidence`` (weaker ones, e.g. a
lone leg, update it but do not count), or at once when both the LiDAR and the camera have updated
it. It dies when not updated for ``max_age`` (``static_max_age`` while confirmed and static,
``tentative_max_age`` while not confirmed) or when its position uncertainty grows past
``max_position_std``.

The paper's false-positive correction: furniture and reflections look like legs to the LiDAR but
not like people to the camera. A track only the LiDAR has seen loses confidence with every camera
frame that should have seen it (inside the camera's field of view and range) and did not; after
``camera_miss_limit`` such frames in a row it is *rejected*: never reported again, confidence 0.
It is not dropped at once, because the LiDAR would start a new track on the same chair leg with the
next scan; the rejected track keeps absorbing those detections and dies like an unconfirmed track
(``tentative_max_age``) once the LiDAR stops seeing it. A camera detection brings it back (the
camera now vouches for it: both sensors agree).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from filterpy.kalman import KalmanFilter

from human_tracker.core.motion_model import DIM_X, DIM_Z, H
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR

#: Bit mask of a track updated by both sensors.
BOTH_SOURCES = SOURCE_LIDAR | SOURCE_CAMERA

#: Deletion reasons (also the keys of the tracker's statistics).
DELETED_MAX_AGE = "max_age"
DELETED_COVARIANCE = "covariance_growth"
#: Statistics key of a track rejected by the false-positive correction.
REJECTED_CAMERA_FALSE_POSITIVE = "camera_false_positive"


@dataclass(frozen=True)
class TrackState:
    """Read-only snapshot of a track, as the tracker reports it.

    Attributes
    ----------
    track_id : int
        Stable id (never reused by the same tracker).
    stamp : float
        Time of the state, s.
    state : np.ndarray, shape (4,)
        [x, y, vx, vy] in the fixed frame, m and m/s.
    covariance : np.ndarray, shape (4, 4)
        State covariance (m^2, m^2/s, m^2/s^2).
    confidence : float
        0..1.
    sources : int
        Bit mask of the ``SOURCE_*`` that have updated the track.
    is_static : bool
        Speed below the static threshold (with hysteresis).
    confirmed : bool
    hits : int
        Detections associated so far.
    age : float
        Time since the track was started, s.
    """

    track_id: int
    stamp: float
    state: np.ndarray
    covariance: np.ndarray
    confidence: float
    sources: int
    is_static: bool
    confirmed: bool
    hits: int
    age: float

    @property
    def position(self) -> np.ndarray:
        """(x, y) in m."""
        return self.state[:2]

    @property
    def velocity(self) -> np.ndarray:
        """(vx, vy) in m/s."""
        return self.state[2:]


class Track:
    """A person track; the filter state lives in ``self.kf`` (a filterpy ``KalmanFilter``).

    Parameters
    ----------
    track_id : int
        Stable id.
    position : np.ndarray, shape (2,)
        First detected position in the fixed frame, m.
    R : np.ndarray, shape (2, 2)
        Covariance of that detection, m^2 (becomes the initial position covariance).
    stamp : float
        Time of the detection, s.
    source : int
        ``SOURCE_LIDAR`` or ``SOURCE_CAMERA``.
    confidence : float
        Detection confidence, 0..1.
    params : TrackerParams
    kf : KalmanFilter, optional
        A filter to reuse (the tracker recycles those of deleted tracks under the numpy backend,
        where nothing but ``x`` and ``P`` of a filter is ever written); a new one by default.
    """

    def __init__(self, track_id: int, position: np.ndarray, R: np.ndarray, stamp: float,
                 source: int, confidence: float, params: TrackerParams,
                 kf: Optional[KalmanFilter] = None) -> None:
        self.track_id = int(track_id)
        if kf is None:
            kf = KalmanFilter(dim_x=DIM_X, dim_z=DIM_Z)
            kf.H = H.copy()
        self.kf = kf
        self.kf.x = np.array([[position[0]], [position[1]], [0.0], [0.0]])
        P = np.zeros((DIM_X, DIM_X))
        P[:DIM_Z, :DIM_Z] = R
        P[2, 2] = P[3, 3] = params.initial_velocity_std ** 2
        self.kf.P = P
        self.created = float(stamp)
        self.last_hit = float(stamp)
        self.hits = 1
        self.strong_hits = int(confidence >= params.confirm_min_confidence)
        self.misses = 0
        self.camera_misses = 0
        self.sources = int(source)
        self.rejected = False
        self.is_static = True
        self._confidence = min(max(float(confidence), 0.0), 1.0)
        self._params = params

    # --- filter ------------------------------------------------------------------------------
    @property
    def x(self) -> np.ndarray:
        """State [x, y, vx, vy] (copy), m and m/s."""
        return self.kf.x[:, 0].copy()

    @property
    def P(self) -> np.ndarray:
        """State covariance (4x4)."""
        return self.kf.P

    def set_state(self, x: np.ndarray, P: np.ndarray) -> None:
        """Overwrite the KalmanFilter's state in place with ``x`` (4,) and ``P`` (4, 4)."""
        self.kf.x[:, 0] = x
        self.kf.P[...] = P

    def use_storage(self, x_row: np.ndarray, P_block: np.ndarray) -> None:
        """Move the state into caller-owned arrays and let the KalmanFilter hold views of them.

        The tracker keeps all tracks' states in two stacked arrays and updates them in place,
        vectorised; ``self.kf.x`` / ``self.kf.P`` stay the state of this track throughout.

        Parameters
        ----------
        x_row : np.ndarray, shape (4,)
            A row of the tracker's state array.
        P_block : np.ndarray, shape (4, 4)
            The matching block of its covariance array.
        """
        x_row[:] = self.kf.x[:, 0]
        P_block[...] = self.kf.P
        self.kf.x = x_row[:, None]
        self.kf.P = P_block

    def predict(self, F: np.ndarray, Q: np.ndarray) -> None:
        """filterpy prediction with the given transition ``F`` and process noise ``Q``."""
        self.kf.predict(F=F, Q=Q)

    def update(self, z: np.ndarray, R: np.ndarray) -> None:
        """filterpy update with position ``z`` (m) of covariance ``R`` (m^2)."""
        self.kf.update(np.asarray(z, dtype=float).reshape(DIM_Z, 1), R=R)

    # --- life cycle --------------------------------------------------------------------------
    @property
    def confirmed(self) -> bool:
        """Not rejected, and enough confident hits or both sensors have seen the track."""
        return not self.rejected and (self.strong_hits >= self._params.confirm_hits
                                      or (self.sources & BOTH_SOURCES) == BOTH_SOURCES)

    @property
    def max_age(self) -> float:
        """How long the track may go without a detection before it is deleted, s.

        ``tentative_max_age`` while not confirmed; the longer of ``static_max_age`` and ``max_age``
        while confirmed and static (a
        standing person's prediction stays where they stand, so it can coast through a blind spot);
        ``max_age`` while confirmed and moving (a walker's prediction soon leaves them).
        """
        p = self._params
        if not self.confirmed:
            return p.tentative_max_age
        return max(p.static_max_age, p.max_age) if self.is_static else p.max_age

    @property
    def confidence(self) -> float:
        """Running mean of detection confidences, lowered by consecutive camera misses, 0..1."""
        limit = self._params.camera_miss_limit
        if self.rejected:
            return 0.0
        if limit <= 0:
            return self._confidence
        return self._confidence * max(1.0 - self.camera_misses / limit, 0.0)

    def record_hit(self, stamp: float, source: int, confidence: float,
                   speed: Optional[float] = None) -> None:
        """Bookkeeping after the filter was updated with a detection of ``source`` at ``stamp``.

        ``speed`` (m/s), the filtered speed after the update when the caller has it, also updates
        the static flag (:meth:`update_motion_state`).
        """
        self.hits += 1
        self.strong_hits += int(confidence >= self._params.confirm_min_confidence)
        self.misses = 0
        self.last_hit = float(stamp)
        self.sources |= int(source)
        if source == SOURCE_CAMERA:
            self.camera_misses = 0
            self.rejected = False
        a = self._params.confidence_smoothing
        self._confidence = (1.0 - a) * self._confidence + a * min(max(float(confidence), 0.0), 1.0)
        if speed is not None:
            self.update_motion_state(speed)

    def record_miss(self) -> None:
        """A sensor that should have seen the track did not."""
        self.misses += 1

    def record_camera_miss(self) -> bool:
        """The camera looked at the track's position and saw nobody there.

        Only counts for tracks the camera has never confirmed (the false-positive correction
        targets LiDAR-only tracks; a person the camera once saw may simply have turned away).

        Returns
        -------
        bool
            True when this miss made the track rejected (see the module docstring).
        """
        self.record_miss()
        if self.sources & SOURCE_CAMERA or self.rejected:
            return False
        self.camera_misses += 1
        limit = self._params.camera_miss_limit
        self.rejected = limit > 0 and self.camera_misses >= limit
        return self.rejected

    def update_motion_state(self, speed: Optional[float] = None) -> None:
        """Static/moving flag with hysteresis from ``speed`` (m/s; default: the filter's speed)."""
        if speed is None:
            speed = math.hypot(self.kf.x[2, 0], self.kf.x[3, 0])
        if self.is_static and speed > self._params.static_speed_exit:
            self.is_static = False
        elif not self.is_static and speed < self._params.static_speed_enter:
            self.is_static = True

    def deletion_reason(self, stamp: float, pos_std: Optional[float] = None) -> Optional[str]:
        """Why the track should die at ``stamp`` (s), or None when it lives on.

        ``pos_std`` (m) is :func:`position_std` of the current covariance when already known.
        """
        if stamp - self.last_hit > self.max_age:
            return DELETED_MAX_AGE
        if (position_std(self.kf.P) if pos_std is None else pos_std) > self._params.max_position_std:
            return DELETED_COVARIANCE
        return None

    def snapshot(self, stamp: float, x: Optional[np.ndarray] = None,
                 P: Optional[np.ndarray] = None) -> TrackState:
        """Immutable copy of the track at ``stamp`` (optionally with a predicted ``x``, ``P``)."""
        return TrackState(
            track_id=self.track_id, stamp=float(stamp),
            state=self.x if x is None else np.array(x, dtype=float),
            covariance=self.kf.P.copy() if P is None else np.array(P, dtype=float),
            confidence=self.confidence, sources=self.sources, is_static=self.is_static,
            confirmed=self.confirmed, hits=self.hits, age=float(stamp) - self.created)


def position_std(P: np.ndarray) -> np.ndarray:
    """Standard deviation along the most uncertain horizontal axis, m.

    Parameters
    ----------
    P : np.ndarray, shape (..., 4, 4) or (..., 2, 2)
        Covariance(s); the largest eigenvalue of the (x, y) block is taken in closed form.

    Returns
    -------
    float or np.ndarray of shape (...)
    """
    a, b, d = P[..., 0, 0], P[..., 0, 1], P[..., 1, 1]
    return np.sqrt(0.5 * (a + d) + np.sqrt(0.25 * (a - d) ** 2 + b * b))
