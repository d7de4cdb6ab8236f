"""Camera emulation: field of view, range, occlusion, the D435i noise model, misses, latency, false positives."""
import math

import numpy as np
import pytest

from social_sim.core.camera import Camera, CameraParams

NO_SEGS = (np.zeros((0, 2)), np.zeros((0, 2)))
NO_CIRCLES = np.zeros((0, 3))
ORIGIN = (0.0, 0.0, 0.0)


def camera(**kw):
    return Camera(CameraParams(**kw), np.random.default_rng(11))


def test_people_inside_fov_and_range_are_visible_others_not():
    cam = camera()
    half = math.radians(87.0) / 2
    people = np.array([[3.0, 0.0],                                       # straight ahead
                       [3.0 * math.cos(half - 0.05), 3.0 * math.sin(half - 0.05)],   # just inside
                       [3.0 * math.cos(half + 0.05), 3.0 * math.sin(half + 0.05)],   # just outside
                       [-3.0, 0.0],                                      # behind
                       [0.2, 0.0],                                       # too close
                       [5.5, 0.0]])                                      # too far
    assert cam.visible(ORIGIN, people, *NO_SEGS, NO_CIRCLES).tolist() == [True, True, False, False, False, False]


def test_fov_follows_camera_yaw():
    cam = camera()
    people = np.array([[0.0, 3.0], [3.0, 0.0]])
    assert cam.visible((0.0, 0.0, math.pi / 2), people, *NO_SEGS, NO_CIRCLES).tolist() == [True, False]


def test_wall_between_camera_and_person_hides_the_person():
    cam = camera()
    wall = (np.array([[2.0, -1.0]]), np.array([[2.0, 1.0]]))
    people = np.array([[3.0, 0.0], [1.5, 0.0], [3.0, 2.0]])
    assert cam.visible(ORIGIN, people, *wall, NO_CIRCLES).tolist() == [False, True, True]


def test_person_behind_another_is_hidden_but_partly_covered_one_is_seen():
    cam = camera()
    people = np.array([[2.0, 0.0], [4.0, 0.0], [4.0, 0.5]])
    # #1 hides #2 completely; #3 is offset so most of its torso is in sight.
    assert cam.visible(ORIGIN, people, *NO_SEGS, NO_CIRCLES).tolist() == [True, False, True]


def test_detection_is_in_the_optical_frame():
    cam = camera(keypoint_jitter_px=0.0, subpixel=0.0, miss_rate=0.0, mount_z=0.5, target_height=1.0)
    frame = cam.capture(1.0, ORIGIN, np.array([[3.0, 1.0]]), np.array([4]), *NO_SEGS, NO_CIRCLES)
    (det,) = frame.detections
    # Person 1 m to the LEFT -> optical x = -1 (x points right); 0.5 m above the camera -> y = -0.5 (down).
    assert det.position == pytest.approx([-1.0, -0.5, 3.0])
    assert det.true_id == 4 and frame.stamp == 1.0 and frame.release_time == pytest.approx(1.1)
    batch = frame.to_detection_batch()
    assert batch.frame_id == "camera_color_optical_frame" and batch.source == 2


def test_depth_and_lateral_noise_match_the_d435i_model():
    params = CameraParams(miss_rate=0.0)
    cam = Camera(params, np.random.default_rng(5))
    z_true, x_true = 3.0, 0.8
    people = np.array([[z_true, -x_true]])           # 0.8 m to the right
    dets = [cam.capture(0.0, ORIGIN, people, np.array([1]), *NO_SEGS, NO_CIRCLES).detections[0]
            for _ in range(3000)]
    pos = np.array([d.position for d in dets])
    sigma_z = z_true ** 2 * 0.08 / (615.0 * 0.05)
    assert np.std(pos[:, 2]) == pytest.approx(sigma_z, rel=0.08)
    assert abs(np.mean(pos[:, 2]) - z_true) < 3 * sigma_z / math.sqrt(len(dets))
    sigma_x = math.sqrt((1.5 * z_true / 615.0) ** 2 + (x_true / z_true * sigma_z) ** 2)
    assert np.std(pos[:, 0]) == pytest.approx(sigma_x, rel=0.08)
    # The reported covariance agrees with the empirical one.
    reported = np.mean([d.covariance for d in dets], axis=0)
    empirical = np.cov(pos[:, [0, 2]].T)
    assert reported == pytest.approx(empirical, rel=0.15, abs=1e-6)


def test_miss_rate_drops_that_fraction_of_visible_people():
    cam = camera(miss_rate=0.3)
    people = np.array([[2.0, 0.0]])
    hits = sum(len(cam.capture(0.0, ORIGIN, people, np.array([1]), *NO_SEGS, NO_CIRCLES).detections)
               for _ in range(2000))
    assert hits / 2000 == pytest.approx(0.7, abs=0.04)


def test_false_positives_appear_inside_the_view_with_id_minus_one():
    cam = camera(false_positive_rate=2.0)
    dets = [d for _ in range(500)
            for d in cam.capture(0.0, ORIGIN, np.zeros((0, 2)), np.zeros(0, int), *NO_SEGS, NO_CIRCLES).detections]
    assert len(dets) / 500 == pytest.approx(2.0, rel=0.1)
    pos = np.array([d.position for d in dets])
    assert all(d.true_id == -1 for d in dets)
    assert np.all(np.abs(np.arctan2(pos[:, 0], pos[:, 2])) <= math.radians(87.0) / 2 + 0.01)
    assert np.all(pos[:, 2] > 0.25) and np.all(pos[:, 2] < 5.3)
