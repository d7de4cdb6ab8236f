# Parameters of the human_tracker pose_detector node (private namespace ~), mirroring
# human_tracker.core.pose_params.PoseDetectorParams key for key (a unit test checks the defaults).
# Unknown keys and out-of-range values stop the node at startup with the key named.

# Path of the MoveNet ONNX model: MultiPose Lightning (int32 [1,H,W,3] -> [1,6,56]) or SinglePose
# Lightning/Thunder (int32/uint8 [1,192|256,192|256,3] -> [1,1,17,3]); the family is read from the
# model. Unit: file path. Range: an existing file. Default: "" (must be set, e.g. in the launch file).
model_path: ""
# onnxruntime intra-op threads. Unit: threads. Range: >= 0 (0 = onnxruntime's default). Default: 1.
intra_op_threads: 1
# Minimum person score (MultiPose: the model's score; SinglePose: mean keypoint score).
# Unit: -. Range: [0, 1]. Default: 0.25.
person_threshold: 0.25
# Minimum score of both keypoints of the locating joint pair (hip, then knee, then ankle).
# Unit: -. Range: [0, 1]. Default: 0.3 (MoveNet scores come in steps 0.299, 0.365, ...).
keypoint_threshold: 0.3
# Poses of different passes (full frame, crops) whose boxes overlap by more IoU are one person.
# Unit: -. Range: [0, 1]. Default: 0.5.
duplicate_iou: 0.5
# Side of the square depth window at the joint whose valid median is the depth.
# Unit: px. Range: odd >= 1. Default: 5.
depth_window_px: 5
# Side of the window tried once when the first holds no valid depth (a hole).
# Unit: px. Range: odd >= depth_window_px. Default: 15.
depth_window_wide_px: 15
# Depths below are invalid. Unit: m. Range: >= 0. Default: 0.2.
min_depth_m: 0.2
# Depths above are invalid. Unit: m. Range: > min_depth_m. Default: 8.0.
max_depth_m: 8.0
# Largest relative difference of the colour and depth aspect ratios for which depth coordinates are
# rescaled; a larger mismatch refuses the frame. Unit: -. Range: >= 0. Default: 0.01.
aspect_tolerance: 0.01
# A depth image with a smaller share of valid pixels (finite, within [min_depth_m, max_depth_m]) is
# depth-blind: its frame is published with coverage PARTIAL ("no information", not "nobody"), as is
# a frame with a person seen in colour but without valid depth at the locating joint; the fusion
# counts no camera misses for such frames. Unit: -. Range: [0, 1]. Default: 0.01.
min_valid_depth_fraction: 0.01
# Subpixel disparity accuracy s of the D435i depth RMS model Z^2 * s / (f * B).
# Unit: px. Range: > 0. Default: 0.08.
depth_subpixel: 0.08
# Stereo baseline B of the depth camera. Unit: m. Range: > 0. Default: 0.05 (D435i).
stereo_baseline_m: 0.05
# Standard deviation of the joint's pixel position (keypoint jitter). Unit: px. Range: >= 0. Default: 4.0.
pixel_jitter_px: 4.0
# Floor of the lateral and depth standard deviations. Unit: m. Range: >= 0. Default: 0.03.
min_sigma_m: 0.03
# SinglePose: also run the model on the whole frame (people the LiDAR missed).
# Unit: bool. Default: true.
full_frame_pass: true
# SinglePose: most crops around candidate people per frame, nearest first. Unit: -. Range: >= 0. Default: 4.
max_crops: 4
# Half-width of the box around a candidate (in the candidate's frame). Unit: m. Range: > 0. Default: 0.45.
crop_half_width_m: 0.45
# Bottom of the box relative to the candidate's z (LiDAR plane above the floor). Unit: m. Default: -0.6.
crop_z_min_m: -0.6
# Top of the box relative to the candidate's z. Unit: m. Range: > crop_z_min_m. Default: 1.9.
crop_z_max_m: 1.9
# Fraction of the crop size added on every side. Unit: -. Range: >= 0. Default: 0.1.
crop_margin: 0.1
# Crops whose longer side is smaller are skipped (too far to be read). Unit: px. Range: >= 0. Default: 48.
crop_min_size_px: 48
# Crops overlapping by more IoU are merged into their union. Unit: -. Range: [0, 1]. Default: 0.6.
crop_merge_iou: 0.6
# Candidates on `people` / `legs` older than this relative to the image are ignored.
# Unit: s. Range: >= 0. Default: 0.5.
candidate_max_age_s: 0.5
# Most frames processed per second; the newest synchronised frame is always the one taken.
# Unit: Hz. Range: > 0. Default: 10.0.
max_rate_hz: 10.0
# ApproximateTimeSynchronizer slop between colour, depth and camera_info stamps.
# Unit: s. Range: >= 0. Default: 0.05.
sync_slop_s: 0.05
# SinglePose: crops around the fused tracks on `people`. Unit: bool. Default: true.
use_people: true
# SinglePose: crops around the LiDAR leg detections on `legs`. Unit: bool. Default: true.
use_legs: true
# Publish ~debug_image (rgb8) with the keypoints and chosen joints drawn. Unit: bool. Default: false.
publish_debug_image: false
