"""CLEAR-MOT scoring against hand-counted sequences."""
import math

import numpy as np
import pytest

from human_tracker.core.mot_metrics import MotEvaluator, markdown_table


def test_perfect_tracking_scores_one():
    ev = MotEvaluator(0.3)
    for k in range(5):
        ev.add_frame([1, 2], [[k, 0], [k, 2]], [7, 8], [[k + 0.1, 0], [k, 2.1]])
    s = ev.summary()
    assert s.mota == 1.0 and s.precision == 1.0 and s.recall == 1.0 and s.id_switches == 0
    assert abs(s.motp - 0.1) < 1e-9 and abs(s.rmse - 0.1) < 1e-9
    assert s.num_frames == 5 and s.num_objects == 10


def test_track_farther_than_match_distance_is_a_miss_and_a_false_positive():
    ev = MotEvaluator(0.3)
    ev.add_frame([1], [[0.0, 0.0]], [5], [[0.4, 0.0]])
    s = ev.summary()
    assert s.num_matches == 0 and s.num_misses == 1 and s.num_false_positives == 1
    assert s.mota == -1.0 and s.precision == 0.0 and s.recall == 0.0


def test_id_swap_between_two_people_counts_switches():
    ev = MotEvaluator(0.5)
    ev.add_frame([1, 2], [[0, 0], [3, 0]], [10, 20], [[0, 0], [3, 0]])
    ev.add_frame([1, 2], [[0, 0], [3, 0]], [10, 20], [[3, 0], [0, 0]])   # ids swapped
    s = ev.summary()
    assert s.id_switches == 2
    # 4 objects, 0 misses, 0 FP, 2 switches -> MOTA = 1 - 2/4.
    assert s.mota == pytest.approx(0.5)


def test_hand_counted_precision_recall_and_rmse():
    ev = MotEvaluator(0.3)
    ev.add_frame([1, 2], [[0, 0], [2, 0]], [1], [[0.2, 0.0]])              # 1 match (0.2), 1 miss
    ev.add_frame([1, 2], [[0, 0], [2, 0]], [1, 2, 3], [[0, 0.1], [2, 0], [9, 9]])   # 2 matches, 1 FP
    s = ev.summary()
    assert s.num_matches == 3 and s.num_misses == 1 and s.num_false_positives == 1
    assert s.precision == pytest.approx(3 / 4) and s.recall == pytest.approx(3 / 4)
    assert s.rmse == pytest.approx(math.sqrt((0.04 + 0.01 + 0.0) / 3))
    assert s.motp == pytest.approx(0.1)


def test_frames_without_people_or_tracks_are_scored():
    ev = MotEvaluator()
    ev.add_frame([], np.zeros((0, 2)), [], np.zeros((0, 2)))
    ev.add_frame([], np.zeros((0, 2)), [4], [[1.0, 1.0]])
    s = ev.summary()
    assert s.num_frames == 2 and s.num_false_positives == 1 and s.num_objects == 0


def test_nan_track_position_never_matches():
    ev = MotEvaluator()
    ev.add_frame([1], [[0.0, 0.0]], [1], [[np.nan, 0.0]])
    assert ev.summary().num_matches == 0


def test_empty_evaluator_gives_nan_scores():
    s = MotEvaluator().summary()
    assert s.num_frames == 0 and math.isnan(s.mota)


def test_markdown_table_has_one_row_per_run():
    ev = MotEvaluator()
    ev.add_frame([1], [[0, 0]], [1], [[0, 0]])
    table = markdown_table({"fused": ev.summary(), "lidar": ev.summary()})
    lines = table.splitlines()
    assert len(lines) == 4 and lines[2].startswith("| fused | 1.000")
