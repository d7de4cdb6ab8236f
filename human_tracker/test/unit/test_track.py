"""Life cycle of a single track: confirmation, confidence, static hysteresis, deletion reasons."""
import numpy as np

from human_tracker.core.track import DELETED_COVARIANCE, DELETED_MAX_AGE, Track, position_std
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR

R = np.eye(2) * 0.01


def make_track(params=TrackerParams(), source=SOURCE_LIDAR, confidence=0.8):
    return Track(7, np.array([1.0, 2.0]), R, 10.0, source, confidence, params)


def test_new_track_holds_detection_in_filterpy_kalman_filter():
    t = make_track()
    assert type(t.kf).__name__ == "KalmanFilter"
    np.testing.assert_allclose(t.x, [1.0, 2.0, 0.0, 0.0])
    np.testing.assert_allclose(t.P[:2, :2], R)
    np.testing.assert_allclose(np.diag(t.P)[2:], [1.0, 1.0])
    assert t.track_id == 7 and t.sources == SOURCE_LIDAR and not t.confirmed


def test_tentative_track_is_confirmed_after_n_hits():
    t = make_track(TrackerParams(confirm_hits=3))
    t.record_hit(10.1, SOURCE_LIDAR, 0.8)
    assert not t.confirmed
    t.record_hit(10.2, SOURCE_LIDAR, 0.8)
    assert t.confirmed and t.hits == 3


def test_lidar_and_camera_together_confirm_at_once():
    t = make_track(TrackerParams(confirm_hits=10))
    t.record_hit(10.05, SOURCE_CAMERA, 0.9)
    assert t.confirmed
    assert t.sources == SOURCE_LIDAR | SOURCE_CAMERA


def test_confidence_is_running_mean_of_detection_confidences():
    t = make_track(TrackerParams(confidence_smoothing=0.5), confidence=0.4)
    t.record_hit(10.1, SOURCE_LIDAR, 1.0)
    assert abs(t.confidence - 0.7) < 1e-12


def test_camera_misses_lower_confidence_and_reject_lidar_only_track():
    t = make_track(TrackerParams(camera_miss_limit=4, confirm_hits=2), confidence=0.8)
    t.record_hit(10.1, SOURCE_LIDAR, 0.8)
    assert t.confirmed
    for expected in (0.6, 0.4, 0.2):
        assert not t.record_camera_miss()
        assert abs(t.confidence - expected) < 1e-12
        assert t.confirmed
    assert t.record_camera_miss()
    assert t.rejected and not t.confirmed and t.confidence == 0.0
    assert not t.record_camera_miss()            # rejected once, not again


def test_rejected_track_dies_like_a_tentative_one():
    t = make_track(TrackerParams(camera_miss_limit=1, confirm_hits=1, max_age=1.0,
                                 tentative_max_age=0.5))
    t.record_camera_miss()
    assert t.deletion_reason(10.4) is None
    assert t.deletion_reason(10.6) == DELETED_MAX_AGE


def test_camera_hit_resets_camera_misses_and_restores_rejected_track():
    t = make_track(TrackerParams(camera_miss_limit=2, confirm_hits=2), confidence=0.8)
    t.record_camera_miss()
    t.record_camera_miss()
    assert t.rejected
    t.record_hit(10.1, SOURCE_CAMERA, 0.8)
    assert t.camera_misses == 0 and not t.rejected and t.confirmed


def test_tentative_and_confirmed_tracks_expire_after_their_max_age():
    params = TrackerParams(max_age=1.0, tentative_max_age=0.5, confirm_hits=2, static_max_age=1.0)
    t = make_track(params)
    assert t.deletion_reason(10.5) is None
    assert t.deletion_reason(10.51) == DELETED_MAX_AGE
    t.record_hit(10.0, SOURCE_LIDAR, 0.8)
    assert t.deletion_reason(10.9) is None
    assert t.deletion_reason(11.01) == DELETED_MAX_AGE


