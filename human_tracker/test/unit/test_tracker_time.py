"""Tracker time line (issue 12, D2): one badly stamped batch never resets the tracker nor becomes its
time; a reset needs consecutive agreeing batches (a bag loop, a simulator restart). Also D1's
incomplete frames and the plausibility limits."""
import math

import numpy as np
import pytest

from human_tracker.core.tracker import (APPLIED, REJECTED_OFF_TIME_LINE, RESET_CLOCK_JUMP, CameraView,
                                        Tracker, drop_implausible)
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch

VIEW = CameraView(origin=(0.0, 0.0), yaw=0.0, half_fov=math.radians(30.0), min_range=0.5, max_range=5.0)


def batch(stamp, source, *positions, complete=True):
    return DetectionBatch(stamp=stamp, frame_id="odom", source=source, complete=complete, detections=[
        Detection(position=[p[0], p[1], 0.0], covariance=np.eye(2) * 0.01, confidence=0.9, source=source)
        for p in positions])


def walk(tr, t0, t1, published, x0=2.0, speed=0.5, camera=True):
    """A person walking along +x: LiDAR at 10 Hz, camera at 5 Hz; records the confirmed stamps."""
    results = []
    for k in range(int(round((t1 - t0) * 10))):
        t = t0 + 0.1 * k
        x = x0 + speed * (t - t0)
        results += tr.submit(batch(t, SOURCE_LIDAR, (x, 0.0)))
        if camera and k % 2 == 0:
            results += tr.submit(batch(t + 0.03, SOURCE_CAMERA, (x + 0.015, 0.0)), VIEW)
        if tr.time is not None:
            published.append((tr.time, [p.track_id for p in tr.confirmed(tr.time)]))
    return results


def ids(tr):
    return {p.track_id for p in tr.confirmed()}


@pytest.mark.parametrize("offset", [100.0, -100.0, "zero"])
def test_one_badly_stamped_batch_is_not_used_and_changes_nothing(offset):
    tr = Tracker(TrackerParams())
    published = []
    walk(tr, 1000.0, 1002.0, published)
    before_ids, before_time = ids(tr), tr.time
    assert before_ids
    bad_stamp = 0.0 if offset == "zero" else tr.time + offset
    for source in (SOURCE_LIDAR, SOURCE_CAMERA):
        result, = tr.submit(batch(bad_stamp, source, (9.0, 9.0)), VIEW if source == SOURCE_CAMERA else None)
        assert result.status == REJECTED_OFF_TIME_LINE and not result.applied
        assert result.stamp == bad_stamp                 # its own stamp, not the next batch's
        # compared with the newest stamp received (the reorder buffer runs behind it)
        assert before_time <= result.tracker_time <= before_time + 0.2
        assert result.evidence == (1 if source == SOURCE_LIDAR else 2)
        assert tr.time == before_time                    # never the tracker's time
    results = walk(tr, 1002.0, 1003.0, published, x0=3.0)
    assert all(r.status == APPLIED for r in results)     # normal batches go on, no reset
    assert ids(tr) == before_ids                         # same person, same id
    assert tr.stats["reset_clock_jump"] == 0 and tr.stats["rejected_off_time_line"] == 2
    stamps = [t for t, _ in published]
    assert min(stamps) >= 1000.0 and max(stamps) < 1003.1  # never stamped outside the time line


def test_bag_loop_resets_after_consecutive_agreeing_batches_and_applies_them():
    tr = Tracker(TrackerParams(clock_jump_confirm=3))
    published = []
    walk(tr, 100.0, 105.0, published)
    old_ids = ids(tr)
    results = walk(tr, 100.0, 102.0, published)          # rosbag play -l: time starts over
    status = [r.status for r in results]
    assert status[:2] == [REJECTED_OFF_TIME_LINE] * 2
    reset = [r for r in results if r.status == RESET_CLOCK_JUMP]
    assert len(reset) == 1 and reset[0].evidence == 3 and reset[0].stamp == 100.0
    assert tr.stats["reset_clock_jump"] == 1
    new_ids = ids(tr)
    assert new_ids and not (new_ids & old_ids)           # tracking resumed, ids never reused
    # the held batches were applied: the new track has all the hits since the loop
    assert max(p.hits for p in tr.confirmed()) >= 25
    stamps = [t for t, _ in published]
    assert min(stamps) >= 100.0 and max(stamps) <= 105.0


def test_disagreeing_off_time_line_batches_never_reset():
    tr = Tracker(TrackerParams(clock_jump_confirm=3))
    walk(tr, 1000.0, 1002.0, [])
    keep = ids(tr)
    for k in range(10):                                   # +100 s and -100 s alternating
        tr.submit(batch(tr.time + (100.0 if k % 2 else -100.0) + 0.1 * k, SOURCE_LIDAR, (5.0, 5.0)))
    assert tr.stats["reset_clock_jump"] == 0 and ids(tr) == keep


