"""The two Kalman banks directly: the same predict/update on the same rows, and one per backend name."""
import numpy as np
import pytest

from human_tracker.core.kalman_bank import KALMAN_BANKS, FilterpyKalmanBank, NumpyKalmanBank, kalman_bank
from human_tracker.core.motion_model import process_noise
from human_tracker.core.track import Track
from human_tracker.core.tracker_params import KALMAN_BACKENDS, TrackerParams


def test_one_bank_per_backend_name():
    assert set(KALMAN_BANKS) == set(KALMAN_BACKENDS)
    assert isinstance(kalman_bank("numpy"), NumpyKalmanBank)
    assert isinstance(kalman_bank("filterpy"), FilterpyKalmanBank)
    assert NumpyKalmanBank.reuses_filters and not FilterpyKalmanBank.reuses_filters


def rows(seed):
    """Three tracks on stacked storage, as the tracker keeps them."""
    rng = np.random.default_rng(seed)
    params = TrackerParams()
    X, P = np.zeros((3, 4)), np.zeros((3, 4, 4))
    tracks = []
    for i in range(3):
        t = Track(i + 1, rng.normal(0.0, 2.0, 2), np.eye(2) * 0.01, 0.0, 0, 0.9, params)
        t.use_storage(X[i], P[i])
        tracks.append(t)
    return tracks, X, P


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_numpy_and_filterpy_banks_agree_on_predict_and_update(seed):
    results = []
    for bank in (NumpyKalmanBank(), FilterpyKalmanBank()):
        tracks, X, P = rows(seed)
        rng = np.random.default_rng(seed + 10)
        for _ in range(5):
            dt = float(rng.uniform(0.02, 0.2))
            bank.predict(tracks, X, P, dt, process_noise(dt, 1.0))
            ti, di = np.array([2, 0]), np.array([0, 1])
            z = X[[2, 0], :2] + rng.normal(0.0, 0.1, (2, 2))
            R_each = np.array([np.eye(2) * 0.02, np.eye(2) * 0.05])
            new = bank.update(tracks, X, P, ti, di, z, np.eye(2) * 0.0144, R_each if dt > 0.1 else None, None)
            np.testing.assert_allclose(new, X[ti])
        for i, t in enumerate(tracks):                   # the filters still hold views of the rows
            np.testing.assert_allclose(t.kf.x.ravel(), X[i])
        results.append((X.copy(), P.copy()))
    np.testing.assert_allclose(results[0][0], results[1][0], atol=1e-9)
    np.testing.assert_allclose(results[0][1], results[1][1], atol=1e-9)
    assert np.abs(results[0][0] - rows(seed)[1]).max() > 1e-3   # something happened