def test_track_with_grown_covariance_is_deleted():
    t = make_track(TrackerParams(max_position_std=0.5))
    P = t.P.copy()
    P[1, 1] = 0.36
    t.set_state(t.x, P)
    assert abs(position_std(t.P) - 0.6) < 1e-12
    assert t.deletion_reason(10.0) == DELETED_COVARIANCE


def test_is_static_has_hysteresis():
    t = make_track(TrackerParams(static_speed_enter=0.15, static_speed_exit=0.3))
    assert t.is_static

    def set_speed(v):
        t.set_state(np.array([1.0, 2.0, v, 0.0]), t.P)
        t.update_motion_state()
        return t.is_static

    assert set_speed(0.25)          # between thresholds: stays static
    assert not set_speed(0.35)      # above exit: moving
    assert not set_speed(0.2)       # between thresholds: stays moving
    assert set_speed(0.1)           # below enter: static again


def test_snapshot_is_a_copy_with_age():
    t = make_track()
    s = t.snapshot(12.5)
    s.state[0] = 99.0
    assert t.x[0] == 1.0
    np.testing.assert_allclose(s.position, [99.0, 2.0])
    assert s.age == 2.5


def test_hit_with_speed_updates_the_static_flag():
    t = make_track(TrackerParams(static_speed_enter=0.15, static_speed_exit=0.3))
    t.record_hit(10.1, SOURCE_LIDAR, 0.8, speed=0.5)
    assert not t.is_static
    t.record_hit(10.2, SOURCE_LIDAR, 0.8)           # no speed given: flag unchanged
    assert not t.is_static
    t.record_hit(10.3, SOURCE_LIDAR, 0.8, speed=0.1)
    assert t.is_static


def test_track_reusing_a_filter_starts_from_its_own_detection():
    old = make_track()
    old.set_state(np.array([5.0, 5.0, 1.0, 1.0]), np.eye(4) * 3.0)
    new = Track(8, np.array([-1.0, 0.5]), R, 11.0, SOURCE_CAMERA, 0.9, TrackerParams(), kf=old.kf)
    assert new.kf is old.kf
    np.testing.assert_array_equal(new.x, [-1.0, 0.5, 0.0, 0.0])
    np.testing.assert_array_equal(new.P[:2, :2], R)
    assert new.hits == 1 and new.sources == SOURCE_CAMERA


def test_weak_hits_update_but_do_not_confirm():
    params = TrackerParams(confirm_hits=3, confirm_min_confidence=0.45)
    t = make_track(params, confidence=0.4)                  # a lone leg: half its leg probability
    for k in range(5):
        t.record_hit(10.1 + 0.1 * k, SOURCE_LIDAR, 0.4)
    assert t.hits == 6 and t.strong_hits == 0 and not t.confirmed
    t.record_hit(10.7, SOURCE_LIDAR, 0.95)                  # paired legs
    t.record_hit(10.8, SOURCE_LIDAR, 0.45)                  # a lone leg of probability 0.9
    assert t.strong_hits == 2 and not t.confirmed
    t.record_hit(10.9, SOURCE_LIDAR, 0.9)
    assert t.confirmed


def test_confirmed_static_track_coasts_longer_than_a_moving_one():
    params = TrackerParams(confirm_hits=1, confirm_min_confidence=0.0, max_age=1.0,
                           static_max_age=2.0)
    t = make_track(params)
    assert t.is_static and t.max_age == 2.0
    assert t.deletion_reason(11.9) is None and t.deletion_reason(12.01) == DELETED_MAX_AGE
    t.update_motion_state(1.0)                              # walking
    assert not t.is_static and t.max_age == 1.0 and t.deletion_reason(11.01) == DELETED_MAX_AGE
    # static_max_age shorter than max_age never shortens a static track's life
    assert make_track(TrackerParams(confirm_hits=1, max_age=1.0, static_max_age=0.5)).max_age == 1.0
    # an unconfirmed (tentative) track keeps tentative_max_age whether static or not
    assert make_track(TrackerParams(confirm_hits=3, tentative_max_age=0.5)).max_age == 0.5
