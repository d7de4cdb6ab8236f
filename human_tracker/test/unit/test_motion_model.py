"""Constant-velocity model and the vectorised Kalman algebra against hand-computed values and filterpy."""
import numpy as np
import pytest
from filterpy.common import Q_continuous_white_noise
from filterpy.kalman import KalmanFilter

from human_tracker.core.motion_model import (H, innovation_covariances, inverse_2x2,
                                             predict_in_place, predict_many, process_noise,
                                             transition_matrix, update_many)


def test_transition_matrix_moves_position_by_velocity_times_dt():
    F = transition_matrix(0.25)
    x = np.array([1.0, 2.0, 0.8, -0.4])
    np.testing.assert_allclose(F @ x, [1.2, 1.9, 0.8, -0.4])


def test_process_noise_matches_hand_computed_white_acceleration_formula():
    # dt = 0.5 s, sigma_a = 2 m/s^2 -> q = 4: dt^3/3*q = 1/6, dt^2/2*q = 0.5, dt*q = 2.
    Q = process_noise(0.5, 2.0)
    expected = np.array([[1 / 6, 0, 0.5, 0], [0, 1 / 6, 0, 0.5], [0.5, 0, 2.0, 0], [0, 0.5, 0, 2.0]])
    np.testing.assert_allclose(Q, expected, atol=1e-12)
    np.testing.assert_allclose(
        Q, Q_continuous_white_noise(dim=2, dt=0.5, spectral_density=4.0, block_size=2,
                                    order_by_dim=False), atol=1e-12)


def test_process_noise_is_zero_for_zero_dt():
    np.testing.assert_array_equal(process_noise(0.0, 1.5), np.zeros((4, 4)))


def test_measurement_matrix_selects_position():
    np.testing.assert_array_equal(H @ np.array([3.0, 4.0, 5.0, 6.0]), [3.0, 4.0])


def test_predict_then_update_matches_manual_numpy_and_filterpy():
    dt, sigma_a = 0.1, 1.0
    x0 = np.array([1.0, -1.0, 0.5, 0.2])
    P0 = np.diag([0.04, 0.04, 1.0, 1.0])
    z = np.array([1.08, -0.95])
    R = np.eye(2) * 0.01
    F, Q = transition_matrix(dt), process_noise(dt, sigma_a)

    # Manual textbook computation.
    xp = F @ x0
    Pp = F @ P0 @ F.T + Q
    S = H @ Pp @ H.T + R
    K = Pp @ H.T @ np.linalg.inv(S)
    xu = xp + K @ (z - H @ xp)
    Pu = (np.eye(4) - K @ H) @ Pp

    Xp, Pp_many = predict_many(x0[None], P0[None], F, Q)
    np.testing.assert_allclose(Xp[0], xp)
    np.testing.assert_allclose(Pp_many[0], Pp)
    Xu, Pu_many = update_many(Xp, Pp_many, z[None], R[None])
    np.testing.assert_allclose(Xu[0], xu, atol=1e-12)
    np.testing.assert_allclose(Pu_many[0], Pu, atol=1e-12)

    kf = KalmanFilter(dim_x=4, dim_z=2)
    kf.x, kf.P, kf.H = x0.reshape(4, 1).copy(), P0.copy(), H.copy()
    kf.predict(F=F, Q=Q)
    kf.update(z.reshape(2, 1), R=R)
    np.testing.assert_allclose(kf.x[:, 0], Xu[0], atol=1e-12)
    np.testing.assert_allclose(kf.P, Pu_many[0], atol=1e-12)


def test_update_many_treats_each_track_with_its_own_measurement():
    X = np.array([[0.0, 0.0, 0.0, 0.0], [5.0, 5.0, 1.0, 0.0]])
    P = np.stack([np.eye(4), np.eye(4) * 2.0])
    z = np.array([[1.0, 0.0], [5.0, 6.0]])
    R = np.eye(2)
    Xu, _ = update_many(X, P, z, R)
    # Gain on position is P/(P+R): 1/2 for the first track, 2/3 for the second.
    np.testing.assert_allclose(Xu[0, :2], [0.5, 0.0])
    np.testing.assert_allclose(Xu[1, :2], [5.0, 5.0 + 2.0 / 3.0])


def test_innovation_covariance_adds_measurement_noise_to_position_block():
    P = np.arange(16.0).reshape(1, 4, 4)
    S = innovation_covariances(P, np.eye(2))
    np.testing.assert_array_equal(S[0], [[1.0, 1.0], [4.0, 6.0]])


@pytest.mark.parametrize("dt", [0.0, 0.05, 1.0])
def test_predicted_covariance_stays_symmetric(dt):
    P = np.diag([0.1, 0.2, 0.5, 0.7])[None]
    _, Pp = predict_many(np.zeros((1, 4)), P, transition_matrix(dt), process_noise(dt, 0.8))
    np.testing.assert_allclose(Pp[0], Pp[0].T)


def random_states(n, seed=0):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, 4, 4))
    return rng.normal(size=(n, 4)), A @ np.swapaxes(A, 1, 2) + 0.1 * np.eye(4)


@pytest.mark.parametrize("dt", [0.0, 0.03, 0.1, 2.0])
def test_in_place_prediction_equals_f_p_ft_plus_q(dt):
    X, P = random_states(9)
    Q = process_noise(dt, 0.7)
    X_ref, P_ref = predict_many(X, P, transition_matrix(dt), Q)
    X_view, P_view = X, P                      # the arrays are overwritten, not rebound
    predict_in_place(X, P, dt, Q)
    assert X is X_view and P is P_view
    np.testing.assert_allclose(X, X_ref, atol=1e-12)
    np.testing.assert_allclose(P, P_ref, atol=1e-12)


def test_in_place_prediction_works_on_strided_rows_and_refuses_transposed_matrices():
    X, P = random_states(6)
    Q = process_noise(0.1, 1.0)
    X_ref, P_ref = predict_many(X[::2], P[::2], transition_matrix(0.1), Q)
    predict_in_place(X[::2], P[::2], 0.1, Q)                 # every other row, in place
    np.testing.assert_allclose(P[::2], P_ref, atol=1e-12)
    np.testing.assert_allclose(X[::2], X_ref, atol=1e-12)
    with pytest.raises(ValueError):                          # a copy would be needed
        predict_in_place(X, np.swapaxes(P, 1, 2), 0.1, Q)


def test_closed_form_2x2_inverse_matches_linalg_and_survives_singular_matrices():
    _, P = random_states(5, seed=3)
    S = P[:, :2, :2] + np.array([[0.01, 0.002], [0.002, 0.02]])
    np.testing.assert_allclose(inverse_2x2(S), np.linalg.inv(S), rtol=1e-12)
    singular = inverse_2x2(np.zeros((1, 2, 2)))
    assert not np.isfinite(singular).any()


def test_update_with_precomputed_inverse_innovation_equals_update_without():
    X, P = random_states(4, seed=5)
    z = np.random.default_rng(1).normal(size=(4, 2))
    R = np.eye(2) * 0.04
    S_inv = np.linalg.inv(innovation_covariances(P, R))
    for a, b in zip(update_many(X, P, z, R), update_many(X, P, z, R, S_inv=S_inv)):
        np.testing.assert_allclose(a, b, atol=1e-12)
