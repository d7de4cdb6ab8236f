"""Constant-velocity motion model of a walking person and the Kalman algebra the tracker runs on it.

State ``x = [x, y, vx, vy]`` (m, m, m/s, m/s) in the tracker's fixed frame; the measurement is the
position, ``H = [I 0]``. Process noise is the discretised continuous white-acceleration model
(acceleration spectral density ``sigma_a**2`` in m^2/s^4 per axis), so the filter runs at any
``dt`` — asynchronous sensors each predict to their own stamp.

The ``*_many`` functions apply the same algebra to a stack of tracks at once (leading axis = track)
because per-track numpy calls dominate the tracker's time; they compute exactly what filterpy's
``KalmanFilter.predict`` / ``update`` compute (filterpy uses the Joseph form; for the optimal gain it is
the same covariance), which the unit tests check. :func:`predict_in_place` is the tracker's fast
path: for small stacks (tens of tracks) the cost is the number of numpy calls, not arithmetic, so
``F P F^T`` becomes one product of the flattened covariances with ``(F kron F)^T``.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

#: Dimension of the state [x, y, vx, vy] and of the measurement [x, y].
DIM_X = 4
DIM_Z = 2

#: Measurement matrix: detectors measure position only.
H = np.hstack([np.eye(DIM_Z), np.zeros((DIM_Z, DIM_Z))])

# F(dt) = I + dt E, so F kron F = I + dt (E kron I + I kron E) + dt^2 (E kron E); stored transposed
# for row vectors: vec(F P F^T) = vec(P) @ (F kron F)^T with vec = row-major flattening.
_E = np.zeros((DIM_X, DIM_X))
_E[0, 2] = _E[1, 3] = 1.0
_KRON_0 = np.eye(DIM_X * DIM_X)
_KRON_1 = (np.kron(_E, np.eye(DIM_X)) + np.kron(np.eye(DIM_X), _E)).T
_KRON_2 = np.kron(_E, _E).T
#: Row-major positions and signs of the adjugate of [[a, b], [c, d]], i.e. [[d, -b], [-c, a]].
_ADJUGATE = np.array([3, 1, 2, 0])
_ADJUGATE_SIGN = np.array([1.0, -1.0, -1.0, 1.0])


def transition_matrix(dt: float) -> np.ndarray:
    """Constant-velocity state transition ``F(dt)`` (4x4).

    Parameters
    ----------
    dt : float
        Prediction interval in s (>= 0).
    """
    F = np.eye(DIM_X)
    F[0, 2] = F[1, 3] = dt
    return F


def process_noise(dt: float, sigma_a: float) -> np.ndarray:
    """White-acceleration process noise ``Q(dt)`` (4x4) for state [x, y, vx, vy].

    Per axis ``Q = sigma_a^2 * [[dt^3/3, dt^2/2], [dt^2/2, dt]]`` (continuous white noise
    acceleration integrated over ``dt``), the two axes independent.

    Parameters
    ----------
    dt : float
        Prediction interval in s (>= 0).
    sigma_a : float
        Acceleration noise density in m/s^2 / sqrt(Hz) (square root of the spectral density).
    """
    q = sigma_a * sigma_a
    Q = np.zeros((DIM_X, DIM_X))
    Q[0, 0] = Q[1, 1] = q * dt ** 3 / 3.0
    Q[0, 2] = Q[2, 0] = Q[1, 3] = Q[3, 1] = q * dt ** 2 / 2.0
    Q[2, 2] = Q[3, 3] = q * dt
    return Q


def predict_many(x: np.ndarray, P: np.ndarray, F: np.ndarray, Q: np.ndarray) -> tuple:
    """Kalman prediction of a stack of tracks sharing ``F`` and ``Q``.

    Parameters
    ----------
    x : np.ndarray, shape (N, 4)
        States.
    P : np.ndarray, shape (N, 4, 4)
        Covariances.
    F, Q : np.ndarray, shape (4, 4)

    Returns
    -------
    (x, P) : predicted states (N, 4) and covariances (N, 4, 4); the inputs are not modified.
    """
    return x @ F.T, F @ P @ F.T + Q


def predict_in_place(x: np.ndarray, P: np.ndarray, dt: float, Q: np.ndarray) -> None:
    """Constant-velocity prediction of a stack of tracks by ``dt``, overwriting ``x`` and ``P``.

    Same result as :func:`predict_many` with ``F = transition_matrix(dt)`` (to rounding), in a
    handful of numpy calls whatever the number of tracks.

    Parameters
    ----------
    x : np.ndarray, shape (N, 4)
        States, updated in place.
    P : np.ndarray, shape (N, 4, 4)
        Covariances, updated in place; each 4x4 must be C-contiguous (rows of a bigger stack are
        fine), else ``ValueError`` (writing through a copy would lose the update).
    dt : float
        Prediction interval in s.
    Q : np.ndarray, shape (4, 4)
        Process noise for ``dt`` (:func:`process_noise`).
    """
    flat = np.reshape(P, (len(P), DIM_X * DIM_X), copy=False)
    flat[...] = flat @ (_KRON_0 + dt * _KRON_1 + (dt * dt) * _KRON_2)
    flat += Q.reshape(DIM_X * DIM_X)
    x[:, :DIM_Z] += dt * x[:, DIM_Z:]


def inverse_2x2(S: np.ndarray) -> np.ndarray:
    """Inverses of a stack of 2x2 matrices in closed form (adjugate / determinant).

    Parameters
    ----------
    S : np.ndarray, shape (N, 2, 2)
        Matrices, e.g. innovation covariances in m^2.

    Returns
    -------
    np.ndarray, shape (N, 2, 2)
        ``S^-1``; a singular matrix gives inf/NaN entries (never an exception).
    """
    flat = S.reshape(-1, 4)
    det = flat[:, 0] * flat[:, 3] - flat[:, 1] * flat[:, 2]
    with np.errstate(divide="ignore", invalid="ignore"):
        return (flat[:, _ADJUGATE] * (_ADJUGATE_SIGN / det[:, None])).reshape(S.shape)


def innovation_covariances(P: np.ndarray, R: np.ndarray) -> np.ndarray:
    """``S = H P H^T + R`` for a stack of covariances.

    Parameters
    ----------
    P : np.ndarray, shape (N, 4, 4)
    R : np.ndarray, shape (2, 2) or (N, 2, 2)
        Measurement noise in m^2.

    Returns
    -------
    np.ndarray, shape (N, 2, 2)
    """
    return P[:, :DIM_Z, :DIM_Z] + R


def update_many(x: np.ndarray, P: np.ndarray, z: np.ndarray, R: np.ndarray,
                S_inv: Optional[np.ndarray] = None) -> tuple:
    """Kalman update of a stack of tracks, each with its own position measurement.

    Exploits ``H = [I 0]``: ``P H^T`` is ``P[:, :, :2]`` and ``H P`` is ``P[:, :2, :]``. The
    covariance update ``P - K H P`` equals filterpy's Joseph form for the optimal gain (the unit
    tests compare both to 1e-12).

    Parameters
    ----------
    x : np.ndarray, shape (N, 4)
    P : np.ndarray, shape (N, 4, 4)
    z : np.ndarray, shape (N, 2)
        Measured positions in m.
    R : np.ndarray, shape (N, 2, 2) or (2, 2)
        Measurement covariances in m^2.
    S_inv : np.ndarray, shape (N, 2, 2), optional
        ``(H P H^T + R)^-1`` when already known (the tracker has it from gating); computed from
        ``P`` and ``R`` otherwise.

    Returns
    -------
    (x, P) : updated states and covariances; the inputs are not modified.
    """
    if S_inv is None:
        S_inv = inverse_2x2(innovation_covariances(P, R))
    K = P[:, :, :DIM_Z] @ S_inv                             # P H^T S^-1, (N, 4, 2)
    innovation = (z - x[:, :DIM_Z])[:, :, None]
    x_new = x + (K @ innovation)[:, :, 0]
    P_new = P - K @ P[:, :DIM_Z, :]
    return x_new, 0.5 * (P_new + np.swapaxes(P_new, 1, 2))
