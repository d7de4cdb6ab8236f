# Parameters of human_tracker's calibrate_camera_lidar (node private namespace ~ and the offline
# script's --params file), mirroring human_tracker.core.calibration.CalibrationParams key for key.
# Unknown keys and out-of-range values are refused with the key named.

# cv2.aruco predefined dictionary of the printed marker. Unit: name. Default: DICT_4X4_50.
dictionary: DICT_4X4_50
# Id of the marker on the box; -1 takes any marker (the largest in the image).
# Unit: -. Range: >= -1. Default: 0.
marker_id: 0
# Side of the black marker square as printed (without the white margin). Unit: m. Range: > 0. Default: 0.15.
marker_size_m: 0.15
# Beams within +- this angle of 0 deg measure the box face (median of r cos(theta)).
# Unit: deg. Range: (0, 45]. Default: 2.0.
beam_half_width_deg: 2.0
# Fewer valid beams in that window refuse the scan. Unit: beams. Range: >= 1. Default: 3.
min_beams: 3
# Image/scan pairs averaged before the result is written. Unit: frames. Range: >= 1. Default: 30.
frames: 30
# Largest stamp difference of an image and the scan paired with it. Unit: s. Range: > 0. Default: 0.1.
max_pair_dt_s: 0.1
# Height of the marker centre above the LiDAR scan plane (gives dz = this + y_a; the paper has no dz).
# Unit: m. Range: finite. Default: 0.0.
marker_height_above_lidar_m: 0.0
# Parent frame of the published transform (the LiDAR). Unit: frame name. Default: laser.
parent_frame: laser
# Child frame of the published transform (the camera body frame, x forward). Unit: frame name.
# Default: camera_link.
child_frame: camera_link
# The child frame is an optical frame (z forward, x right, y down): the optical rotation
# yaw=-pi/2, roll=-pi/2 is added. Unit: bool. Default: false.
child_is_optical: false
# A standard deviation over the frames above this is warned about. Unit: m. Range: > 0. Default: 0.02.
max_spread_m: 0.02
# Period of tf/static_transform_publisher in the launch snippet. Unit: ms. Range: >= 1. Default: 100.
publish_period_ms: 100
