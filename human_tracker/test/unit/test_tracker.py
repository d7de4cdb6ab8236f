"""Asynchronous fusion tracker: life cycle, false-positive correction, crossings, time handling."""
import math

import numpy as np
import pytest

from human_tracker.core.track import DELETED_MAX_AGE
from human_tracker.core.tracker import (REJECTED_INVALID_STAMP, REJECTED_OUT_OF_ORDER,
                                        RESET_CLOCK_JUMP, CameraView, Tracker)
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch

IMMEDIATE = dict(reorder_window=0.0)


def batch(stamp, source, *positions, confidence=0.9, cov=None):
    cov = np.eye(2) * 0.01 if cov is None else cov
    return DetectionBatch(stamp=stamp, frame_id="odom", source=source, detections=[
        Detection(position=[p[0], p[1], 0.0], covariance=cov, confidence=confidence, source=source)
        for p in positions])


def lidar(stamp, *positions, **kw):
    return batch(stamp, SOURCE_LIDAR, *positions, **kw)


def camera(stamp, *positions, **kw):
    return batch(stamp, SOURCE_CAMERA, *positions, **kw)


#: Camera at the origin looking along +x.
VIEW = CameraView(origin=(0.0, 0.0), yaw=0.0, half_fov=math.radians(30.0), min_range=0.5,
                  max_range=5.0)


def test_camera_view_contains_points_inside_fov_and_range_only():
    inside = VIEW.contains(np.array([[2.0, 0.5], [4.9, 0.0], [2.0, 2.0], [0.3, 0.0], [6.0, 0.0],
                                     [-2.0, 0.0]]))
    assert inside.tolist() == [True, True, False, False, False, False]


def test_camera_view_from_optical_frame_points_along_optical_axis():
    # Optical frame of a camera looking along fixed-frame +y: z_opt = +y, x_opt = +x, y_opt = -z.
    rot = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
    params = TrackerParams(camera_hfov_deg=60.0, camera_fov_margin_deg=5.0)
    view = CameraView.from_optical_frame(rot, np.array([1.0, 2.0, 0.5]), params)
    assert abs(view.yaw - math.pi / 2) < 1e-12
    assert abs(view.half_fov - math.radians(25.0)) < 1e-12
    assert view.contains(np.array([[1.0, 4.0], [3.0, 2.0]])).tolist() == [True, False]


def test_tentative_track_is_confirmed_after_n_lidar_hits():
    tr = Tracker(TrackerParams(confirm_hits=3, **IMMEDIATE))
    for k in range(3):
        assert tr.confirmed() == [] or k == 2
        tr.submit(lidar(0.1 * k, (2.0, 0.0)))
    people = tr.confirmed()
    assert len(people) == 1 and people[0].hits == 3
    np.testing.assert_allclose(people[0].position, [2.0, 0.0], atol=1e-6)


