"""Camera-LiDAR extrinsic calibration with an ArUco marker on a box in front of the robot.

Set-up (the paper's): a box stands straight ahead of the LiDAR with its face perpendicular to the
LiDAR's x axis; an ArUco marker is fixed on that face with its centre on the LiDAR's x axis; the
camera's axes are parallel to the LiDAR's (camera_link x forward, y left, z up).

* The marker's pose comes from ``cv2.aruco.ArucoDetector`` + ``cv2.solvePnP`` (IPPE_SQUARE, marker side
  ``marker_size_m``): its centre (x_a, y_a, z_a) in the camera optical frame (x right, y down, z
  forward), metres.
* The LiDAR distance d to the box face is the median of r * cos(theta) over the valid beams with
  |theta| <= ``beam_half_width_deg`` (robust to a stray beam), metres.
* Offsets of the camera in the LiDAR frame: dx = d - z_a, dy = x_a (the paper's equations), and the
  height dz = ``marker_height_above_lidar_m`` + y_a (not in the paper: needs the marker's height).
* Averaged over N frames, with their standard deviation; a YAML of the static transform and a
  roslaunch snippet (``tf/static_transform_publisher``) are written from the result.
"""
from __future__ import annotations

import math
import os
import re
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence
from xml.sax.saxutils import escape, quoteattr

import cv2
import numpy as np
import yaml

from social_common.params import require

#: Rotation (yaw, pitch, roll) of an optical frame (z forward, x right, y down) in a body frame.
OPTICAL_YPR = (-math.pi / 2, 0.0, -math.pi / 2)

#: A frame id under the ROS graph resource name rules: '/'-separated names, each a letter followed
#: by letters, digits or underscores; one leading '/' (tf1 style) allowed, no '~', no trailing '/'.
_GRAPH_NAME = re.compile(r"/?[A-Za-z][A-Za-z0-9_]*(/[A-Za-z][A-Za-z0-9_]*)*")


class OutputPathError(ValueError):
    """An output path of the calibration cannot be written as asked (the message says why)."""


def is_graph_name(value: Any) -> bool:
    """True when ``value`` is a string following the ROS graph resource name rules (see above)."""
    return isinstance(value, str) and _GRAPH_NAME.fullmatch(value) is not None


@dataclass(frozen=True)
class CalibrationParams:
    """Parameters of the ArUco camera-LiDAR calibration; mirrors ``config/calibration.yaml``."""

    dictionary: str = "DICT_4X4_50"            # cv2.aruco predefined dictionary name
    marker_id: int = 0                         # id of the marker on the box; -1 = any (the largest)
    marker_size_m: float = 0.15                # side of the black marker square, m
    beam_half_width_deg: float = 2.0           # beams within +-this angle of 0 deg measure the face, deg
    min_beams: int = 3                         # fewer valid beams in the window: the scan is refused
    frames: int = 30                           # frames averaged before the result is written
    max_pair_dt_s: float = 0.1                 # largest image/scan stamp difference of a pair, s
    marker_height_above_lidar_m: float = 0.0   # height of the marker centre above the scan plane, m
    parent_frame: str = "laser"                # frame of the LiDAR (the transform's parent)
    child_frame: str = "camera_link"           # camera frame the transform publishes
    child_is_optical: bool = False             # child_frame is an optical frame (adds the optical rotation)
    max_spread_m: float = 0.02                 # a larger standard deviation is warned about, m
    publish_period_ms: int = 100               # static_transform_publisher period, ms

    def validate(self) -> None:
        """Raise :class:`~social_common.params.ParameterError` naming the first bad key."""
        name = str(self.dictionary)
        require(name.startswith("DICT_") and hasattr(cv2.aruco, name), "dictionary",
                f"must name a cv2.aruco predefined dictionary (e.g. DICT_4X4_50), got {self.dictionary!r}")
        require(isinstance(self.marker_id, int) and self.marker_id >= -1, "marker_id",
                f"must be an integer >= -1, got {self.marker_id!r}")
        require(math.isfinite(self.marker_size_m) and self.marker_size_m > 0, "marker_size_m",
                f"must be > 0, got {self.marker_size_m!r}")
        require(math.isfinite(self.beam_half_width_deg) and 0 < self.beam_half_width_deg <= 45,
                "beam_half_width_deg", f"must be in (0, 45], got {self.beam_half_width_deg!r}")
        for key in ("min_beams", "frames", "publish_period_ms"):
            value = getattr(self, key)
            require(isinstance(value, int) and value >= 1, key, f"must be an integer >= 1, got {value!r}")
        for key in ("max_pair_dt_s", "max_spread_m"):
            value = getattr(self, key)
            require(math.isfinite(value) and value > 0, key, f"must be > 0, got {value!r}")
        require(math.isfinite(self.marker_height_above_lidar_m), "marker_height_above_lidar_m",
                f"must be finite, got {self.marker_height_above_lidar_m!r}")
        for key in ("parent_frame", "child_frame"):
            value = getattr(self, key)
            require(is_graph_name(value), key,
                    "must be a frame name following the ROS graph name rules ('/'-separated names of "
                    f"letters, digits and '_', each starting with a letter), got {value!r}")
        require(self.parent_frame.lstrip("/") != self.child_frame.lstrip("/"), "child_frame",
                f"must differ from parent_frame, got {self.child_frame!r} for both")


