"""Two-leg gait: where each pedestrian's legs are, given the body trajectory.

Each person has two leg circles. While walking, one leg is in stance (planted, zero speed) and the other
swings from its lift-off point to a landing target for one step of duration T (0.5-0.6 s); then they
swap. The swing follows s(u) = u - sin(2 pi u) / (2 pi), u in [0, 1], whose speed 1 - cos(2 pi u) peaks at
twice the mean; a stride is 2 v T, so the mean swing speed is 2 v and the peak is ~4 v, as in human
gait. The landing target is re-computed every update from the current body velocity
(body position at the end of the step + half a step ahead + half the stance width sideways), so the
legs re-synchronise with the body every step even when it turns or changes speed, and the mid-point of
the two legs equals the body position at every foot strike. A person slower than ``standing_speed``
brings both feet beside the body (one or two steps) and then keeps both legs planted.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from social_common.params import require

#: Lateral side of each foot: index 0 is the left leg (+n), index 1 the right leg (-n).
_SIDE = np.array([1.0, -1.0])


@dataclass(frozen=True)
class GaitParams:
    """Leg geometry and gait timing; each person draws its values uniformly from the ranges."""

    leg_radius_min: float = 0.05       # m, leg circle radius at LiDAR height
    leg_radius_max: float = 0.07       # m
    stance_width_min: float = 0.20     # m, lateral centre-to-centre distance of the legs
    stance_width_max: float = 0.35     # m
    step_duration_min: float = 0.50    # s, one step (one swing of one leg)
    step_duration_max: float = 0.60    # s
    standing_speed: float = 0.15       # m/s, below it a person stops stepping once its feet are set
    plant_tolerance: float = 0.05      # m, a foot this close to its standing spot counts as set

    def validate(self) -> None:
        for lo, hi in (("leg_radius_min", "leg_radius_max"), ("stance_width_min", "stance_width_max"),
                       ("step_duration_min", "step_duration_max")):
            a, b = getattr(self, lo), getattr(self, hi)
            require(a > 0.0, lo, f"must be > 0, got {a}")
            require(b >= a, hi, f"must be >= {lo} ({a}), got {b}")
        require(self.standing_speed > 0.0, "standing_speed", f"must be > 0, got {self.standing_speed}")
        require(self.plant_tolerance > 0.0, "plant_tolerance", f"must be > 0, got {self.plant_tolerance}")


def sample_leg_geometry(params: GaitParams, rng: np.random.Generator, n: int) -> tuple[np.ndarray, ...]:
    """Leg radius (m), stance width (m) and step duration (s) of ``n`` people, uniform in the ranges."""
    return (rng.uniform(params.leg_radius_min, params.leg_radius_max, n),
            rng.uniform(params.stance_width_min, params.stance_width_max, n),
            rng.uniform(params.step_duration_min, params.step_duration_max, n))


def swing_profile(u: np.ndarray) -> np.ndarray:
    """Fraction of the swing distance covered at step phase ``u`` in [0, 1]."""
    return u - np.sin(2.0 * math.pi * u) / (2.0 * math.pi)


class Gait:
    """Leg state of N people, advanced together.

    Parameters
    ----------
    leg_radius, stance_width, step_duration : np.ndarray, shape (N,)
        Per-person leg radius (m), stance width (m) and step duration (s).
    positions : np.ndarray, shape (N, 2)
        Initial body positions in ``map``, m; people start standing with both legs set.
    headings : np.ndarray, shape (N,)
        Initial facing, rad.
    standing_speed, plant_tolerance : float
        See :class:`GaitParams`.
    """

    def __init__(self, leg_radius: np.ndarray, stance_width: np.ndarray, step_duration: np.ndarray,
                 positions: np.ndarray, headings: np.ndarray, standing_speed: float,
                 plant_tolerance: float) -> None:
        self.leg_radius = np.asarray(leg_radius, dtype=float)
        self.stance_width = np.asarray(stance_width, dtype=float)
        self.step_duration = np.asarray(step_duration, dtype=float)
        self.standing_speed = standing_speed
        self.plant_tolerance = plant_tolerance
        self.heading = np.asarray(headings, dtype=float).copy()
        n = len(self.heading)
        self.feet = self._stand_targets(np.asarray(positions, dtype=float))   # (N, 2 legs, 2)
        self.stance = np.zeros(n, dtype=int)          # index of the planted leg while stepping
        self.phase = np.zeros(n)                      # u in [0, 1) of the current step
        self.stepping = np.zeros(n, dtype=bool)
        self.liftoff = self.feet[:, 1].copy()         # where the swing leg left the ground

    @classmethod
    def sample(cls, params: GaitParams, positions: np.ndarray, headings: np.ndarray,
               rng: np.random.Generator) -> "Gait":
        """Gait for N people with leg geometry and timing drawn from ``params`` ranges."""
        radius, width, step = sample_leg_geometry(params, rng, len(positions))
        return cls(radius, width, step, positions, headings, params.standing_speed, params.plant_tolerance)

    def _normals(self) -> tuple[np.ndarray, np.ndarray]:
        h = np.stack([np.cos(self.heading), np.sin(self.heading)], axis=1)
        return h, np.stack([-h[:, 1], h[:, 0]], axis=1)

    def _stand_targets(self, positions: np.ndarray) -> np.ndarray:
        _, n = self._normals()
        return positions[:, None, :] + _SIDE[None, :, None] * (self.stance_width / 2.0)[:, None, None] \
            * n[:, None, :]

    def _landing(self, positions: np.ndarray, velocities: np.ndarray, remaining: np.ndarray,
                 leg: np.ndarray) -> np.ndarray:
        """Landing target (N, 2) of leg ``leg`` when the step ends ``remaining`` seconds from now."""
        h, n = self._normals()
        speed = np.linalg.norm(velocities, axis=1)
        walking = speed >= self.standing_speed
        ahead = np.where(walking, speed * self.step_duration / 2.0, 0.0)
        return (positions + velocities * remaining[:, None] + h * ahead[:, None]
                + (_SIDE[leg] * self.stance_width / 2.0)[:, None] * n)

    def update(self, positions: np.ndarray, velocities: np.ndarray, dt: float) -> None:
        """Advance the legs by ``dt`` seconds to match bodies now at ``positions`` moving at ``velocities``.

        Parameters
        ----------
        positions, velocities : np.ndarray, shape (N, 2)
            Body position (m) and velocity (m/s) in ``map`` at the end of the interval.
        dt : float
            s.
        """
        n = len(positions)
        if n == 0:
            return
        speed = np.linalg.norm(velocities, axis=1)
        moving = speed > 0.05
        self.heading = np.where(moving, np.arctan2(velocities[:, 1], velocities[:, 0]), self.heading)
        idx = np.arange(n)

        self.phase = np.where(self.stepping, self.phase + dt / self.step_duration, 0.0)
        finished = self.stepping & (self.phase >= 1.0)
        if finished.any():
            swing = 1 - self.stance
            land = self._landing(positions, velocities, np.zeros(n), swing)
            self.feet[idx[finished], swing[finished]] = land[finished]
            self.stance = np.where(finished, swing, self.stance)
            self.phase = np.where(finished, self.phase - 1.0, self.phase)
        # Who steps now: walkers, and standers whose feet are not where a standing person's feet are.
        stand = self._stand_targets(positions)
        off = np.linalg.norm(self.feet - stand, axis=2)                       # (N, 2)
        unsettled = off.max(axis=1) > self.plant_tolerance
        want = (speed >= self.standing_speed) | unsettled
        starting = want & (~self.stepping | finished)
        stopping = ~want & (self.stepping & finished | ~self.stepping)
        if starting.any():
            fresh = starting & ~self.stepping
            # A step from rest swings the leg that is farther from where it has to go.
            first = np.argmax(off, axis=1)
            self.stance = np.where(fresh, 1 - first, self.stance)
            self.phase = np.where(fresh, 0.0, self.phase)
            swing = 1 - self.stance
            self.liftoff = np.where(starting[:, None], self.feet[idx, swing], self.liftoff)
            self.stepping = self.stepping | starting
        if stopping.any():
            self.stepping = self.stepping & ~stopping
            self.phase = np.where(stopping, 0.0, self.phase)
        if self.stepping.any():
            swing = 1 - self.stance
            remaining = (1.0 - self.phase) * self.step_duration
            target = self._landing(positions, velocities, remaining, swing)
            s = swing_profile(np.clip(self.phase, 0.0, 1.0))[:, None]
            moving_leg = self.liftoff + (target - self.liftoff) * s
            sel = idx[self.stepping]
            self.feet[sel, swing[sel]] = moving_leg[sel]

    def leg_circles(self) -> np.ndarray:
        """All leg circles (2N, 3) as (x, y, radius), person-major (person i -> rows 2i, 2i+1)."""
        r = np.repeat(self.leg_radius, 2)
        return np.column_stack([self.feet.reshape(-1, 2), r])
