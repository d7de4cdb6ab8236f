"""Depth lookup at the joint, deprojection, covariance model, bad depth input, and the whole camera path."""
import cv2
import numpy as np
import pytest

from human_tracker.core.depth_projection import (Intrinsics, IntrinsicsError, deproject, depth_to_metres,
                                                 lateral_depth_covariance, localise_poses, median_depth)
from human_tracker.core.keypoints import Pose
from human_tracker.core.pose_estimator import PoseEstimator
from human_tracker.core.pose_params import PoseDetectorParams
from human_tracker.core.types import SOURCE_CAMERA
from movenet_fixtures import draw_dot, make_multipose_model, make_singlepose_model

K = Intrinsics.from_k([600.0, 0, 320.0, 0, 610.0, 240.0, 0, 0, 1], 640, 480)
PARAMS = PoseDetectorParams()


def pose_with_hips_at(u, v, hip_score=0.9) -> Pose:
    keypoints = np.tile([u, v], (17, 1)).astype(float)
    keypoints[13:15, 1] += 60  # knees below
    scores = np.full(17, 0.9)
    scores[11:13] = hip_score
    return Pose(keypoints, scores, 0.8, [u - 30, v - 100, u + 30, v + 100])


def test_median_ignores_zero_nan_and_out_of_range_pixels():
    depth = np.full((50, 50), 2.0, np.float32)
    depth[20:23, 20:25] = [[0, np.nan, 2.2, 2.4, 9.9], [np.inf, 2.6, 0, 0, 0], [0.05, 0, 0, 0, 0]]
    assert median_depth(depth, 22, 21, 5, 0.2, 8.0) == pytest.approx(np.median([2.0] * 10 + [2.2, 2.4, 2.6]))


def test_millimetre_and_metre_depth_give_the_same_point():
    mm = np.full((480, 640), 2500, np.uint16)
    metres = np.full((480, 640), 2.5, np.float32)
    a = localise_poses([pose_with_hips_at(400, 300)], mm, (480, 640), K, PARAMS).detections[0]
    b = localise_poses([pose_with_hips_at(400, 300)], metres, (480, 640), K, PARAMS).detections[0]
    np.testing.assert_allclose(a.position, b.position, atol=1e-6)
    assert a.position[2] == pytest.approx(2.5)


def test_unsupported_depth_dtype_refuses_frame():
    frame = localise_poses([pose_with_hips_at(400, 300)], np.ones((480, 640), np.int32), (480, 640), K, PARAMS)
    assert frame.detections == [] and "uint16" in frame.error
    with pytest.raises(ValueError):
        depth_to_metres(np.ones((2, 2), np.float64))


def test_deprojection_hand_computed():
    # x = (u - cx) Z / fx = (500 - 320) * 3 / 600 = 0.9; y = (v - cy) Z / fy = (100 - 240) * 3 / 610
    np.testing.assert_allclose(deproject(500, 100, 3.0, K), [0.9, -140 * 3 / 610, 3.0])


def test_covariance_follows_d435i_depth_model_and_pixel_jitter():
    params = PoseDetectorParams(depth_subpixel=0.08, stereo_baseline_m=0.05, pixel_jitter_px=4.0, min_sigma_m=0.0)
    cov = lateral_depth_covariance(500.0, 4.0, K, params)
    sigma_z = 4.0 ** 2 * 0.08 / (600 * 0.05)           # 0.04267 m
    slope = 180 / 600
    np.testing.assert_allclose(cov, [[(4 / 600 * 4) ** 2 + (slope * sigma_z) ** 2, slope * sigma_z ** 2],
                                     [slope * sigma_z ** 2, sigma_z ** 2]])
    assert np.all(np.linalg.eigvalsh(cov) > 0)


def test_depth_standard_deviation_grows_with_square_of_depth():
    params = PoseDetectorParams(min_sigma_m=0.0)
    near = lateral_depth_covariance(320.0, 2.0, K, params)[1, 1]
    far = lateral_depth_covariance(320.0, 4.0, K, params)[1, 1]
    assert np.sqrt(far / near) == pytest.approx(4.0)


