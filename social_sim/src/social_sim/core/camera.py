"""RGB-D person-detector emulation (an Intel D435i running a pose estimator), without rendering.

A person is detected when its body centre is inside the horizontal field of view and the depth range
and at least ``min_visible_fraction`` of its torso width is not hidden by walls, tall obstacles or
other people (a fan of sight lines across the torso). The measurement is made the way the real
pipeline makes it: a keypoint pixel column ``u`` with jitter ``keypoint_jitter_px`` and a depth ``Z``
with the D435i RMS error ``Z^2 * subpixel / (f * B)``, then back-projected. The reported covariance is
the first-order propagation of those two errors into the optical (x, z) plane:

    x = (u - cx) Z / f,   J = [[Z / f, x / Z], [0, 1]],   cov_xz = J diag(sigma_u^2, sigma_Z^2) J^T

Frames: ``camera_link`` is REP-103 (x forward, y left, z up) at the mount pose; the detections are in
``camera_color_optical_frame`` (z forward, x right, y down). The optical axis is horizontal (no pitch).
A frame captured at ``stamp`` is delivered ``latency`` seconds later (``release_time``) and keeps its
capture stamp, as a real driver does.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np

from human_tracker.core.types import SOURCE_CAMERA, Detection, DetectionBatch
from social_common.params import require

from social_common.raycast import ray_circle_distances, ray_segment_distances

#: Frame id of the detections (the D435i colour optical frame).
OPTICAL_FRAME = "camera_color_optical_frame"


@dataclass(frozen=True)
class CameraParams:
    """Camera mount, field of view, noise model and detector behaviour."""

    mount_x: float = 0.15                 # m, camera_link in base_link
    mount_y: float = 0.0                  # m
    mount_z: float = 0.5                  # m
    mount_yaw: float = 0.0                # rad
    horizontal_fov: float = math.radians(87.0)  # rad, D435i colour/depth overlap
    min_range: float = 0.3                # m, optical depth Z
    max_range: float = 5.0                # m
    rate_hz: float = 10.0                 # detector frames per simulated second
    focal_px: float = 615.0               # px, f
    baseline: float = 0.05                # m, B
    subpixel: float = 0.08                # px, disparity RMS of the depth model
    keypoint_jitter_px: float = 1.5       # px, 1-sigma keypoint column jitter
    miss_rate: float = 0.05               # probability a visible person is not detected in a frame
    latency: float = 0.1                  # s from capture to delivery
    false_positive_rate: float = 0.0      # mean false detections per frame (Poisson)
    target_height: float = 1.0            # m above the floor of the reported body point (hip centre)
    torso_half_width: float = 0.2         # m, half width used for occlusion by walls and people
    min_visible_fraction: float = 0.5     # fraction of the torso width that must be in sight
    occluder_min_height: float = 1.0      # m, obstacles lower than this do not hide a torso

    def validate(self) -> None:
        require(0.0 < self.horizontal_fov < math.pi, "horizontal_fov",
                f"must be in (0, pi) rad, got {self.horizontal_fov}")
        require(0.0 < self.min_range < self.max_range, "min_range",
                f"must be > 0 and < max_range ({self.max_range}), got {self.min_range}")
        for name in ("rate_hz", "focal_px", "baseline", "torso_half_width"):
            require(getattr(self, name) > 0.0, name, f"must be > 0, got {getattr(self, name)}")
        for name in ("subpixel", "keypoint_jitter_px", "latency", "false_positive_rate"):
            require(getattr(self, name) >= 0.0, name, f"must be >= 0, got {getattr(self, name)}")
        for name in ("miss_rate", "min_visible_fraction"):
            require(0.0 <= getattr(self, name) <= 1.0, name, f"must be in [0, 1], got {getattr(self, name)}")

    def depth_sigma(self, z: np.ndarray | float) -> np.ndarray | float:
        """D435i depth RMS error at optical depth ``z`` (m): Z^2 * subpixel / (f * B), m."""
        return np.asarray(z) ** 2 * self.subpixel / (self.focal_px * self.baseline)


@dataclass(frozen=True)
class CameraDetection:
    """One emulated person detection.

    Attributes
    ----------
    position : np.ndarray, shape (3,)
        (x right, y down, z forward) in ``camera_color_optical_frame``, m.
    covariance : np.ndarray, shape (2, 2)
        Covariance of the optical (x, z) pair (lateral, depth), m^2.
    confidence : float
        0..1.
    true_id : int
        Ground-truth person id; -1 for a false positive.
    """

    position: np.ndarray
    covariance: np.ndarray
    confidence: float
    true_id: int


@dataclass(frozen=True)
class CameraFrame:
    """All detections of one captured frame."""

    stamp: float                           # s, capture time
    release_time: float                    # s, when the detector delivers it (stamp + latency)
    camera_pose: Tuple[float, float, float]  # camera_link (x, y, yaw) in map at capture
    detections: List[CameraDetection] = field(default_factory=list)

    def to_detection_batch(self) -> DetectionBatch:
        """The frame as the tracker's :class:`DetectionBatch` (source CAMERA, optical frame)."""
        return DetectionBatch(self.stamp, OPTICAL_FRAME, SOURCE_CAMERA,
                              [Detection(d.position, d.covariance, d.confidence, SOURCE_CAMERA)
                               for d in self.detections])


