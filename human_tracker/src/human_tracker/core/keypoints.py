"""COCO-17 keypoints of one detected person and the choice of the joint that locates the person.

MoveNet (and COCO) order the 17 keypoints as :data:`KEYPOINT_NAMES`. A camera detection is placed at
one joint J = (L + R) / 2, taken from the first pair of the priority list hip > knee > ankle whose two
keypoints both pass the keypoint threshold: the hips are closest to the body centre the LiDAR tracks,
and knees/ankles still give a usable position when the hips are occluded or out of the image.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

#: COCO-17 keypoint names in model output order.
KEYPOINT_NAMES: Tuple[str, ...] = (
    "nose", "left_eye", "right_eye", "left_ear", "right_ear",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
    "left_hip", "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle",
)
NUM_KEYPOINTS = len(KEYPOINT_NAMES)
NOSE = 0
LEFT_SHOULDER, RIGHT_SHOULDER = 5, 6
LEFT_HIP, RIGHT_HIP = 11, 12
LEFT_KNEE, RIGHT_KNEE = 13, 14
LEFT_ANKLE, RIGHT_ANKLE = 15, 16

#: (joint name, left index, right index) in the order they are tried.
JOINT_PRIORITY: Tuple[Tuple[str, int, int], ...] = (
    ("hip", LEFT_HIP, RIGHT_HIP),
    ("knee", LEFT_KNEE, RIGHT_KNEE),
    ("ankle", LEFT_ANKLE, RIGHT_ANKLE),
)


@dataclass(frozen=True)
class Pose:
    """One person's keypoints in full-image pixel coordinates.

    Parameters
    ----------
    keypoints : np.ndarray, shape (17, 2)
        (u, v) in pixels of the colour image (u to the right, v down, pixel centres at integers),
        COCO-17 order.
    scores : np.ndarray, shape (17,)
        Keypoint confidences 0..1.
    score : float
        Person confidence 0..1 (MultiPose: the model's person score; SinglePose: mean keypoint score).
    box : np.ndarray, shape (4,)
        (u_min, v_min, u_max, v_max) in pixels (MultiPose: the model's box; SinglePose: the box of
        the keypoints that pass the threshold, or the crop).
    """

    keypoints: np.ndarray
    scores: np.ndarray
    score: float
    box: np.ndarray

    def __post_init__(self) -> None:
        object.__setattr__(self, "keypoints", np.asarray(self.keypoints, float).reshape(NUM_KEYPOINTS, 2))
        object.__setattr__(self, "scores", np.asarray(self.scores, float).reshape(NUM_KEYPOINTS))
        object.__setattr__(self, "box", np.asarray(self.box, float).reshape(4))

    def keypoint(self, name: str) -> np.ndarray:
        """(u, v) in pixels of keypoint ``name`` (see :data:`KEYPOINT_NAMES`)."""
        return self.keypoints[KEYPOINT_NAMES.index(name)]


@dataclass(frozen=True)
class Joint:
    """The joint chosen to locate a person.

    Parameters
    ----------
    name : str
        "hip", "knee" or "ankle".
    uv : np.ndarray, shape (2,)
        Mean of the left and right keypoints, pixels.
    score : float
        The smaller of the two keypoint scores.
    """

    name: str
    uv: np.ndarray
    score: float


def select_joint(pose: Pose, keypoint_threshold: float) -> Optional[Joint]:
    """Choose the locating joint of ``pose``: the first of hip, knee, ankle whose two keypoints pass.

    Parameters
    ----------
    pose : Pose
    keypoint_threshold : float
        Minimum score (inclusive) both the left and right keypoint need.

    Returns
    -------
    Joint or None
        None when no pair passes (the person cannot be located from the legs).
    """
    for name, left, right in JOINT_PRIORITY:
        s_left, s_right = pose.scores[left], pose.scores[right]
        if s_left >= keypoint_threshold and s_right >= keypoint_threshold:
            uv = 0.5 * (pose.keypoints[left] + pose.keypoints[right])
            if np.all(np.isfinite(uv)):
                return Joint(name=name, uv=uv, score=float(min(s_left, s_right)))
    return None
