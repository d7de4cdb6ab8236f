"""Parameters of the camera person detector (MoveNet pose, depth lookup, deprojection, crops, node).

One flat frozen dataclass mirrors ``config/pose_detector.yaml`` key for key (a unit test checks that the
defaults agree) and is the private parameter namespace of the ``pose_detector`` node.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from social_common.params import require


@dataclass(frozen=True)
class PoseDetectorParams:
    """Parameters of the pose detector; units in the field comments."""

    # --- model ---
    model_path: str = ""              # path of the MoveNet ONNX file (MultiPose or SinglePose)
    intra_op_threads: int = 1         # onnxruntime intra-op threads; 0 = onnxruntime's default
    person_threshold: float = 0.25    # minimum person score (SinglePose: mean keypoint score), 0..1
    keypoint_threshold: float = 0.3   # minimum keypoint score for the hip/knee/ankle pair, 0..1
    duplicate_iou: float = 0.5        # poses of different passes whose boxes overlap more are one person
    # --- depth lookup and deprojection ---
    depth_window_px: int = 5          # side of the square depth window at the joint, px (odd)
    depth_window_wide_px: int = 15    # side of the window tried once when the first has no valid depth
    min_depth_m: float = 0.2          # depth values below are invalid, m
    max_depth_m: float = 8.0          # depth values above are invalid, m
    aspect_tolerance: float = 0.01    # relative difference of colour/depth aspect ratios still rescaled
    min_valid_depth_fraction: float = 0.01  # fewer valid depth pixels: the frame is depth-blind, 0..1
    # --- covariance ---
    depth_subpixel: float = 0.08      # D435i subpixel disparity accuracy in the RMS model Z^2*s/(f*B)
    stereo_baseline_m: float = 0.05   # stereo baseline B of the depth camera, m
    pixel_jitter_px: float = 4.0      # std dev of the joint's pixel position, px
    min_sigma_m: float = 0.03         # floor of both standard deviations, m
    # --- crops for SinglePose models ---
    full_frame_pass: bool = True      # also run the model on the whole frame
    max_crops: int = 4                # crops around candidate people per frame (nearest first)
    crop_half_width_m: float = 0.45   # half-width of the box around a candidate, m (candidate frame)
    crop_z_min_m: float = -0.6        # bottom of the box relative to the candidate's z, m
    crop_z_max_m: float = 1.9         # top of the box relative to the candidate's z, m
    crop_margin: float = 0.1          # fraction of the crop size added on every side
    crop_min_size_px: int = 48        # crops smaller than this (longer side, px) are skipped
    crop_merge_iou: float = 0.6       # crops overlapping more are merged into their union
    candidate_max_age_s: float = 0.5  # LiDAR people/legs older than this (vs the image) are ignored, s
    # --- node ---
    max_rate_hz: float = 10.0         # most frames processed per second (the newest is always taken)
    sync_slop_s: float = 0.05         # ApproximateTimeSynchronizer slop between colour/depth/info, s
    use_people: bool = True           # SinglePose: crops around fused tracks on `people`
    use_legs: bool = True             # SinglePose: crops around LiDAR detections on `legs`
    publish_debug_image: bool = False  # publish ~debug_image with the keypoints drawn

    def validate(self) -> None:
        """Raise :class:`~social_common.params.ParameterError` naming the first bad key."""
        require(isinstance(self.model_path, str), "model_path", "must be a string")
        require(isinstance(self.intra_op_threads, int) and self.intra_op_threads >= 0,
                "intra_op_threads", f"must be an integer >= 0, got {self.intra_op_threads!r}")
        for key in ("person_threshold", "keypoint_threshold", "duplicate_iou", "crop_merge_iou",
                    "min_valid_depth_fraction"):
            value = getattr(self, key)
            require(math.isfinite(value) and 0.0 <= value <= 1.0, key, f"must be in [0, 1], got {value!r}")
        for key in ("depth_window_px", "depth_window_wide_px"):
            value = getattr(self, key)
            require(isinstance(value, int) and value >= 1 and value % 2 == 1, key,
                    f"must be an odd integer >= 1, got {value!r}")
        require(self.depth_window_wide_px >= self.depth_window_px, "depth_window_wide_px",
                f"must be >= depth_window_px ({self.depth_window_px}), got {self.depth_window_wide_px}")
        for key in ("min_depth_m", "aspect_tolerance", "pixel_jitter_px", "min_sigma_m", "crop_margin",
                    "candidate_max_age_s", "sync_slop_s"):
            value = getattr(self, key)
            require(math.isfinite(value) and value >= 0.0, key, f"must be finite and >= 0, got {value!r}")
        for key in ("max_depth_m", "depth_subpixel", "stereo_baseline_m", "crop_half_width_m",
                    "max_rate_hz"):
            value = getattr(self, key)
            require(math.isfinite(value) and value > 0.0, key, f"must be finite and > 0, got {value!r}")
        require(self.max_depth_m > self.min_depth_m, "max_depth_m",
                f"must exceed min_depth_m ({self.min_depth_m}), got {self.max_depth_m}")
        require(math.isfinite(self.crop_z_min_m) and math.isfinite(self.crop_z_max_m)
                and self.crop_z_max_m > self.crop_z_min_m, "crop_z_max_m",
                f"must be finite and exceed crop_z_min_m ({self.crop_z_min_m}), got {self.crop_z_max_m}")
        for key in ("max_crops", "crop_min_size_px"):
            value = getattr(self, key)
            require(isinstance(value, int) and value >= 0, key, f"must be an integer >= 0, got {value!r}")
