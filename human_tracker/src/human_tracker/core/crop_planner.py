"""Image crops around candidate people, for a single-pose model that sees one person per input.

A candidate is a person the LiDAR already knows (a fused track or a leg detection) at a 3D position in
its own frame (z up: ``odom``, ``base_link``, the laser frame). Around it stands a box of half-width
``crop_half_width_m`` from ``crop_z_min_m`` to ``crop_z_max_m`` relative to the candidate's z; its eight
corners are moved into the colour optical frame with the given 4x4 transform and projected with the
camera intrinsics; the pixel box of the projections, enlarged by ``crop_margin`` and clipped to the
image, is the crop. Overlapping crops are merged, the nearest ``max_crops`` kept, and a full-frame pass
is added first (``full_frame_pass``) so that people the LiDAR missed are still seen.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from human_tracker.core.depth_projection import Intrinsics
from human_tracker.core.pose_estimator import box_iou
from human_tracker.core.pose_params import PoseDetectorParams

#: Corners closer to the camera plane than this are clamped (a box partly behind the camera), m.
_NEAR_M = 0.1


@dataclass(frozen=True)
class Crop:
    """A pixel box (u0, v0, u1, v1), end-exclusive, and the candidate's distance along the optical axis, m."""

    box: Tuple[int, int, int, int]
    distance_m: float


def candidate_crop(position: np.ndarray, camera_from_candidate: np.ndarray, intrinsics: Intrinsics,
                   image_width: int, image_height: int, params: PoseDetectorParams) -> Optional[Crop]:
    """Crop around one candidate person, or None when it is behind the camera, outside or too small.

    Parameters
    ----------
    position : np.ndarray, (3,)
        Candidate position in its own frame (z up), m.
    camera_from_candidate : np.ndarray, (4, 4)
        Homogeneous transform from the candidate's frame to the colour optical frame.
    intrinsics : Intrinsics
        Colour camera; scaled when its size differs from the image.
    image_width, image_height : int
        Colour image size, pixels.
    params : PoseDetectorParams
    """
    position = np.asarray(position, dtype=float).reshape(3)
    transform = np.asarray(camera_from_candidate, dtype=float).reshape(4, 4)
    if not (np.all(np.isfinite(position)) and np.all(np.isfinite(transform))):
        return None
    w = params.crop_half_width_m
    offsets = np.array([[dx, dy, dz] for dx in (-w, w) for dy in (-w, w)
                        for dz in (params.crop_z_min_m, params.crop_z_max_m)])
    corners = position + offsets
    cam = corners @ transform[:3, :3].T + transform[:3, 3]
    centre = transform[:3, :3] @ position + transform[:3, 3]
    if centre[2] <= _NEAR_M:
        return None
    z = np.maximum(cam[:, 2], _NEAR_M)
    sx, sy = image_width / intrinsics.width, image_height / intrinsics.height
    u = (intrinsics.fx * cam[:, 0] / z + intrinsics.cx) * sx
    v = (intrinsics.fy * cam[:, 1] / z + intrinsics.cy) * sy
    u0, u1, v0, v1 = u.min(), u.max(), v.min(), v.max()
    mu, mv = params.crop_margin * (u1 - u0), params.crop_margin * (v1 - v0)
    box = (int(max(0, np.floor(u0 - mu))), int(max(0, np.floor(v0 - mv))),
           int(min(image_width, np.ceil(u1 + mu))), int(min(image_height, np.ceil(v1 + mv))))
    if box[2] <= box[0] or box[3] <= box[1]:
        return None
    if max(box[2] - box[0], box[3] - box[1]) < params.crop_min_size_px:
        return None
    return Crop(box, float(centre[2]))


def merge_crops(crops: Sequence[Crop], merge_iou: float) -> List[Crop]:
    """Merge crops overlapping more than ``merge_iou`` into their union (nearest distance kept)."""
    merged: List[Crop] = []
    for crop in sorted(crops, key=lambda c: c.distance_m):
        for i, other in enumerate(merged):
            if box_iou(np.array(crop.box), np.array(other.box)) > merge_iou:
                a, b = crop.box, other.box
                merged[i] = Crop((min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3])),
                                 other.distance_m)
                break
        else:
            merged.append(crop)
    return merged


def plan_crops(candidates: Sequence[Tuple[np.ndarray, np.ndarray]], intrinsics: Intrinsics,
               image_width: int, image_height: int,
               params: PoseDetectorParams) -> List[Tuple[int, int, int, int]]:
    """The pixel boxes to run a single-pose model on for one frame.

    Parameters
    ----------
    candidates : sequence of (positions (N, 3), camera_from_frame (4, 4))
        Candidate positions grouped by frame with that frame's transform into the optical frame.
    intrinsics : Intrinsics
    image_width, image_height : int
    params : PoseDetectorParams

    Returns
    -------
    list of (u0, v0, u1, v1)
        The full frame first when ``full_frame_pass`` or when no crop is left, then up to
        ``max_crops`` crops, nearest first.
    """
    crops: List[Crop] = []
    for positions, transform in candidates:
        for position in np.asarray(positions, dtype=float).reshape(-1, 3):
            crop = candidate_crop(position, transform, intrinsics, image_width, image_height, params)
            if crop is not None:
                crops.append(crop)
    boxes = [c.box for c in merge_crops(crops, params.crop_merge_iou)[:params.max_crops]]
    if params.full_frame_pass or not boxes:
        boxes.insert(0, (0, 0, image_width, image_height))
    return boxes