@dataclass(frozen=True)
class MarkerObservation:
    """The marker's pose in one image, or why there is none.

    Parameters
    ----------
    position : np.ndarray (3,) or None
        Marker centre (x_a, y_a, z_a) in the camera optical frame, m.
    rotation : np.ndarray (3, 3) or None
        Marker axes in the optical frame (columns x, y, z; z out of the face towards the camera).
    marker_id : int or None
    reason : str
        Empty when found.
    """

    position: Optional[np.ndarray]
    rotation: Optional[np.ndarray]
    marker_id: Optional[int]
    reason: str = ""

    @property
    def tilt_deg(self) -> float:
        """Angle between the marker normal and the optical axis, degrees (0 = face-on)."""
        if self.rotation is None:
            return float("nan")
        return float(np.degrees(np.arccos(np.clip(-self.rotation[2, 2], -1.0, 1.0))))


class MarkerDetector:
    """Finds the calibration marker and solves its pose.

    Parameters
    ----------
    params : CalibrationParams
    camera_matrix : np.ndarray (3, 3)
        K of the image, pixels.
    distortion : np.ndarray
        D coefficients (may be empty).
    """

    def __init__(self, params: CalibrationParams, camera_matrix: np.ndarray,
                 distortion: Sequence[float] = ()) -> None:
        self.params = params
        self.camera_matrix = np.asarray(camera_matrix, dtype=np.float64).reshape(3, 3)
        dist = np.asarray(distortion, dtype=np.float64).reshape(-1)
        self.distortion = dist if dist.size in (4, 5, 8, 12, 14) else np.zeros(5)
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, params.dictionary))
        detector_params = cv2.aruco.DetectorParameters()
        # Without refinement corners sit on the contour pixels: ~1 % scale (depth) bias at 1 m.
        detector_params.cornerRefinementMethod = cv2.aruco.CORNER_REFINE_SUBPIX
        self._detector = cv2.aruco.ArucoDetector(dictionary, detector_params)
        s = params.marker_size_m / 2.0
        # ArUco corner order: top-left, top-right, bottom-right, bottom-left (marker y up).
        self._object_points = np.array([[-s, s, 0], [s, s, 0], [s, -s, 0], [-s, -s, 0]], dtype=np.float64)

    def observe(self, image: np.ndarray) -> MarkerObservation:
        """Detect the marker in ``image`` (mono8 or 3-channel uint8) and solve its pose."""
        gray = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_RGB2GRAY)
        corners, ids, _ = self._detector.detectMarkers(gray)
        if ids is None or len(ids) == 0:
            return MarkerObservation(None, None, None, "no ArUco marker found")
        ids = ids.reshape(-1)
        wanted = [i for i in range(len(ids)) if self.params.marker_id in (-1, int(ids[i]))]
        if not wanted:
            return MarkerObservation(None, None, None, f"marker id {self.params.marker_id} not seen "
                                                       f"(seen: {sorted(int(i) for i in ids)})")
        best = max(wanted, key=lambda i: cv2.contourArea(corners[i].reshape(4, 2).astype(np.float32)))
        ok, rvec, tvec = cv2.solvePnP(self._object_points, corners[best].reshape(4, 2).astype(np.float64),
                                      self.camera_matrix, self.distortion, flags=cv2.SOLVEPNP_IPPE_SQUARE)
        if not ok or not np.all(np.isfinite(tvec)) or tvec[2, 0] <= 0:
            return MarkerObservation(None, None, int(ids[best]), "solvePnP failed")
        rotation, _ = cv2.Rodrigues(rvec)
        return MarkerObservation(tvec.reshape(3), rotation, int(ids[best]))