class Camera:
    """Emulated camera + person detector.

    Parameters
    ----------
    params : CameraParams
    rng : np.random.Generator
        Noise, misses and false positives (the simulation owns the seed).
    """

    #: Sight lines per person across its torso for the occlusion test.
    SIGHT_LINES = 5

    def __init__(self, params: CameraParams, rng: np.random.Generator) -> None:
        params.validate()
        self.params = params
        self._rng = rng

    def visible(self, camera_pose: Tuple[float, float, float], people: np.ndarray, seg_a: np.ndarray,
                seg_b: np.ndarray, circles: np.ndarray) -> np.ndarray:
        """Which people (N, 2) in ``map`` the camera at ``camera_pose`` can see; bool (N,).

        ``seg_a``/``seg_b``/``circles`` are the occluders (already filtered by height).
        """
        p = self.params
        n = len(people)
        if n == 0:
            return np.zeros(0, dtype=bool)
        cx, cy, cyaw = camera_pose
        rel = people - [cx, cy]
        c, s = math.cos(cyaw), math.sin(cyaw)
        depth = rel[:, 0] * c + rel[:, 1] * s                 # along the optical axis
        lateral = -rel[:, 0] * s + rel[:, 1] * c               # to the left
        bearing = np.arctan2(lateral, depth)
        in_view = (np.abs(bearing) <= p.horizontal_fov / 2.0) & (depth >= p.min_range) & (depth <= p.max_range)
        if not in_view.any():
            return in_view
        # Sight lines to points across each torso, perpendicular to the line of sight.
        dist = np.hypot(rel[:, 0], rel[:, 1])
        perp = np.column_stack([-rel[:, 1], rel[:, 0]]) / np.maximum(dist, 1e-9)[:, None]
        offsets = np.linspace(-1.0, 1.0, self.SIGHT_LINES) * p.torso_half_width
        targets = people[:, None, :] + offsets[None, :, None] * perp[:, None, :]   # (N, S, 2)
        vec = targets.reshape(-1, 2) - [cx, cy]
        length = np.hypot(vec[:, 0], vec[:, 1])
        dirs = vec / np.maximum(length, 1e-9)[:, None]
        blocked = np.zeros(len(dirs), dtype=bool)
        if len(seg_a):
            blocked |= ray_segment_distances(np.array([cx, cy]), dirs, seg_a, seg_b).min(axis=1) < length
        if len(circles):
            blocked |= ray_circle_distances(np.array([cx, cy]), dirs, circles).min(axis=1) < length
        if n > 1:
            bodies = np.column_stack([people, np.full(n, p.torso_half_width)])
            t = ray_circle_distances(np.array([cx, cy]), dirs, bodies)               # (N*S, N)
            owner = np.repeat(np.arange(n), self.SIGHT_LINES)
            t[np.arange(len(dirs)), owner] = np.inf                                  # not hidden by itself
            blocked |= t.min(axis=1) < length
        seen = (~blocked).reshape(n, self.SIGHT_LINES).mean(axis=1)
        return in_view & (seen >= p.min_visible_fraction)

    def _measure(self, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Noisy optical positions (K, 3) and (x, z) covariances (K, 2, 2) of true points."""
        p, rng = self.params, self._rng
        f = p.focal_px
        u = f * x / z + rng.normal(0.0, p.keypoint_jitter_px, len(z))   # px from the principal point
        v = f * y / z + rng.normal(0.0, p.keypoint_jitter_px, len(z))
        zm = np.maximum(z + rng.normal(0.0, 1.0, len(z)) * p.depth_sigma(z), 1e-3)
        xm, ym = u * zm / f, v * zm / f
        sig_u2, sig_z2 = p.keypoint_jitter_px ** 2, p.depth_sigma(zm) ** 2
        a, b = zm / f, xm / zm                                   # dx/du, dx/dZ
        cov = np.zeros((len(z), 2, 2))
        cov[:, 0, 0] = a * a * sig_u2 + b * b * sig_z2
        cov[:, 0, 1] = cov[:, 1, 0] = b * sig_z2
        cov[:, 1, 1] = sig_z2
        return np.column_stack([xm, ym, zm]), cov

    def capture(self, stamp: float, camera_pose: Tuple[float, float, float], people: np.ndarray,
                ids: np.ndarray, seg_a: np.ndarray, seg_b: np.ndarray, circles: np.ndarray) -> CameraFrame:
        """Detections of one frame captured at ``stamp`` (s) from ``camera_pose`` (camera_link in map).

        Parameters
        ----------
        people : np.ndarray, shape (N, 2)
            True body positions in ``map``, m.
        ids : np.ndarray, shape (N,)
            Their ids.
        seg_a, seg_b, circles
            Occluders (walls and obstacles taller than ``occluder_min_height``).
        """
        p, rng = self.params, self._rng
        people = np.asarray(people, dtype=float).reshape(-1, 2)
        seen = self.visible(camera_pose, people, seg_a, seg_b, circles)
        keep = seen & (rng.random(len(people)) >= p.miss_rate)
        cx, cy, cyaw = camera_pose
        rel = people[keep] - [cx, cy]
        c, s = math.cos(cyaw), math.sin(cyaw)
        z = rel[:, 0] * c + rel[:, 1] * s
        x = -(-rel[:, 0] * s + rel[:, 1] * c)                   # optical x is to the right
        true_ids = [int(i) for i in np.asarray(ids)[keep]]
        n_fp = int(rng.poisson(p.false_positive_rate)) if p.false_positive_rate > 0.0 else 0
        if n_fp:
            fz = rng.uniform(p.min_range, p.max_range, n_fp)
            fx = fz * np.tan(rng.uniform(-p.horizontal_fov / 2.0, p.horizontal_fov / 2.0, n_fp))
            z, x = np.concatenate([z, fz]), np.concatenate([x, fx])
            true_ids += [-1] * n_fp
        y = np.full(len(z), p.mount_z - p.target_height)        # optical y points down
        detections = []
        if len(z):
            pos, cov = self._measure(x, y, z)
            true_conf = np.clip(0.95 - 0.05 * pos[:, 2] + rng.normal(0.0, 0.03, len(z)), 0.3, 1.0)
            fp_conf = rng.uniform(0.3, 0.6, len(z))
            for k, tid in enumerate(true_ids):
                detections.append(CameraDetection(pos[k], cov[k], float(true_conf[k] if tid >= 0 else fp_conf[k]),
                                                  tid))
        return CameraFrame(stamp, stamp + p.latency, tuple(float(v) for v in camera_pose), detections)
