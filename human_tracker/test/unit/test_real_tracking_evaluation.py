"""Tracking score of a replayed recording, with a stand-in detector."""
import numpy as np
import pytest

from human_tracker.core.real_tracking_evaluation import replay
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_LIDAR, Detection


def person(xy):
    return Detection(np.array([xy[0], xy[1], 0.0]), np.eye(2) * 0.01, 0.9, SOURCE_LIDAR)


def walk(n=60, dt=0.25):
    stamps = np.arange(n) * dt
    centre = np.column_stack((1.0 + 0.5 * stamps, np.zeros(n)))
    labels = [np.array([c + [0, 0.12], c - [0, 0.12]]) for c in centre]
    return stamps, centre, labels


def test_a_person_detected_every_scan_is_tracked_without_switches_or_false_tracks():
    stamps, centre, labels = walk()
    it = iter(centre)
    r = replay("walk", [None] * len(stamps), stamps, labels, lambda scan: [person(next(it))],
               TrackerParams(), radius=0.35, max_leg_span=0.8, warmup=1.0)
    assert r.scored_scans == int(np.sum(stamps >= 1.0))
    assert r.tracked_fraction == 1.0
    assert (r.id_switches, r.false_tracks, r.confirmed_tracks) == (0, 0, 1)


def test_a_static_phantom_beside_the_person_is_a_false_track():
    stamps, centre, labels = walk()
    it = iter(centre)
    r = replay("walk", [None] * len(stamps), stamps, labels,
               lambda scan: [person(next(it)), person((3.0, 3.0))],
               TrackerParams(), radius=0.35, max_leg_span=0.8)
    assert r.false_tracks == 1 and r.confirmed_tracks == 2
    assert r.false_tracks_per_minute == pytest.approx(1 / (stamps[-1] / 60.0))


def test_empty_room_tracks_are_all_false_and_missed_scans_lower_the_tracked_fraction():
    stamps = np.arange(40) * 0.25
    r = replay("room", [None] * 40, stamps, [None] * 40, lambda scan: [person((2.0, 0.0))],
               TrackerParams(), radius=0.35, max_leg_span=0.8)
    assert r.scored_scans == 0 and r.false_tracks == 1
    walk_stamps, centre, labels = walk()
    k = iter(range(len(walk_stamps)))
    # The person is detected only in the first half: the track dies, the second half is missed.
    r = replay("walk", [None] * len(walk_stamps), walk_stamps, labels,
               lambda scan, c=iter(centre): [person(next(c))] if next(k) < 30 else [],
               TrackerParams(), radius=0.35, max_leg_span=0.8)
    assert 0.3 < r.tracked_fraction < 0.6


def test_two_tracks_on_the_person_count_no_switch_while_the_first_stays_matched():
    stamps, centre, labels = walk()
    it = iter(centre)
    # Both legs reported as separate people (0.24 m apart, both within 0.35 m of the segment).
    r = replay("walk", [None] * len(stamps), stamps, labels,
               lambda scan: [person(c) for c in (lambda c: (c + [0, 0.12], c - [0, 0.12]))(next(it))],
               TrackerParams(), radius=0.35, max_leg_span=0.8)
    assert r.confirmed_tracks == 2 and r.id_switches == 0 and r.false_tracks == 0


def test_pooled_scores_and_selection_cost():
    from human_tracker.core.real_tracking_evaluation import TrackingScores, pooled

    rows = [TrackingScores("pos_a", 60.0, 100, 90, 1, 3, 2),
            TrackingScores("pos_b", 60.0, 100, 100, 0, 1, 0),
            TrackingScores("laser_1", 30.0, 0, 0, 0, 1, 1),
            TrackingScores("laser_2", 90.0, 0, 0, 0, 2, 2)]
    p = pooled(rows)
    assert p.tracked == pytest.approx(0.95) and p.id_switches == 1
    assert p.false_per_minute_positive == pytest.approx(1.0)          # 2 false tracks in 2 min
    assert p.false_per_minute_laser == pytest.approx(1.5)             # 3 in 2 min of lasers
    assert p.worst_laser == pytest.approx(2.0)
    assert p.cost() == pytest.approx(1.0 + 1.5)                       # each goal's shortfall
    assert np.isnan(pooled(rows[:2]).false_per_minute_laser)          # no empty-room laser


def test_weak_detections_alone_never_confirm_a_track():
    stamps, centre, labels = walk()
    weak = Detection(np.array([3.0, 3.0, 0.0]), np.eye(2) * 0.01, 0.4, SOURCE_LIDAR)   # a lone leg
    it = iter(centre)
    params = TrackerParams(confirm_hits=3, confirm_min_confidence=0.45)
    r = replay("walk", [None] * len(stamps), stamps, labels, lambda scan: [person(next(it)), weak],
               params, radius=0.35, max_leg_span=0.8)
    assert (r.false_tracks, r.confirmed_tracks) == (0, 1)