@dataclass(frozen=True)
class FrontDistance:
    """LiDAR distance to the box face, or why there is none.

    Parameters
    ----------
    distance_m : float or None
        Median of r * cos(theta) over the window, m.
    spread_m : float
        1.4826 * median absolute deviation of the window, m.
    beams : int
        Valid beams used.
    reason : str
    """

    distance_m: Optional[float]
    spread_m: float
    beams: int
    reason: str = ""


def front_distance(ranges: Sequence[float], angle_min: float, angle_increment: float, range_min: float,
                   range_max: float, params: CalibrationParams) -> FrontDistance:
    """Robust distance to the face straight ahead from one LaserScan's fields (rad, m).

    NaN/inf and out-of-range beams are skipped; a negative ``angle_increment`` is handled.
    """
    r = np.asarray(ranges, dtype=float)
    if r.size == 0 or not math.isfinite(angle_increment) or angle_increment == 0:
        return FrontDistance(None, float("nan"), 0, "empty scan or zero angle_increment")
    theta = angle_min + angle_increment * np.arange(r.size)
    theta = (theta + math.pi) % (2 * math.pi) - math.pi
    valid = (np.isfinite(r) & (r >= range_min) & (r <= range_max)
             & (np.abs(theta) <= math.radians(params.beam_half_width_deg)))
    n = int(np.count_nonzero(valid))
    if n < params.min_beams:
        return FrontDistance(None, float("nan"), n, f"{n} valid beams within +-{params.beam_half_width_deg} "
                                                    f"deg (need {params.min_beams})")
    x = r[valid] * np.cos(theta[valid])
    median = float(np.median(x))
    return FrontDistance(median, float(1.4826 * np.median(np.abs(x - median))), n)


def camera_offsets(marker_position: np.ndarray, distance_m: float,
                   params: CalibrationParams) -> np.ndarray:
    """(dx, dy, dz) of the camera in the LiDAR frame from one marker position and face distance, m."""
    x_a, y_a, z_a = (float(c) for c in marker_position)
    return np.array([distance_m - z_a, x_a, params.marker_height_above_lidar_m + y_a])


@dataclass(frozen=True)
class CalibrationResult:
    """Averaged offsets of the camera in the LiDAR frame.

    Parameters
    ----------
    offset_m : np.ndarray (3,)
        Mean (dx, dy, dz), m.
    std_m : np.ndarray (3,)
        Standard deviation over the frames, m.
    frames : int
    tilt_deg : float
        Mean angle between the marker normal and the optical axis (diagnostic), degrees.
    """

    offset_m: np.ndarray
    std_m: np.ndarray
    frames: int
    tilt_deg: float


@dataclass
class CalibrationAccumulator:
    """Collects per-frame offsets (dx, dy, dz) and averages them."""

    params: CalibrationParams
    offsets: List[np.ndarray] = field(default_factory=list)
    tilts: List[float] = field(default_factory=list)

    def add(self, observation: MarkerObservation, distance: FrontDistance) -> str:
        """Add one image/scan pair; returns "" when used, else the reason it was skipped."""
        if observation.position is None:
            return observation.reason
        if distance.distance_m is None:
            return distance.reason
        self.offsets.append(camera_offsets(observation.position, distance.distance_m, self.params))
        self.tilts.append(observation.tilt_deg)
        return ""

    @property
    def done(self) -> bool:
        """True once ``params.frames`` pairs were used."""
        return len(self.offsets) >= self.params.frames

    def result(self) -> Optional[CalibrationResult]:
        """Mean and spread of the offsets so far, or None before the first used frame."""
        if not self.offsets:
            return None
        data = np.array(self.offsets)
        return CalibrationResult(data.mean(axis=0), data.std(axis=0), len(data),
                                 float(np.nanmean(self.tilts)))


def transform_dict(result: CalibrationResult, params: CalibrationParams) -> Dict[str, Any]:
    """Plain mapping of the static transform (for YAML): frames, translation (m), rotation (rad), spread."""
    yaw, pitch, roll = OPTICAL_YPR if params.child_is_optical else (0.0, 0.0, 0.0)
    return {
        "parent_frame": params.parent_frame,
        "child_frame": params.child_frame,
        "translation_m": {k: round(float(v), 4) for k, v in zip("xyz", result.offset_m)},
        "rotation_rad": {"yaw": round(yaw, 6), "pitch": round(pitch, 6), "roll": round(roll, 6)},
        "std_m": {k: round(float(v), 4) for k, v in zip("xyz", result.std_m)},
        "frames": int(result.frames),
        "marker_tilt_deg": round(float(result.tilt_deg), 2),
        "params": {k: v for k, v in asdict(params).items()},
    }