def test_depth_hole_is_widened_once():
    depth = np.full((480, 640), 3000, np.uint16)
    depth[295:306, 395:406] = 0  # 11x11 hole: the 5 px window is empty, the 15 px one is not
    frame = localise_poses([pose_with_hips_at(400, 300)], depth, (480, 640), K, PARAMS)
    assert len(frame.detections) == 1 and frame.results[0].depth_m == pytest.approx(3.0)


def test_person_over_wide_depth_hole_is_dropped_with_reason():
    depth = np.full((480, 640), 3000, np.uint16)
    depth[280:321, 380:421] = 0
    frame = localise_poses([pose_with_hips_at(400, 300), pose_with_hips_at(100, 100)], depth, (480, 640), K,
                           PARAMS)
    assert len(frame.detections) == 1 and frame.error == ""
    assert "no valid depth" in frame.results[0].reason and "hip" in frame.results[0].reason


def test_pose_without_leg_joint_is_dropped_with_reason():
    pose = pose_with_hips_at(400, 300, hip_score=0.1)
    scores = pose.scores.copy()
    scores[13:17] = 0.1
    frame = localise_poses([Pose(pose.keypoints, scores, 0.8, pose.box)], np.full((480, 640), 2.0, np.float32),
                           (480, 640), K, PARAMS)
    assert frame.detections == [] and "keypoint_threshold" in frame.results[0].reason


def test_half_resolution_depth_with_same_aspect_is_rescaled():
    depth = np.full((240, 320), 4000, np.uint16)
    depth[145:156, 195:206] = 2000  # around (400, 300) of the colour image
    frame = localise_poses([pose_with_hips_at(400, 300)], depth, (480, 640), K, PARAMS)
    assert frame.results[0].depth_m == pytest.approx(2.0)
    np.testing.assert_allclose(frame.detections[0].position, deproject(400, 300, 2.0, K))


def test_depth_with_other_aspect_ratio_refuses_frame():
    frame = localise_poses([pose_with_hips_at(400, 300)], np.full((480, 848), 2000, np.uint16), (480, 640),
                           K, PARAMS)
    assert frame.detections == [] and "aspect" in frame.error


def test_camera_info_of_other_size_refuses_frame():
    k_hd = Intrinsics.from_k([900.0, 0, 640, 0, 900, 360, 0, 0, 1], 1280, 720)
    frame = localise_poses([pose_with_hips_at(400, 300)], np.full((480, 640), 2000, np.uint16), (480, 640),
                           k_hd, PARAMS)
    assert frame.detections == [] and "camera_info" in frame.error


def test_uncalibrated_camera_info_refused():
    with pytest.raises(IntrinsicsError, match="not calibrated"):
        Intrinsics.from_k([0.0] * 9, 640, 480)
    with pytest.raises(IntrinsicsError, match="9 finite"):
        Intrinsics.from_k([np.nan] * 9, 640, 480)


def test_distorted_pixel_is_undistorted_before_deprojection():
    d = np.array([0.1, -0.05, 0.001, 0.002, 0.0])
    k = Intrinsics.from_k(K.matrix().reshape(9), 640, 480, d, "plumb_bob")
    point = np.array([0.8, -0.3, 2.0])
    pixel, _ = cv2.projectPoints(point.reshape(1, 3), np.zeros(3), np.zeros(3), k.matrix(), d)
    np.testing.assert_allclose(deproject(*pixel.reshape(2), 2.0, k), point, atol=1e-4)
    assert not Intrinsics.from_k(K.matrix().reshape(9), 640, 480, d, "equidistant").has_distortion


# --- the whole camera path on generated models ----------------------------------------------------------