def test_a_persistently_misstamped_camera_never_wins_over_the_lidar():
    tr = Tracker(TrackerParams(clock_jump_confirm=3))
    walk(tr, 1000.0, 1001.0, [], camera=False)
    keep = ids(tr)
    for k in range(30):                                   # camera 100 s ahead, interleaved
        t = 1001.0 + 0.1 * k
        tr.submit(batch(t, SOURCE_LIDAR, (2.5 + 0.05 * k, 0.0)))
        assert tr.submit(batch(t + 100.0, SOURCE_CAMERA, (2.5, 0.0)), VIEW)[0].status == \
            REJECTED_OFF_TIME_LINE
    assert tr.stats["reset_clock_jump"] == 0 and ids(tr) == keep


def test_sensor_gap_longer_than_max_future_jump_resumes_without_losing_batches():
    tr = Tracker(TrackerParams(clock_jump_confirm=3, confirm_hits=3))
    walk(tr, 10.0, 11.0, [], camera=False)
    results = walk(tr, 20.0, 20.5, [], camera=False)     # 9 s of silence (a restarted driver)
    assert [r.status for r in results[:3]] == [REJECTED_OFF_TIME_LINE] * 2 + [RESET_CLOCK_JUMP]
    tr.flush()
    assert len(tr.confirmed()) == 1 and tr.confirmed()[0].hits == 5


def test_clock_jump_confirm_one_resets_on_a_single_batch():
    tr = Tracker(TrackerParams(clock_jump_confirm=1))
    walk(tr, 100.0, 101.0, [])
    assert tr.submit(batch(5.0, SOURCE_LIDAR, (1.0, 1.0)))[0].status == RESET_CLOCK_JUMP


def test_incomplete_camera_frames_count_no_misses_but_their_detections_update():
    p = TrackerParams(camera_miss_limit=3, reorder_window=0.0)
    tr = Tracker(p)
    for k in range(3):
        tr.submit(batch(0.1 * k, SOURCE_LIDAR, (2.0, 0.0)))
    for k in range(10):                                   # a blind camera: empty, incomplete frames
        tr.submit(batch(0.3 + 0.1 * k, SOURCE_LIDAR, (2.0, 0.0)))
        tr.submit(batch(0.35 + 0.1 * k, SOURCE_CAMERA, complete=False), VIEW)
    assert len(tr.confirmed()) == 1 and tr.stats["rejected_camera_false_positive"] == 0
    assert tr.stats["incomplete_batches"] == 10
    # ... while complete empty frames reject the LiDAR-only track (the check still works)
    for k in range(4):
        tr.submit(batch(1.4 + 0.1 * k, SOURCE_LIDAR, (2.0, 0.0)))
        tr.submit(batch(1.45 + 0.1 * k, SOURCE_CAMERA), VIEW)
    assert tr.confirmed() == [] and tr.stats["rejected_camera_false_positive"] == 1
    # an incomplete frame's detection still updates (and vouches for) a track
    tr2 = Tracker(p)
    tr2.submit(batch(0.0, SOURCE_LIDAR, (2.0, 0.0)))
    r = tr2.submit(batch(0.05, SOURCE_CAMERA, (2.0, 0.0), complete=False), VIEW)[0]
    assert r.matched == 1 and tr2.confirmed()[0].sources == SOURCE_LIDAR | SOURCE_CAMERA


def test_detections_beyond_max_range_are_dropped_and_counted():
    b = batch(1.0, SOURCE_LIDAR, (1e200, 0.0), (3.0, 4.0), (29.0, 8.0), (np.nan, 1.0))
    kept, dropped = drop_implausible(b, 30.0)
    assert dropped == 2 and len(kept.detections) == 2     # NaN is left for the tracker to count
    assert kept.detections[0].position[0] == 3.0 and kept.complete == b.complete
    same, none = drop_implausible(batch(1.0, SOURCE_LIDAR, (1.0, 0.0)), 30.0)
    assert none == 0 and len(same.detections) == 1


def test_published_speed_is_limited_to_max_speed_and_counted():
    tr = Tracker(TrackerParams(max_speed=2.0, confirm_hits=2, reorder_window=0.0, gate_probability=0.999999,
                               initial_velocity_std=5.0))
    tr.submit(batch(0.0, SOURCE_LIDAR, (0.0, 0.0)))
    tr.submit(batch(0.1, SOURCE_LIDAR, (1.0, 0.0)))       # 10 m/s
    person, = tr.confirmed()
    assert math.hypot(*person.velocity) == pytest.approx(2.0)
    assert person.velocity[0] > 0 and person.position[0] == pytest.approx(tr.tracks[0].x[0])
    assert tr.stats["clamped_speed"] == 1
    assert math.hypot(*tr.tracks[0].x[2:]) > 2.0           # the filter's own state is untouched


def test_new_parameters_are_validated_by_name():
    from social_common.params import ParameterError, from_mapping

    for key, bad in (("max_future_jump", 0.0), ("max_future_jump", 0.1), ("clock_jump_confirm", 0),
                     ("clock_jump_confirm", 1.5), ("max_detection_range", -1.0), ("max_speed", float("inf"))):
        with pytest.raises(ParameterError, match=key):
            from_mapping(TrackerParams, {key: bad}, "/fusion")