def launch_snippet(result: CalibrationResult, params: CalibrationParams) -> str:
    """roslaunch XML publishing the transform with ``tf/static_transform_publisher``.

    Every value is XML-escaped (attribute values quoted with :func:`xml.sax.saxutils.quoteattr`, the
    comment's text escaped and free of ``--``), so no parameter can add markup.
    """
    yaw, pitch, roll = OPTICAL_YPR if params.child_is_optical else (0.0, 0.0, 0.0)
    x, y, z = (float(v) for v in result.offset_m)
    args = (f"{x:.4f} {y:.4f} {z:.4f} {yaw:.6f} {pitch:.6f} {roll:.6f} "
            f"{params.parent_frame} {params.child_frame} {params.publish_period_ms}")
    comment = escape(f"Camera-LiDAR extrinsics from calibrate_camera_lidar ({result.frames} frames, "
                     f"std x={result.std_m[0]:.4f} y={result.std_m[1]:.4f} z={result.std_m[2]:.4f} m).")
    while "--" in comment:
        comment = comment.replace("--", "- -")
    return (
        f"<!-- {comment} -->\n"
        "<launch>\n"
        f'  <node pkg={quoteattr("tf")} type={quoteattr("static_transform_publisher")} '
        f'name={quoteattr("camera_lidar_tf")}\n'
        f"        args={quoteattr(args)}/>\n"
        "</launch>\n")


def check_output_paths(paths: Sequence[str], force: bool = False) -> None:
    """Refuse output paths that cannot be written as asked.

    Each path's directory must exist; a path naming a directory is refused; an existing regular file
    is refused unless ``force`` (devices such as /dev/null are written to, never replaced); two
    outputs may not be the same regular file.

    Raises
    ------
    OutputPathError
        Naming the path and the problem (and ``--force`` / ``~force`` for an existing file).
    """
    seen: Dict[str, str] = {}
    for raw in paths:
        if not raw:
            raise OutputPathError("an output path is empty")
        path = Path(raw).expanduser()
        parent = path.parent if str(path.parent) else Path(".")
        if not parent.is_dir():
            raise OutputPathError(f"output {raw}: directory {parent} does not exist")
        if path.is_dir():
            raise OutputPathError(f"output {raw} is a directory")
        if path.exists() and path.is_file() and not force:
            raise OutputPathError(f"output {raw} exists; not overwritten without --force (node: ~force)")
        key = os.path.realpath(path)
        if key in seen and (path.is_file() or not path.exists()):
            raise OutputPathError(f"outputs {seen[key]} and {raw} are the same file")
        seen[key] = raw


def _open_output(path: str, force: bool):
    """Open for writing: a new file is created exclusively unless ``force`` (no race with the check)."""
    target = Path(path).expanduser()
    mode = "w" if force or (target.exists() and not target.is_file()) else "x"
    try:
        return open(target, mode, encoding="utf-8")
    except FileExistsError:
        raise OutputPathError(f"output {path} exists; not overwritten without --force (node: ~force)") \
            from None


def write_outputs(result: CalibrationResult, params: CalibrationParams, yaml_path: str,
                  launch_path: str, force: bool = False) -> List[str]:
    """Write the transform YAML and the launch snippet; returns warnings (e.g. a large spread).

    The paths are checked first (:func:`check_output_paths`); an existing file is replaced only
    with ``force``. Raises :class:`OutputPathError` (nothing written) otherwise.
    """
    check_output_paths([yaml_path, launch_path], force)
    warnings = [f"std of {axis} is {s:.4f} m > max_spread_m {params.max_spread_m} m: check the set-up"
                for axis, s in zip("xyz", result.std_m) if s > params.max_spread_m]
    header = ("# Static transform of the camera in the LiDAR frame from calibrate_camera_lidar\n"
              "# (ArUco marker on a box face: dx = d - z_a, dy = x_a, dz = marker height + y_a).\n")
    launch = launch_snippet(result, params)
    with _open_output(yaml_path, force) as stream:
        stream.write(header)
        yaml.safe_dump(transform_dict(result, params), stream, sort_keys=False)
    with _open_output(launch_path, force) as stream:
        stream.write(launch)
    return warnings
