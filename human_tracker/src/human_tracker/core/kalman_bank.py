"""The two Kalman backends of the tracker, each behind one interface (chosen by ``kalman_backend``).

Both work on the tracker's stacked state rows ``X`` (N, 4) and ``P`` (N, 4, 4), row i being track
i, whose ``filterpy.kalman.KalmanFilter`` holds views of its row:

* :class:`NumpyKalmanBank` (default): predict and update vectorised over all tracks, in place.
* :class:`FilterpyKalmanBank`: ``KalmanFilter.predict(F, Q)`` / ``update(z, R)`` per track (the
  paper's filterpy calls; about 3.6x slower with 20 people, ``bench/bench_fusion.py``); filterpy
  rebinds the filter's arrays, so each call is followed by putting the rows back.

A unit test runs both on the same batches and gets the same states and covariances (1e-9).
"""
from __future__ import annotations

from typing import Dict, List, Optional, Type

import numpy as np

from human_tracker.core.motion_model import predict_in_place, transition_matrix, update_many
from human_tracker.core.track import Track


class NumpyKalmanBank:
    """Vectorised in-place predict/update over the stacked rows (the filters' own state)."""

    #: The KalmanFilter of a deleted track may serve a new one (only its x, P were ever written).
    reuses_filters = True

    def predict(self, tracks: List[Track], X: np.ndarray, P: np.ndarray, dt: float, Q: np.ndarray) -> None:
        """Predict every row by ``dt`` s with process noise ``Q``."""
        predict_in_place(X, P, dt, Q)

    def update(self, tracks: List[Track], X: np.ndarray, P: np.ndarray, ti: np.ndarray, di: np.ndarray,
               z: np.ndarray, R_batch: np.ndarray, R_each: Optional[np.ndarray],
               S_inv: Optional[np.ndarray]) -> np.ndarray:
        """Update rows ``ti`` with detections ``di`` (R: ``R_each[di]`` or the batch's); the new states."""
        R = R_batch if R_each is None else R_each[di]
        X[ti], P[ti] = x_new, _ = update_many(X[ti], P[ti], z[di], R, None if S_inv is None else S_inv[ti])
        return x_new


class FilterpyKalmanBank:
    """filterpy's own predict/update per track, the rows put back into the storage after each call."""

    reuses_filters = False

    def predict(self, tracks: List[Track], X: np.ndarray, P: np.ndarray, dt: float, Q: np.ndarray) -> None:
        F = transition_matrix(dt)
        for i, t in enumerate(tracks):
            t.predict(F, Q)                      # filterpy rebinds kf.x / kf.P ...
            t.use_storage(X[i], P[i])            # ... so put them back into the rows

    def update(self, tracks: List[Track], X: np.ndarray, P: np.ndarray, ti: np.ndarray, di: np.ndarray,
               z: np.ndarray, R_batch: np.ndarray, R_each: Optional[np.ndarray],
               S_inv: Optional[np.ndarray]) -> np.ndarray:
        for t, d in zip(ti.tolist(), di.tolist()):
            tracks[t].update(z[d], R_batch if R_each is None else R_each[d])
            tracks[t].use_storage(X[t], P[t])
        return X[ti]


#: ``kalman_backend`` value -> bank class.
KALMAN_BANKS: Dict[str, Type] = {"numpy": NumpyKalmanBank, "filterpy": FilterpyKalmanBank}


def kalman_bank(backend: str):
    """The bank of ``kalman_backend`` ``backend`` (a validated TrackerParams value)."""
    return KALMAN_BANKS[backend]()
