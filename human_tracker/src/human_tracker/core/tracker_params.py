"""Parameters of the asynchronous fusion tracker (one frozen dataclass, checked by ``validate``).

``config/fusion.yaml`` mirrors these defaults key by key (a unit test checks that they agree).
"""
from __future__ import annotations

from dataclasses import dataclass

from social_common.params import ParameterError, require

#: Allowed values of :attr:`TrackerParams.kalman_backend`.
KALMAN_BACKENDS = ("numpy", "filterpy")


@dataclass(frozen=True)
class TrackerParams:
    """Tuning of :class:`human_tracker.core.tracker.Tracker`.

    Attributes
    ----------
    sigma_a : float
        White-acceleration noise of the constant-velocity model, m/s^2 (per axis).
    r_lidar_std : float
        Position standard deviation of a LiDAR (leg) detection, m; ``R_lidar = r_lidar_std^2 I``.
    r_camera_std : float
        Position standard deviation of a camera detection, m; ``R_camera = r_camera_std^2 I``.
    use_detection_covariance : bool
        Use each detection's own covariance instead of ``R_lidar`` / ``R_camera`` (falls back to
        them when the detection's covariance is not finite and positive definite).
    lidar_extra_std : float
        With ``use_detection_covariance``: standard deviation added in quadrature (``+ s^2 I``) to
        every LiDAR detection's own covariance, for what it leaves out (where the body centre is
        relative to the legs), m.
    camera_extra_std : float
        The same for camera detections (hip keypoint vs body centre, stamp error), m.
    initial_velocity_std : float
        Velocity standard deviation of a new track, m/s.
    gate_probability : float
        Probability mass of the chi-square (2 dof) Mahalanobis gate, 0..1 exclusive.
    confirm_hits : int
        Detections of confidence >= ``confirm_min_confidence`` needed to confirm a tentative track
        (a LiDAR and a camera detection agreeing confirm at once).
    confirm_min_confidence : float
        Detections below this confidence (a lone leg: half its leg probability) update a track but
        do not count towards ``confirm_hits``, 0..1.
    max_age : float
        A confirmed moving track not updated for this long is deleted, s.
    static_max_age : float
        A confirmed static track (``is_static``) is deleted when not updated for the longer of
        this and ``max_age``, s.
    tentative_max_age : float
        A tentative track not updated for this long is deleted, s.
    max_position_std : float
        A track whose position standard deviation (largest axis) exceeds this is deleted, m.
    confidence_smoothing : float
        Weight of a new detection's confidence in the track's running confidence, 0..1.
    camera_miss_limit : int
        A track never seen by the camera is rejected as a false positive after this many
        consecutive camera frames that should have seen it (inside FoV and range) but did not
        (the paper's false-positive correction); its confidence falls linearly meanwhile. A
        rejected track is never reported and dies once the LiDAR stops seeing it. 0 disables.
    camera_occlusion_radius : float
        A track whose line of sight from the camera passes within this distance of a nearer track
        is hidden behind that person: no camera miss is counted for it, m (0: never).
    camera_hfov_deg : float
        Horizontal field of view of the camera, degrees.
    camera_fov_margin_deg : float
        Margin inside each FoV edge where a person may be cut off and is not expected to be seen, deg.
    camera_min_range : float
        Nearer than this the camera is not expected to see a person, m.
    camera_max_range : float
        Farther than this the camera is not expected to see a person, m.
    static_speed_enter : float
        A moving track becomes static when its speed drops below this, m/s.
    static_speed_exit : float
        A static track becomes moving when its speed rises above this, m/s (> enter: hysteresis).
    reorder_window : float
        Batches are held this long (in stamp time, behind the newest stamp seen) and applied in
        stamp order, so a late camera frame still counts; 0 applies at once, s.
    clock_jump_back : float
        A batch older than the tracker's time (the newest stamp accepted) by more than this is off
        the time line (bag loop, sim restart, or one badly stamped batch). Smaller lags are rejected
        as out of order, s.
    max_future_jump : float
        A batch newer than the tracker's time by more than this is off the time line too, s.
    clock_jump_confirm : int
        Off-time-line batches are not used; the tracker resets onto a new time line only when this
        many consecutive batches agree on it (each within ``clock_jump_back`` behind /
        ``max_future_jump`` ahead of the newest of them); they are then applied. 1 resets on a single
        batch (the behaviour before issue 12).
    max_detection_range : float
        Detections farther than this from their sensor (the origin of their batch's frame) are
        implausible: dropped and counted, m.
    max_speed : float
        A published track's speed is limited to this (the velocity is scaled down, the position kept),
        counted, m/s.
    kalman_backend : str
        ``"numpy"`` (vectorised over tracks, results stored in each track's filterpy
        KalmanFilter) or ``"filterpy"`` (``KalmanFilter.predict``/``update`` per track).
    """

    sigma_a: float = 0.3
    r_lidar_std: float = 0.12
    r_camera_std: float = 0.2
    use_detection_covariance: bool = True
    lidar_extra_std: float = 0.15
    camera_extra_std: float = 0.03
    initial_velocity_std: float = 1.0
    gate_probability: float = 0.99
    confirm_hits: int = 5
    confirm_min_confidence: float = 0.45
    max_age: float = 1.0
    static_max_age: float = 2.0
    tentative_max_age: float = 0.5
    max_position_std: float = 1.5
    confidence_smoothing: float = 0.3
    camera_miss_limit: int = 5
    camera_occlusion_radius: float = 0.25
    camera_hfov_deg: float = 69.0
    camera_fov_margin_deg: float = 4.0
    camera_min_range: float = 0.5
    camera_max_range: float = 5.0
    static_speed_enter: float = 0.15
    static_speed_exit: float = 0.3
    reorder_window: float = 0.15
    clock_jump_back: float = 1.0
    max_future_jump: float = 2.0
    clock_jump_confirm: int = 3
    max_detection_range: float = 30.0
    max_speed: float = 5.0
    kalman_backend: str = "numpy"

    def validate(self) -> None:
        """Raise :class:`ParameterError` naming the first key that is out of range."""
        for name in ("sigma_a", "r_lidar_std", "r_camera_std", "initial_velocity_std", "max_age",
                     "tentative_max_age", "static_max_age", "max_position_std", "camera_hfov_deg", "camera_max_range",
                     "static_speed_exit", "clock_jump_back", "max_future_jump", "max_detection_range",
                     "max_speed"):
            value = getattr(self, name)
            require(isinstance(value, (int, float)) and value > 0 and value < float("inf"),
                    name, f"must be a finite number > 0, got {value!r}")
        for name in ("camera_fov_margin_deg", "camera_min_range", "static_speed_enter",
                     "reorder_window", "lidar_extra_std", "camera_extra_std",
                     "camera_occlusion_radius"):
            value = getattr(self, name)
            require(isinstance(value, (int, float)) and 0 <= value < float("inf"),
                    name, f"must be a finite number >= 0, got {value!r}")
        require(0.0 < self.gate_probability < 1.0, "gate_probability",
                f"must be in (0, 1), got {self.gate_probability!r}")
        require(isinstance(self.confirm_min_confidence, (int, float))
                and 0.0 <= self.confirm_min_confidence <= 1.0, "confirm_min_confidence",
                f"must be in [0, 1], got {self.confirm_min_confidence!r}")
        require(0.0 < self.confidence_smoothing <= 1.0, "confidence_smoothing",
                f"must be in (0, 1], got {self.confidence_smoothing!r}")
        for name in ("confirm_hits", "camera_miss_limit", "clock_jump_confirm"):
            value = getattr(self, name)
            require(isinstance(value, int) and not isinstance(value, bool), name,
                    f"must be an integer, got {value!r}")
        require(self.confirm_hits >= 1, "confirm_hits", f"must be >= 1, got {self.confirm_hits}")
        require(self.clock_jump_confirm >= 1, "clock_jump_confirm",
                f"must be >= 1, got {self.clock_jump_confirm}")
        require(self.reorder_window < self.max_future_jump, "max_future_jump",
                f"must be > reorder_window ({self.reorder_window}), got {self.max_future_jump}")
        require(self.camera_miss_limit >= 0, "camera_miss_limit",
                f"must be >= 0, got {self.camera_miss_limit}")
        require(self.camera_hfov_deg < 180.0, "camera_hfov_deg",
                f"must be < 180, got {self.camera_hfov_deg}")
        require(2.0 * self.camera_fov_margin_deg < self.camera_hfov_deg, "camera_fov_margin_deg",
                f"must be less than half of camera_hfov_deg, got {self.camera_fov_margin_deg}")
        require(self.camera_min_range < self.camera_max_range, "camera_min_range",
                f"must be < camera_max_range ({self.camera_max_range}), got {self.camera_min_range}")
        require(self.static_speed_enter < self.static_speed_exit, "static_speed_enter",
                f"must be < static_speed_exit ({self.static_speed_exit}), "
                f"got {self.static_speed_enter}")
        require(self.reorder_window < self.clock_jump_back, "reorder_window",
                f"must be < clock_jump_back ({self.clock_jump_back}), got {self.reorder_window}")
        require(self.kalman_backend in KALMAN_BACKENDS, "kalman_backend",
                f"must be one of {', '.join(KALMAN_BACKENDS)}, got {self.kalman_backend!r}")


