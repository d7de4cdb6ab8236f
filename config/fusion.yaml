# Parameters of the `fusion` node (human_tracker): asynchronous Kalman fusion of LiDAR leg detections
# (`legs`) and camera person detections (`camera_people`) into `people` (human_tracker/People).
# Mirrors human_tracker.core.tracker_params (TrackerParams + FusionNodeParams); unknown keys or
# out-of-range values stop the node at startup naming the key. A unit test checks these defaults.

# --- node ------------------------------------------------------------------------------------------
# fixed_frame: frame the tracker runs and publishes in; every batch is transformed into it by TF at
# its stamp. string, non-empty. Default odom.
fixed_frame: odom
# min_publish_rate_hz: `people` is published at least this often, also when no batch arrives (an
# empty list when nobody is tracked). Hz, (0, 1000]. Default 5.0.
min_publish_rate_hz: 5.0
# tf_timeout: how long a TF lookup may wait for the transform at a batch's stamp before the batch is
# dropped with a throttled warning. s, [0, 1]. Default 0.05.
tf_timeout: 0.05
# legs_timeout: once a `legs` message has arrived, none for this long means the leg detector died or
# hangs (it publishes one per scan, also when it sees nobody): `people` is then not published (throttled
# warning) until legs arrive again, so the navigator's people watchdog stops the robot instead of it
# driving on "nobody here" where only the camera's narrow view is still watched. s, [0, 60] (0 = off).
# Default 0.5.
legs_timeout: 0.5

# --- motion and measurement model ------------------------------------------------------------------
# sigma_a: white-acceleration noise of the constant-velocity model (per axis). m/s^2, > 0. Default 1.0.
sigma_a: 0.3
# r_lidar_std: position standard deviation of a LiDAR leg detection; R_lidar = r_lidar_std^2 I.
# m, > 0. Default 0.12.
r_lidar_std: 0.12
# r_camera_std: position standard deviation of a camera detection; R_camera = r_camera_std^2 I.
# m, > 0. Default 0.2.
r_camera_std: 0.2
# use_detection_covariance: use each detection's own covariance instead of R_lidar / R_camera (falls
# back to them for a non-finite or non-positive-definite covariance). bool. Default false.
use_detection_covariance: true
lidar_extra_std: 0.15
camera_extra_std: 0.03
# initial_velocity_std: velocity standard deviation of a new track. m/s, > 0. Default 1.0.
initial_velocity_std: 1.0

# --- association and life cycle --------------------------------------------------------------------
# gate_probability: probability mass of the chi-square (2 dof) Mahalanobis gate; 0.99 -> d^2 <= 9.21.
# (0, 1). Default 0.99.
gate_probability: 0.99
# confirm_hits: detections that confirm a tentative track (one LiDAR plus one camera detection
# agreeing confirm at once). integer >= 1. Default 3.
confirm_hits: 5
confirm_min_confidence: 0.45
# max_age: a confirmed track without detections for this long is deleted. s, > 0. Default 1.0.
max_age: 1.0
static_max_age: 2.0
# tentative_max_age: a tentative track without detections for this long is deleted. s, > 0.
# Default 0.5.
tentative_max_age: 0.5
# max_position_std: a track whose position standard deviation (worst axis) exceeds this is deleted.
# m, > 0. Default 1.0.
max_position_std: 1.5
# confidence_smoothing: weight of a new detection's confidence in a track's running confidence.
# (0, 1]. Default 0.3.
confidence_smoothing: 0.3

# --- false-positive correction (the paper's): LiDAR-only tracks the camera should see but does not
# camera_miss_limit: a track never seen by the camera is rejected as a false positive after this many
# consecutive camera frames in whose view and range it stood without being detected; its confidence
# falls linearly meanwhile. A rejected track is never published; it keeps absorbing the LiDAR's
# detections of the same object (so no new track starts there) and dies like a tentative track once
# the LiDAR stops seeing it; a camera detection restores it. integer >= 0 (0 disables). Default 5.
camera_miss_limit: 5
camera_occlusion_radius: 0.25
# camera_hfov_deg: horizontal field of view of the colour camera. deg, (0, 180). Default 69.0
# (RealSense D435 colour).
camera_hfov_deg: 69.0
# camera_fov_margin_deg: margin inside each FoV edge where a person may be cut off and is not
# expected to be detected. deg, >= 0 and < camera_hfov_deg / 2. Default 4.0.
camera_fov_margin_deg: 4.0
# camera_min_range: nearer than this the camera is not expected to see a whole person. m, >= 0 and
# < camera_max_range. Default 0.5.
camera_min_range: 0.5
# camera_max_range: farther than this the camera is not expected to see a person (depth too noisy).
# m, > 0. Default 5.0.
camera_max_range: 5.0

# --- static / moving -------------------------------------------------------------------------------
# static_speed_enter: a moving track becomes static below this speed. m/s, >= 0, < static_speed_exit.
# Default 0.15.
static_speed_enter: 0.15
# static_speed_exit: a static track becomes moving above this speed. m/s, > 0. Default 0.3.
static_speed_exit: 0.3

# --- time ------------------------------------------------------------------------------------------
# reorder_window: batches are held this long behind the newest stamp seen and applied in stamp order,
# so a camera frame arriving after a newer scan still counts; later ones are rejected (never used to
# predict backwards). Output lags by this much. s, >= 0 (0: apply at once), < clock_jump_back.
# Default 0.15.
reorder_window: 0.15
# clock_jump_back: a batch older than the tracker's time (the newest stamp accepted) by more than
# this is off the time line: a bag loop, a simulator restart, or one badly stamped batch; it is not
# used (warned with its own stamp and topic). s, > 0. Default 1.0.
clock_jump_back: 1.0
# max_future_jump: a batch newer than the tracker's time by more than this is off the time line too.
# s, > reorder_window. Default 2.0.
max_future_jump: 2.0
# clock_jump_confirm: the tracker resets onto a new time line (all tracks dropped, ids keep counting
# up) only when this many consecutive off-time-line batches agree on it; they are then applied. ROS
# time itself jumping back (/clock) resets at once. 1 = reset on a single batch. integer >= 1.
# Default 3.
clock_jump_confirm: 3

# --- plausibility ----------------------------------------------------------------------------------
# max_detection_range: detections farther than this from their sensor are dropped (counted,
# throttled warning). m, > 0. Default 30.0.
max_detection_range: 30.0
# max_speed: a published person's speed is limited to this (velocity scaled down, counted,
# throttled warning). m/s, > 0. Default 5.0.
max_speed: 5.0

# --- implementation --------------------------------------------------------------------------------
# kalman_backend: "numpy" (predict/update vectorised over all tracks, the result stored in each
# track's filterpy KalmanFilter) or "filterpy" (KalmanFilter.predict/update per track; same numbers,
# slower, see the benchmark). Default numpy.
kalman_backend: numpy