def test_multipose_model_to_two_3d_people_end_to_end(tmp_path):
    est = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "m.onnx")), PARAMS)
    colour = np.zeros((480, 640, 3), np.uint8)
    draw_dot(colour, 160, 300, channel=0)
    draw_dot(colour, 480, 280, channel=1)
    depth = np.zeros((480, 640), np.uint16)
    depth[:, :320] = 2000
    depth[:, 320:] = 3500
    frame = localise_poses(est.estimate(colour).poses, depth, (480, 640), K, PARAMS)
    found = sorted(frame.detections, key=lambda d: d.position[0])
    assert len(found) == 2
    for det, (u, v, z) in zip(found, [(160, 300, 2.0), (480, 280, 3.5)]):
        assert det.source == SOURCE_CAMERA and det.confidence == pytest.approx(0.8, abs=1e-5)
        # one input pixel = 2.5 image pixels of lateral error at most
        np.testing.assert_allclose(det.position, deproject(u, v, z, K), atol=2.5 * z / 600 + 1e-3)
        assert det.covariance[1, 1] == pytest.approx(max(z ** 2 * 0.08 / (600 * 0.05), 0.03) ** 2)


def test_singlepose_with_low_hip_scores_uses_knees_and_their_depth(tmp_path):
    scores = np.full(17, 0.9)
    scores[11] = 0.2
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx", scores=scores)), PARAMS)
    colour = draw_dot(np.zeros((480, 640, 3), np.uint8), 320, 150, 0)
    depth = np.full((480, 640), 5.0, np.float32)
    depth[150 + 64 - 20:150 + 64 + 20] = 2.5  # knees are 0.1 x 192 input px = 64 image px below the hips
    frame = localise_poses(est.estimate(colour).poses, depth, (480, 640), K, PARAMS)
    assert frame.results[0].joint.name == "knee"
    assert frame.results[0].depth_m == pytest.approx(2.5)


# --- D1 (issue 12): a frame without usable depth is "no information", not "nobody" ---------------
@pytest.mark.parametrize("depth", [np.zeros((480, 640), np.uint16), np.full((480, 640), np.nan, np.float32),
                                   np.full((480, 640), -np.inf, np.float32),
                                   np.full((480, 640), 50.0, np.float32)])   # all beyond max_depth_m
@pytest.mark.parametrize("poses", [[], [pose_with_hips_at(400, 300)]])
def test_blind_depth_image_makes_the_frame_incomplete(depth, poses):
    frame = localise_poses(poses, depth, (480, 640), K, PARAMS)
    assert frame.error == "" and frame.detections == []
    assert frame.depth_blind and not frame.complete
    assert "min_valid_depth_fraction" in frame.incomplete_reason()


def test_person_seen_without_depth_makes_the_frame_incomplete_but_others_still_count():
    depth = np.full((480, 640), 3000, np.uint16)
    depth[280:321, 380:421] = 0                      # no depth at the first person's hips
    frame = localise_poses([pose_with_hips_at(400, 300), pose_with_hips_at(100, 100)], depth, (480, 640), K,
                           PARAMS)
    assert len(frame.detections) == 1 and frame.unlocated == 1
    assert not frame.depth_blind and not frame.complete
    assert "without valid depth" in frame.incomplete_reason()


def test_frame_with_depth_and_everybody_located_or_nobody_seen_is_complete():
    depth = np.full((480, 640), 3000, np.uint16)
    for poses in ([], [pose_with_hips_at(400, 300)]):
        frame = localise_poses(poses, depth, (480, 640), K, PARAMS)
        assert frame.complete and frame.incomplete_reason() == "" and frame.valid_depth_fraction == 1.0
    # a pose without a leg joint is not "seen without depth": the camera had depth there
    pose = pose_with_hips_at(400, 300, hip_score=0.1)
    scores = pose.scores.copy()
    scores[13:17] = 0.1
    assert localise_poses([Pose(pose.keypoints, scores, 0.8, pose.box)], depth, (480, 640), K, PARAMS).complete


def test_sparse_but_usable_depth_is_not_blind_and_threshold_is_a_parameter():
    depth = np.zeros((480, 640), np.uint16)
    depth[:, :64] = 2000                             # 10 % valid
    assert localise_poses([], depth, (480, 640), K, PARAMS).complete
    strict = PoseDetectorParams(min_valid_depth_fraction=0.5)
    assert not localise_poses([], depth, (480, 640), K, strict).complete
    with pytest.raises(ValueError, match="min_valid_depth_fraction"):
        PoseDetectorParams(min_valid_depth_fraction=1.5).validate()