def test_lidar_and_camera_agreeing_confirm_immediately():
    tr = Tracker(TrackerParams(confirm_hits=5, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    assert tr.confirmed() == []
    result = tr.submit(camera(0.03, (2.05, 0.02)), VIEW)[0]
    assert result.matched == 1 and result.created == ()
    people = tr.confirmed()
    assert len(people) == 1 and people[0].sources == SOURCE_LIDAR | SOURCE_CAMERA


def test_camera_detection_outside_gate_starts_its_own_track():
    tr = Tracker(TrackerParams(confirm_hits=5, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    result = tr.submit(camera(0.03, (3.5, 0.0)), VIEW)[0]
    assert result.matched == 0 and len(result.created) == 1
    assert tr.confirmed() == []


def test_track_is_deleted_after_max_age_without_detections():
    tr = Tracker(TrackerParams(confirm_hits=2, max_age=1.0, static_max_age=1.0, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    tr.submit(lidar(0.1, (2.0, 0.0)))
    assert len(tr.confirmed()) == 1
    tr.submit(lidar(1.0))
    assert len(tr.confirmed()) == 1
    result = tr.submit(lidar(1.2))[0]
    assert result.deleted == ((1, DELETED_MAX_AGE),)
    assert tr.confirmed() == [] and tr.stats["deleted_max_age"] == 1


def test_empty_batches_count_misses_but_keep_the_track_within_max_age():
    tr = Tracker(TrackerParams(confirm_hits=1, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    for k in range(1, 4):
        tr.submit(lidar(0.1 * k))
    assert tr.tracks[0].misses == 3
    assert len(tr.confirmed()) == 1


def test_confirmed_snapshot_predicts_forward_and_drops_expired_tracks():
    tr = Tracker(TrackerParams(confirm_hits=1, max_age=1.0, **IMMEDIATE))
    for k in range(6):
        tr.submit(lidar(0.1 * k, (1.0 + 0.1 * k, 0.0)))     # 1 m/s along x
    now = tr.time
    ahead = tr.confirmed(now + 0.5)[0]
    assert ahead.stamp == now + 0.5
    assert ahead.position[0] > tr.confirmed()[0].position[0] + 0.3
    assert tr.tracks[0].x[0] == tr.confirmed()[0].position[0]     # tracker state unchanged
    assert tr.confirmed(now + 1.5) == []


def test_walking_person_gets_velocity_and_is_not_static():
    tr = Tracker(TrackerParams(confirm_hits=3, **IMMEDIATE))
    for k in range(30):
        t = 0.1 * k
        tr.submit(lidar(t, (1.0 + 0.8 * t, 2.0 - 0.4 * t)))
    p = tr.confirmed()[0]
    np.testing.assert_allclose(p.velocity, [0.8, -0.4], atol=0.05)
    assert not p.is_static


def test_standing_person_is_static():
    rng = np.random.default_rng(3)
    tr = Tracker(TrackerParams(confirm_hits=3, **IMMEDIATE))
    for k in range(30):
        tr.submit(lidar(0.1 * k, (2.0, 1.0) + rng.normal(0.0, 0.03, 2)))
    assert tr.confirmed()[0].is_static


def test_lidar_only_track_in_camera_view_is_rejected_after_repeated_camera_misses():
    tr = Tracker(TrackerParams(confirm_hits=2, camera_miss_limit=3, tentative_max_age=0.5,
                               **IMMEDIATE))
    confidences, rejected, reported = [], [], []
    for k in range(6):
        tr.submit(lidar(0.1 * k, (2.0, 0.3)))                  # a chair leg, inside the view
        result = tr.submit(camera(0.1 * k + 0.05), VIEW)[0]    # the camera sees nobody
        rejected += result.rejected
        confidences.append(tr.tracks[0].confidence)
        reported.append(len(tr.confirmed()))
    assert reported == [0, 1, 0, 0, 0, 0]       # confirmed at the 2nd hit, rejected at 3rd miss
    assert confidences[0] > confidences[1] > 0.0
    assert confidences[2:] == [0.0] * 4 and rejected == [1]
    assert tr.stats["rejected_camera_false_positive"] == 1
    # The chair does not come back as a new track with every scan...
    assert tr.stats["tracks_created"] == 1 and tr.confirmed() == []
    # ...and the placeholder dies once the LiDAR stops seeing the chair.
    tr.submit(lidar(1.1))                                      # last hit 0.5 s, 0.6 s ago
    assert tr.tracks == [] and tr.stats["deleted_max_age"] == 1


def test_rejected_track_comes_back_when_the_camera_sees_a_person_there():
    tr = Tracker(TrackerParams(confirm_hits=2, camera_miss_limit=2, **IMMEDIATE))
    for k in range(3):
        tr.submit(lidar(0.1 * k, (2.0, 0.3)))
        tr.submit(camera(0.1 * k + 0.05), VIEW)
    assert tr.confirmed() == []
    tr.submit(camera(0.4, (2.02, 0.3)), VIEW)
    people = tr.confirmed()
    assert len(people) == 1 and people[0].track_id == 1


def test_lidar_only_track_outside_camera_view_survives_camera_frames():
    tr = Tracker(TrackerParams(confirm_hits=2, camera_miss_limit=3, **IMMEDIATE))
    for k in range(10):
        tr.submit(lidar(0.1 * k, (-2.0, 0.5)))               # behind the camera
        tr.submit(camera(0.1 * k + 0.05), VIEW)
    assert len(tr.confirmed()) == 1
    assert tr.confirmed()[0].confidence > 0.8


def test_camera_frames_without_view_do_not_count_misses():
    tr = Tracker(TrackerParams(confirm_hits=2, camera_miss_limit=3, **IMMEDIATE))
    for k in range(10):
        tr.submit(lidar(0.1 * k, (2.0, 0.3)))
        tr.submit(camera(0.1 * k + 0.05), None)
    assert len(tr.confirmed()) == 1


def test_person_seen_by_both_sensors_survives_camera_frames():
    tr = Tracker(TrackerParams(confirm_hits=2, camera_miss_limit=3, **IMMEDIATE))
    for k in range(10):
        tr.submit(lidar(0.1 * k, (2.0, 0.3)))
        tr.submit(camera(0.1 * k + 0.05, (2.02, 0.31)), VIEW)
    assert len(tr.confirmed()) == 1


def test_ids_stay_with_people_through_a_crossing():
    tr = Tracker(TrackerParams(confirm_hits=3, **IMMEDIATE))
    ids_at = {}
    for k in range(41):
        t = 0.1 * k
        # Perpendicular paths through the origin, a at t = 2 s, b at t = 2.5 s: closest
        # approach 0.35 m at t = 2.25 s, well inside each other's gate.
        a = (1.0 * t - 2.0, 0.0)
        b = (0.0, 1.0 * t - 2.5)
        tr.submit(lidar(t, a, b))
        people = tr.confirmed()
        if len(people) == 2:
            # Label each id by which true person it is nearest to.
            for p in people:
                who = "a" if np.hypot(*(p.position - a)) < np.hypot(*(p.position - b)) else "b"
                ids_at.setdefault(p.track_id, set()).add(who)
    assert len(ids_at) == 2
    assert all(len(w) == 1 for w in ids_at.values()), ids_at
    assert tr.stats["tracks_created"] == 2


def test_out_of_order_batch_is_rejected_and_never_predicts_backwards():
    tr = Tracker(TrackerParams(confirm_hits=1, **IMMEDIATE))
    tr.submit(lidar(1.0, (2.0, 0.0)))
    tr.submit(lidar(1.1, (2.0, 0.0)))
    before = tr.tracks[0].x.copy(), tr.tracks[0].P.copy()
    result = tr.submit(lidar(1.05, (2.5, 0.0)))[0]
    assert result.status == REJECTED_OUT_OF_ORDER and not result.applied
    assert tr.time == 1.1
    np.testing.assert_array_equal(tr.tracks[0].x, before[0])
    np.testing.assert_array_equal(tr.tracks[0].P, before[1])
    assert tr.stats["rejected_out_of_order"] == 1


def test_reorder_buffer_applies_late_camera_frame_in_stamp_order():
    tr = Tracker(TrackerParams(confirm_hits=5, reorder_window=0.15))
    stamps = []
    results = tr.submit(lidar(0.0, (2.0, 0.0)))
    results += tr.submit(lidar(0.1, (2.0, 0.0)))
    results += tr.submit(camera(0.05, (2.0, 0.0)), VIEW)    # arrives after the newer scan
    results += tr.submit(lidar(0.2, (2.0, 0.0)))
    results += tr.submit(lidar(0.3, (2.0, 0.0)))
    stamps = [r.stamp for r in results]
    assert stamps == [0.0, 0.05, 0.1]
    assert all(r.applied for r in results)
    assert tr.confirmed()[0].sources == SOURCE_LIDAR | SOURCE_CAMERA
    assert [r.stamp for r in tr.flush()] == [0.2, 0.3]


def test_big_clock_jump_back_resets_the_tracker():
    # clock_jump_confirm=1: a single batch is enough evidence (the behaviour before issue 12; the
    # default needs several agreeing batches, see test_tracker_time.py).
    tr = Tracker(TrackerParams(confirm_hits=1, clock_jump_back=1.0, reorder_window=0.1,
                               clock_jump_confirm=1))
    for k in range(5):
        tr.submit(lidar(100.0 + 0.1 * k, (2.0, 0.0)))
    old_ids = {t.track_id for t in tr.tracks}
    results = tr.submit(lidar(3.0, (1.0, 1.0)))
    assert results[0].status == RESET_CLOCK_JUMP and results[0].applied
    assert tr.time == 3.0 and tr.stats["reset_clock_jump"] == 1
    assert len(tr.tracks) == 1 and tr.tracks[0].track_id not in old_ids
    np.testing.assert_allclose(tr.tracks[0].x[:2], [1.0, 1.0])


def test_nan_detection_is_ignored_and_counted():
    tr = Tracker(TrackerParams(confirm_hits=1, **IMMEDIATE))
    result = tr.submit(lidar(0.0, (np.nan, 1.0), (2.0, 0.0), (np.inf, 0.0)))[0]
    assert result.ignored_detections == 2 and len(result.created) == 1
    assert tr.stats["invalid_detections"] == 2
    assert np.all(np.isfinite(tr.tracks[0].x))


def test_nan_stamp_is_rejected():
    tr = Tracker(TrackerParams(**IMMEDIATE))
    result = tr.submit(lidar(float("nan"), (1.0, 1.0)))[0]
    assert result.status == REJECTED_INVALID_STAMP and tr.tracks == []


def test_detection_covariance_used_when_requested_and_bad_one_falls_back():
    params = TrackerParams(confirm_hits=1, use_detection_covariance=True, lidar_extra_std=0.0,
                           **IMMEDIATE)
    tr = Tracker(params)
    tr.submit(lidar(0.0, (2.0, 0.0), cov=np.eye(2) * 0.25))
    np.testing.assert_allclose(tr.tracks[0].P[:2, :2], np.eye(2) * 0.25)
    tr2 = Tracker(params)
    tr2.submit(lidar(0.0, (2.0, 0.0), cov=np.full((2, 2), np.nan)))
    np.testing.assert_allclose(tr2.tracks[0].P[:2, :2], np.eye(2) * params.r_lidar_std ** 2)
    assert tr2.stats["invalid_detection_covariance"] == 1


@pytest.mark.parametrize("seed", [0, 1])
def test_numpy_and_filterpy_backends_agree(seed):
    rng = np.random.default_rng(seed)
    trackers = [Tracker(TrackerParams(kalman_backend=b, **IMMEDIATE)) for b in ("numpy", "filterpy")]
    for k in range(40):
        t = 0.07 * k
        people = [(1.0 + 0.5 * t, 0.0), (3.0, 1.0 - 0.3 * t), (-1.0, -1.0)]
        dets = [np.array(p) + rng.normal(0.0, 0.05, 2) for p in people]
        source = SOURCE_CAMERA if k % 3 == 0 else SOURCE_LIDAR
        for tr in trackers:
            tr.submit(batch(t, source, *dets), VIEW)
    a, b = (sorted(tr.all_tracks(), key=lambda s: s.track_id) for tr in trackers)
    assert [s.track_id for s in a] == [s.track_id for s in b] and len(a) == 3
    for sa, sb in zip(a, b):
        np.testing.assert_allclose(sa.state, sb.state, atol=1e-9)
        np.testing.assert_allclose(sa.covariance, sb.covariance, atol=1e-9)


def test_batch_later_than_the_reorder_window_is_rejected_not_applied():
    tr = Tracker(TrackerParams(confirm_hits=1, reorder_window=0.15))
    for k in range(4):
        tr.submit(lidar(0.1 * k, (2.0, 0.0)))
    assert tr.time == 0.1
    results = tr.submit(camera(0.05, (2.0, 0.0)), VIEW)
    assert [r.status for r in results] == [REJECTED_OUT_OF_ORDER]
    assert tr.time == 0.1 and tr.tracks[0].sources == SOURCE_LIDAR


def test_uncertain_track_is_deleted_by_covariance_growth_before_max_age():
    tr = Tracker(TrackerParams(confirm_hits=1, sigma_a=20.0, max_age=5.0, tentative_max_age=5.0,
                               max_position_std=0.5, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    deleted = [d for k in range(1, 20) for d in tr.submit(lidar(0.1 * k))[0].deleted]
    assert deleted == [(1, "covariance_growth")] and tr.tracks == []


def test_filters_of_deleted_tracks_are_reused_by_new_tracks():
    tr = Tracker(TrackerParams(confirm_hits=1, tentative_max_age=0.2, max_age=0.2,
                               static_max_age=0.2, **IMMEDIATE))
    tr.submit(lidar(0.0, (2.0, 0.0)))
    first_filter = tr.tracks[0].kf
    tr.submit(lidar(0.5))                               # the track expires
    result = tr.submit(lidar(0.6, (-3.0, 1.0)))[0]
    assert result.created == (2,) and tr.tracks[0].kf is first_filter
    np.testing.assert_allclose(tr.tracks[0].x, [-3.0, 1.0, 0.0, 0.0])
    tr.submit(lidar(0.7, (-3.0, 1.0)))
    np.testing.assert_allclose(tr.confirmed()[0].position, [-3.0, 1.0], atol=1e-9)
