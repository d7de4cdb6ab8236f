"""Joint choice: hip > knee > ankle, the first pair whose two keypoints pass the threshold."""
import numpy as np
import pytest

from human_tracker.core.keypoints import (KEYPOINT_NAMES, LEFT_ANKLE, LEFT_HIP, LEFT_KNEE, RIGHT_ANKLE,
                                          RIGHT_HIP, RIGHT_KNEE, Pose, select_joint)


def make_pose(scores=None) -> Pose:
    keypoints = np.array([[100.0 + 10 * i, 200.0 + 20 * i] for i in range(17)])
    return Pose(keypoints, np.full(17, 0.9) if scores is None else scores, 0.9, [0, 0, 10, 10])


def test_coco17_indices_match_movenet_order():
    assert len(KEYPOINT_NAMES) == 17
    assert KEYPOINT_NAMES[0] == "nose"
    assert (KEYPOINT_NAMES[LEFT_HIP], KEYPOINT_NAMES[RIGHT_HIP]) == ("left_hip", "right_hip")
    assert (KEYPOINT_NAMES[LEFT_KNEE], KEYPOINT_NAMES[RIGHT_KNEE]) == ("left_knee", "right_knee")
    assert (KEYPOINT_NAMES[LEFT_ANKLE], KEYPOINT_NAMES[RIGHT_ANKLE]) == ("left_ankle", "right_ankle")


def test_hip_joint_is_mean_of_left_and_right_hip():
    pose = make_pose()
    joint = select_joint(pose, 0.3)
    assert joint.name == "hip"
    np.testing.assert_allclose(joint.uv, 0.5 * (pose.keypoints[11] + pose.keypoints[12]))


def test_knee_used_when_one_hip_is_below_threshold():
    scores = np.full(17, 0.9)
    scores[RIGHT_HIP] = 0.2
    joint = select_joint(make_pose(scores), 0.3)
    assert joint.name == "knee"
    np.testing.assert_allclose(joint.uv, [235.0, 470.0])  # indices 13, 14: 100 + 10 * 13.5, 200 + 20 * 13.5


def test_ankle_used_when_hips_and_knees_fail():
    scores = np.full(17, 0.9)
    scores[[LEFT_HIP, RIGHT_KNEE]] = 0.1
    joint = select_joint(make_pose(scores), 0.3)
    assert joint.name == "ankle"
    assert joint.score == pytest.approx(0.9)


def test_no_joint_when_no_leg_pair_passes():
    scores = np.full(17, 0.9)
    scores[11:17:2] = 0.05
    assert select_joint(make_pose(scores), 0.3) is None


def test_threshold_is_inclusive_and_score_is_the_weaker_keypoint():
    scores = np.full(17, 0.9)
    scores[LEFT_HIP] = 0.3
    joint = select_joint(make_pose(scores), 0.3)
    assert joint.name == "hip" and joint.score == pytest.approx(0.3)


def test_nan_keypoint_position_falls_through_to_next_joint():
    pose = make_pose()
    keypoints = pose.keypoints.copy()
    keypoints[LEFT_HIP] = np.nan
    assert select_joint(Pose(keypoints, pose.scores, 0.9, pose.box), 0.3).name == "knee"
