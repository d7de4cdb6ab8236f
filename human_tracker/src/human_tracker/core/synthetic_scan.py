"""Synthetic laser scans of circles (legs, posts) and line segments (walls), for tests and benchmarks.

Cast with the workspace's one ray caster, :func:`social_common.raycast.cast_rays`.
"""
from __future__ import annotations

from typing import Optional, Sequence, Tuple

import numpy as np

from human_tracker.core.scan import Scan
from social_common.raycast import cast_rays


def render_synthetic_scan(circles: Sequence[Tuple[float, float, float]] = (),
                          segments: Sequence[Tuple[float, float, float, float]] = (),
                          n_beams: int = 768, angle_min: float = -2.356194490,
                          angle_increment: float = 0.006135923, range_min: float = 0.03,
                          range_max: float = 11.0, noise_std: float = 0.0,
                          rng: Optional[np.random.Generator] = None) -> Scan:
    """Ray-cast a scan of circles (legs, posts) and line segments (walls) around the laser.

    Parameters
    ----------
    circles : sequence of (cx, cy, radius)
        Metres, laser frame.
    segments : sequence of (x0, y0, x1, y1)
        Metres, laser frame.
    n_beams, angle_min, angle_increment : int, float, float
        Beam layout (radians); the defaults are the data set's 768-beam, 270-degree laser.
    range_min, range_max : float
        Metres; beams without a hit get ``inf``.
    noise_std : float
        Standard deviation of Gaussian range noise (m), needs ``rng``.
    rng : numpy Generator, optional
    """
    ang = angle_min + angle_increment * np.arange(n_beams)
    directions = np.column_stack((np.cos(ang), np.sin(ang)))
    segs = np.asarray(segments, dtype=float).reshape(-1, 4)
    best = cast_rays(np.zeros(2), directions, segs[:, :2], segs[:, 2:],
                     np.asarray(circles, dtype=float).reshape(-1, 3))
    if noise_std > 0:
        rng = np.random.default_rng(0) if rng is None else rng
        best = best + rng.normal(0.0, noise_std, n_beams)
    best = np.where(best <= range_max, best, np.inf)
    return Scan(best, angle_min, angle_min + angle_increment * (n_beams - 1), angle_increment,
                range_min, range_max)
