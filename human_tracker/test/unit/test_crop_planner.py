"""Crops around LiDAR candidates projected into the image, merging, limits and the full-frame pass."""
import math

import numpy as np
import pytest

from human_tracker.core.crop_planner import candidate_crop, merge_crops, plan_crops, Crop
from human_tracker.core.depth_projection import Intrinsics
from human_tracker.core.pose_params import PoseDetectorParams

K = Intrinsics.from_k([600.0, 0, 320.0, 0, 600.0, 240.0, 0, 0, 1], 640, 480)
PARAMS = PoseDetectorParams()


def optical_from_base(height_m: float = 0.0) -> np.ndarray:
    """base frame (x forward, y left, z up) -> optical (x right, y down, z forward); camera at height_m."""
    t = np.eye(4)
    t[:3, :3] = [[0, -1, 0], [0, 0, -1], [1, 0, 0]]
    t[:3, 3] = t[:3, :3] @ -np.array([0.0, 0.0, height_m])
    return t


def test_person_straight_ahead_gives_centred_column_hand_computed():
    crop = candidate_crop(np.array([3.0, 0.0, 0.0]), optical_from_base(), K, 640, 480,
                          PoseDetectorParams(crop_margin=0.0))
    # nearest corners at 2.55 m: u = 320 -+ 600 * 0.45 / 2.55; top v = 240 - 600 * 1.9 / 2.55
    assert crop.distance_m == pytest.approx(3.0)
    assert crop.box[0] == math.floor(320 - 600 * 0.45 / 2.55)
    assert crop.box[2] == math.ceil(320 + 600 * 0.45 / 2.55)
    assert crop.box[1] == 0  # 240 - 447 clipped to the top of the image
    assert crop.box[3] == math.ceil(240 + 600 * 0.6 / 2.55)


def test_person_to_the_left_is_cropped_left_of_centre():
    crop = candidate_crop(np.array([3.0, 1.0, 0.0]), optical_from_base(), K, 640, 480, PARAMS)
    assert crop.box[2] < 320


def test_candidate_behind_camera_or_outside_fov_gives_no_crop():
    assert candidate_crop(np.array([-2.0, 0.0, 0.0]), optical_from_base(), K, 640, 480, PARAMS) is None
    assert candidate_crop(np.array([1.0, 5.0, 0.0]), optical_from_base(), K, 640, 480, PARAMS) is None


def test_far_candidate_smaller_than_min_size_is_skipped():
    params = PoseDetectorParams(crop_min_size_px=200)
    assert candidate_crop(np.array([30.0, 0.0, 0.0]), optical_from_base(), K, 640, 480, params) is None


def test_nan_candidate_or_transform_is_skipped():
    assert candidate_crop(np.array([np.nan, 0.0, 0.0]), optical_from_base(), K, 640, 480, PARAMS) is None
    bad = optical_from_base()
    bad[0, 3] = np.inf
    assert candidate_crop(np.array([3.0, 0.0, 0.0]), bad, K, 640, 480, PARAMS) is None


def test_intrinsics_of_other_resolution_are_scaled_to_the_image():
    half = candidate_crop(np.array([3.0, 0.5, 0.0]), optical_from_base(), K, 320, 240,
                          PoseDetectorParams(crop_min_size_px=0))
    full = candidate_crop(np.array([3.0, 0.5, 0.0]), optical_from_base(), K, 640, 480,
                          PoseDetectorParams(crop_min_size_px=0))
    np.testing.assert_allclose(np.array(half.box) * 2, full.box, atol=2)


def test_overlapping_crops_merge_into_their_union():
    merged = merge_crops([Crop((100, 0, 200, 400), 3.0), Crop((105, 0, 205, 400), 2.0),
                          Crop((400, 0, 500, 400), 4.0)], 0.6)
    assert [c.box for c in merged] == [(100, 0, 205, 400), (400, 0, 500, 400)]
    assert merged[0].distance_m == 2.0


def test_plan_has_full_frame_first_then_nearest_crops_up_to_max():
    base = optical_from_base()
    people = np.array([[6.0, -1.5, 0.0], [2.0, 0.8, 0.0], [4.0, -0.5, 0.0], [3.0, 2.2, 0.0]])
    legs = np.array([[5.0, 1.0, 0.0]])
    boxes = plan_crops([(people, base), (legs, base)], K, 640, 480, PoseDetectorParams(max_crops=2))
    assert boxes[0] == (0, 0, 640, 480) and len(boxes) == 3
    near = candidate_crop(people[1], base, K, 640, 480, PARAMS).box
    assert boxes[1] == near


def test_without_full_frame_pass_the_crops_alone_are_run_and_nothing_falls_back_to_full_frame():
    params = PoseDetectorParams(full_frame_pass=False)
    base = optical_from_base()
    assert plan_crops([(np.array([[3.0, 0.0, 0.0]]), base)], K, 640, 480, params)[0] != (0, 0, 640, 480)
    assert plan_crops([], K, 640, 480, params) == [(0, 0, 640, 480)]
