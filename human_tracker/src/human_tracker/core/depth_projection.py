"""From a pose's joint pixel and the aligned depth image to a 3D point and its covariance.

* Depth at the joint = median of the valid (finite, non-zero, within [min, max]) pixels of a small
  window; if the window holds none (a hole, typical at silhouettes), one wider window is tried.
* Depth images come as 16UC1 (millimetres, RealSense default) or 32FC1 (metres); both are read here.
* A depth image whose size differs from the colour image is used when the aspect ratios agree (pixel
  coordinates are rescaled); otherwise the frame is refused with a reason.
* Deprojection uses the colour camera_info intrinsics (the depth is aligned to colour). Lens
  distortion: with non-zero plumb_bob / rational_polynomial coefficients the pixel is undistorted
  first (cv2.undistortPoints); other models are ignored (RealSense colour streams publish zeros).
* Covariance over the optical frame's (x, z) (lateral, depth), m^2: depth RMS of the D435i stereo
  model sigma_z = Z^2 * s / (f * B) (s subpixel accuracy, f focal length in pixels from K, B baseline),
  pixel jitter sigma_u on the lateral axis, propagated through x = (u - cx) * Z / fx.
* A frame is *complete* only when it could have seen every person in view: the depth image is not
  blind (at least ``min_valid_depth_fraction`` valid pixels) and every person seen in colour was
  located. An incomplete frame means "no information", not "nobody" (issue 12, D1).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Sequence, Tuple

import cv2
import numpy as np

from human_tracker.core.keypoints import Joint, Pose, select_joint
from human_tracker.core.pose_params import PoseDetectorParams
from human_tracker.core.types import SOURCE_CAMERA, Detection

_UNDISTORTABLE = ("plumb_bob", "rational_polynomial", "")


class IntrinsicsError(ValueError):
    """camera_info intrinsics cannot be used (zero focal length, NaN, wrong size)."""


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics of the colour camera (ROS camera_info convention).

    Parameters
    ----------
    fx, fy, cx, cy : float
        Pixels.
    width, height : int
        Image size the intrinsics belong to, pixels.
    distortion : np.ndarray
        Coefficients D (may be empty).
    distortion_model : str
        camera_info ``distortion_model``.
    """

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int
    distortion: np.ndarray = field(default_factory=lambda: np.zeros(0))
    distortion_model: str = "plumb_bob"

    @classmethod
    def from_k(cls, k: Sequence[float], width: int, height: int, d: Sequence[float] = (),
               distortion_model: str = "plumb_bob") -> "Intrinsics":
        """Build from the row-major 3x3 ``K`` of camera_info; raise :class:`IntrinsicsError` if unusable."""
        k = np.asarray(k, dtype=float).reshape(-1)
        if k.size != 9 or not np.all(np.isfinite(k)):
            raise IntrinsicsError(f"camera_info K must be 9 finite numbers, got {k.tolist()}")
        if k[0] <= 0 or k[4] <= 0:
            raise IntrinsicsError(f"camera_info K has fx={k[0]}, fy={k[4]}: camera not calibrated")
        if width <= 0 or height <= 0:
            raise IntrinsicsError(f"camera_info size {width}x{height} is empty")
        return cls(float(k[0]), float(k[4]), float(k[2]), float(k[5]), int(width), int(height),
                   np.asarray(d, dtype=float).reshape(-1), distortion_model)

    def matrix(self) -> np.ndarray:
        """3x3 camera matrix K."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    @property
    def has_distortion(self) -> bool:
        """True when D has non-zero coefficients of a model cv2 can undo."""
        return (self.distortion_model in _UNDISTORTABLE and self.distortion.size in (4, 5, 8, 12, 14)
                and bool(np.any(self.distortion != 0.0)))


def depth_to_metres(depth: np.ndarray) -> np.ndarray:
    """Depth image to float32 metres: uint16 is millimetres (16UC1), float32 is metres (32FC1)."""
    if depth.dtype == np.uint16:
        return depth.astype(np.float32) * np.float32(0.001)
    if depth.dtype == np.float32:
        return depth
    raise ValueError(f"depth image must be uint16 (16UC1, mm) or float32 (32FC1, m), got {depth.dtype}")


def depth_scale(colour_shape: Tuple[int, int], depth_shape: Tuple[int, int],
                aspect_tolerance: float) -> Optional[Tuple[float, float]]:
    """Factors (sx, sy) from colour to depth pixels, or None when the aspect ratios disagree.

    Parameters
    ----------
    colour_shape, depth_shape : (height, width)
    aspect_tolerance : float
        Largest relative difference of width/height ratios still accepted.
    """
    ch, cw = colour_shape
    dh, dw = depth_shape
    if min(ch, cw, dh, dw) <= 0:
        return None
    if abs((cw / ch) / (dw / dh) - 1.0) > aspect_tolerance:
        return None
    return dw / cw, dh / ch


def median_depth(depth_m: np.ndarray, u: float, v: float, window_px: int, min_depth_m: float,
                 max_depth_m: float) -> Optional[float]:
    """Median of the valid depths in the ``window_px`` square centred on pixel (u, v), metres.

    Valid = finite, > 0 and within [min_depth_m, max_depth_m]. None when the window holds none or lies
    outside the image.
    """
    height, width = depth_m.shape[:2]
    if not (np.isfinite(u) and np.isfinite(v)):
        return None
    cu, cv = int(round(u)), int(round(v))
    half = window_px // 2
    u0, u1 = max(0, cu - half), min(width, cu + half + 1)
    v0, v1 = max(0, cv - half), min(height, cv + half + 1)
    if u1 <= u0 or v1 <= v0:
        return None
    window = depth_m[v0:v1, u0:u1]
    valid = window[np.isfinite(window) & (window > 0) & (window >= min_depth_m) & (window <= max_depth_m)]
    return float(np.median(valid)) if valid.size else None


def undistort_pixel(u: float, v: float, intrinsics: Intrinsics) -> Tuple[float, float]:
    """Pixel of the ideal (distortion-free) pinhole camera with the same K, pixels."""
    if not intrinsics.has_distortion:
        return u, v
    k = intrinsics.matrix()
    point = cv2.undistortPoints(np.array([[[u, v]]], dtype=np.float64), k, intrinsics.distortion, P=k)
    return float(point[0, 0, 0]), float(point[0, 0, 1])


def deproject(u: float, v: float, depth_m: float, intrinsics: Intrinsics) -> np.ndarray:
    """Pixel (u, v) at depth Z to the point (x, y, z) in the colour optical frame, metres.

    The optical frame has x right, y down, z forward (REP 103 ``*_optical_frame``).
    """
    u, v = undistort_pixel(u, v, intrinsics)
    return np.array([(u - intrinsics.cx) * depth_m / intrinsics.fx,
                     (v - intrinsics.cy) * depth_m / intrinsics.fy,
                     depth_m])


def lateral_depth_covariance(u: float, depth_m: float, intrinsics: Intrinsics,
                             params: PoseDetectorParams) -> np.ndarray:
    """2x2 covariance of (x, z) in the optical frame, m^2, from the depth model and pixel jitter.

    sigma_z = max(Z^2 * depth_subpixel / (fx * stereo_baseline_m), min_sigma_m); with
    x = (u - cx) * Z / fx: var x = (Z / fx)^2 sigma_u^2 + ((u - cx) / fx)^2 sigma_z^2 and
    cov(x, z) = ((u - cx) / fx) sigma_z^2 (floored at min_sigma_m on the x axis too).
    """
    sigma_z = max(depth_m ** 2 * params.depth_subpixel / (intrinsics.fx * params.stereo_baseline_m),
                  params.min_sigma_m)
    slope = (u - intrinsics.cx) / intrinsics.fx
    var_x = (depth_m / intrinsics.fx * params.pixel_jitter_px) ** 2 + (slope * sigma_z) ** 2
    var_x = max(var_x, params.min_sigma_m ** 2)
    cov_xz = slope * sigma_z ** 2
    return np.array([[var_x, cov_xz], [cov_xz, sigma_z ** 2]])


@dataclass(frozen=True)
class Localisation:
    """Outcome for one pose: a detection, or the reason there is none.

    Parameters
    ----------
    pose : Pose
    joint : Joint or None
        The locating joint (None when no hip/knee/ankle pair passed the threshold).
    detection : Detection or None
        position (x, y, z) in the colour optical frame, m; covariance over (x, z), m^2.
    depth_m : float or None
        Depth used, m.
    reason : str
        Why there is no detection ("" when there is one).
    """

    pose: Pose
    joint: Optional[Joint]
    detection: Optional[Detection]
    depth_m: Optional[float]
    reason: str = ""


@dataclass(frozen=True)
class FrameLocalisation:
    """All outcomes of one frame; ``error`` is set when the whole frame was refused.

    ``valid_depth_fraction`` is the share of depth pixels that are valid (finite, within
    [min_depth_m, max_depth_m]; sampled on a grid) and ``min_valid_depth_fraction`` the threshold
    below which the depth image counts as blind.
    """

    results: List[Localisation]
    error: str = ""
    valid_depth_fraction: float = 1.0
    min_valid_depth_fraction: float = 0.0

    @property
    def detections(self) -> List[Detection]:
        """The detections of the located people."""
        return [r.detection for r in self.results if r.detection is not None]

    @property
    def unlocated(self) -> int:
        """People seen in colour (a locating joint found) whose depth was unusable."""
        return sum(1 for r in self.results if r.joint is not None and r.detection is None)

    @property
    def depth_blind(self) -> bool:
        """The depth image has (almost) no valid pixel: nobody could have been located."""
        return self.valid_depth_fraction < self.min_valid_depth_fraction

    @property
    def complete(self) -> bool:
        """The frame could have seen every person in view: depth not blind, everybody located.

        An incomplete frame is "no information", not "nobody": Detections ``coverage`` PARTIAL.
        """
        return not self.error and not self.depth_blind and self.unlocated == 0

    def incomplete_reason(self) -> str:
        """Why the frame is not complete ("" when it is)."""
        if self.error:
            return self.error
        if self.depth_blind:
            return (f"only {100 * self.valid_depth_fraction:.1f} % of the depth pixels are valid "
                    f"(< min_valid_depth_fraction {self.min_valid_depth_fraction})")
        if self.unlocated:
            return f"{self.unlocated} person(s) seen without valid depth at the locating joint"
        return ""


#: Every n-th pixel in both directions is looked at for :func:`valid_depth_fraction`.
DEPTH_SAMPLE_STRIDE = 4


def valid_depth_fraction(depth_m: np.ndarray, min_depth_m: float, max_depth_m: float,
                         stride: int = DEPTH_SAMPLE_STRIDE) -> float:
    """Share (0..1) of valid depth pixels (finite, within [min, max] m) on a ``stride`` grid."""
    sample = depth_m[::stride, ::stride]
    if sample.size == 0:
        return 0.0
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(sample) & (sample >= min_depth_m) & (sample <= max_depth_m) & (sample > 0)
    return float(np.count_nonzero(valid)) / float(sample.size)


def localise_poses(poses: Sequence[Pose], depth: np.ndarray, colour_shape: Tuple[int, int],
                   intrinsics: Intrinsics, params: PoseDetectorParams) -> FrameLocalisation:
    """Locate every pose in 3D: joint, depth lookup (widened once over holes), deprojection, covariance.

    Parameters
    ----------
    poses : sequence of Pose
        Keypoints in colour pixels.
    depth : np.ndarray, (Hd, Wd) uint16 mm or float32 m
        Depth aligned to the colour image (possibly at another resolution with the same aspect).
    colour_shape : (height, width)
        Size of the colour image the poses come from.
    intrinsics : Intrinsics
        Of the colour image; rescaled when camera_info's size differs from the colour image.
    params : PoseDetectorParams

    Returns
    -------
    FrameLocalisation
        ``error`` names the problem when the frame is refused (depth/colour aspect mismatch, bad dtype).
    """
    try:
        depth_m = depth_to_metres(depth)
    except ValueError as exc:
        return FrameLocalisation([], str(exc))
    scale = depth_scale(colour_shape, depth_m.shape[:2], params.aspect_tolerance)
    if scale is None:
        return FrameLocalisation([], f"depth image {depth_m.shape[1]}x{depth_m.shape[0]} and colour image "
                                     f"{colour_shape[1]}x{colour_shape[0]} have different aspect ratios")
    k_scale = depth_scale(colour_shape, (intrinsics.height, intrinsics.width), params.aspect_tolerance)
    if k_scale is None:
        return FrameLocalisation([], f"camera_info size {intrinsics.width}x{intrinsics.height} does not "
                                     f"match the colour image {colour_shape[1]}x{colour_shape[0]}")
    fraction = valid_depth_fraction(depth_m, params.min_depth_m, params.max_depth_m)
    results = []
    for pose in poses:
        joint = select_joint(pose, params.keypoint_threshold)
        if joint is None:
            results.append(Localisation(pose, None, None, None, "no hip, knee or ankle pair above "
                                        f"keypoint_threshold {params.keypoint_threshold}"))
            continue
        u, v = float(joint.uv[0]), float(joint.uv[1])
        # Pixel centres scale as (u + 0.5) * s - 0.5.
        du, dv = (u + 0.5) * scale[0] - 0.5, (v + 0.5) * scale[1] - 0.5
        z = median_depth(depth_m, du, dv, params.depth_window_px, params.min_depth_m, params.max_depth_m)
        if z is None:
            z = median_depth(depth_m, du, dv, params.depth_window_wide_px, params.min_depth_m,
                             params.max_depth_m)
        if z is None:
            results.append(Localisation(pose, joint, None, None,
                                        f"no valid depth within {params.depth_window_wide_px} px of the "
                                        f"{joint.name} at ({u:.0f}, {v:.0f})"))
            continue
        ku, kv = (u + 0.5) * k_scale[0] - 0.5, (v + 0.5) * k_scale[1] - 0.5
        position = deproject(ku, kv, z, intrinsics)
        covariance = lateral_depth_covariance(ku, z, intrinsics, params)
        confidence = float(np.clip(pose.score, 0.0, 1.0))
        detection = Detection(position, covariance, confidence, SOURCE_CAMERA)
        results.append(Localisation(pose, joint, detection, z))
    return FrameLocalisation(results, valid_depth_fraction=fraction,
                             min_valid_depth_fraction=params.min_valid_depth_fraction)