@dataclass(frozen=True)
class FusionNodeParams:
    """ROS-side settings of the ``fusion`` node (the rest of its parameters are TrackerParams).

    Attributes
    ----------
    fixed_frame : str
        Frame the tracker runs and publishes in (REP-105: ``odom`` is continuous).
    min_publish_rate_hz : float
        ``people`` is published at least this often (an empty list when nobody), Hz.
    tf_timeout : float
        How long a TF lookup may wait for the transform at a batch's stamp, s.
    legs_timeout : float
        Once a ``legs`` message has arrived, none for this long (the leg detector died or hangs) stops
        the ``people`` output until legs arrive again, s; 0 = off.
    """

    fixed_frame: str = "odom"
    min_publish_rate_hz: float = 5.0
    tf_timeout: float = 0.05
    legs_timeout: float = 0.5

    def validate(self) -> None:
        """Raise :class:`ParameterError` naming the first key that is out of range."""
        require(isinstance(self.fixed_frame, str) and self.fixed_frame.strip("/") != "",
                "fixed_frame", f"must be a non-empty frame id, got {self.fixed_frame!r}")
        require(0.0 < self.min_publish_rate_hz <= 1000.0, "min_publish_rate_hz",
                f"must be in (0, 1000], got {self.min_publish_rate_hz!r}")
        require(0.0 <= self.tf_timeout <= 1.0, "tf_timeout",
                f"must be in [0, 1], got {self.tf_timeout!r}")
        require(0.0 <= self.legs_timeout <= 60.0, "legs_timeout",
                f"must be in [0, 60], got {self.legs_timeout!r}")


__all__ = ["TrackerParams", "FusionNodeParams", "ParameterError", "KALMAN_BACKENDS"]
