"""Differential-drive robot: unicycle kinematics, velocity/acceleration limits, command timeout,
footprint collisions (recorded, never hidden) and drifting wheel odometry.

A move that would make the footprint touch a wall or clutter is not executed (the robot stops, as a
bumper would make it); touching a person is allowed (the person's social force pushes back) but, like
every contact, recorded as a :class:`CollisionEvent` when it begins.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from social_common.params import require

from .geometry import (compose, point_segment_distances, points_in_polygon, polygon_edges, segments_intersect,
                       transform_points, wrap_angle)
from .world import World


@dataclass(frozen=True)
class RobotParams:
    """Kinematic limits, footprint and odometry error of the robot."""

    max_linear_speed: float = 0.6        # m/s, forward limit
    min_linear_speed: float = -0.2       # m/s, reverse limit (<= 0)
    max_angular_speed: float = 1.5       # rad/s, |w| limit
    max_linear_accel: float = 1.0        # m/s^2
    max_angular_accel: float = 3.0       # rad/s^2
    cmd_timeout: float = 0.5             # s without a command -> decelerate to a stop
    footprint_radius: float = 0.2        # m, circular footprint (used when footprint is empty)
    footprint: Tuple[Tuple[float, float], ...] = ()   # polygon in base_link, m; empty = circle
    person_contact_radius: float = 0.2   # m, a person's body radius for robot-person contact
    odom_linear_scale_error: float = 0.0  # relative error of odometry distance (0.02 = 2 % too long)
    odom_angular_bias: float = 0.0       # rad/s, gyro-like bias of odometry heading

    def validate(self) -> None:
        require(self.max_linear_speed > 0.0, "max_linear_speed", f"must be > 0, got {self.max_linear_speed}")
        require(self.min_linear_speed <= 0.0, "min_linear_speed", f"must be <= 0, got {self.min_linear_speed}")
        for name in ("max_angular_speed", "max_linear_accel", "max_angular_accel", "cmd_timeout",
                     "footprint_radius", "person_contact_radius"):
            require(getattr(self, name) > 0.0, name, f"must be > 0, got {getattr(self, name)}")
        require(len(self.footprint) == 0 or len(self.footprint) >= 3, "footprint",
                f"needs at least 3 points or none, got {len(self.footprint)}")
        require(-1.0 < self.odom_linear_scale_error < 1.0, "odom_linear_scale_error",
                f"must be in (-1, 1), got {self.odom_linear_scale_error}")

    @property
    def bounding_radius(self) -> float:
        """m, radius of the smallest base_link-centred circle holding the footprint."""
        if not self.footprint:
            return self.footprint_radius
        return float(np.max(np.hypot(*np.array(self.footprint, dtype=float).T)))


@dataclass(frozen=True)
class CommandResult:
    """Outcome of :meth:`Robot.command`: ``accepted`` False means the command was ignored (``reason``)."""

    accepted: bool
    reason: str = ""


@dataclass(frozen=True)
class CollisionEvent:
    """The start of a contact between the footprint and something.

    Attributes
    ----------
    time : float
        s.
    kind : str
        ``wall``, ``clutter`` or ``person``.
    object_id : int
        Segment/circle index in the world (wall, clutter) or the person's id.
    position : tuple of float
        Robot (x, y) in ``map`` at contact, m.
    """

    time: float
    kind: str
    object_id: int
    position: Tuple[float, float]


@dataclass
class RobotState:
    """True pose (map), wheel-odometry pose (odom) and actual velocities."""

    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    v: float = 0.0
    w: float = 0.0
    odom_x: float = 0.0
    odom_y: float = 0.0
    odom_yaw: float = 0.0


def _integrate(x: float, y: float, yaw: float, v: float, w: float, dt: float) -> Tuple[float, float, float]:
    """Exact unicycle motion over ``dt`` at constant (v, w)."""
    if abs(w) < 1e-9:
        return x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw
    yaw1 = yaw + w * dt
    r = v / w
    return x + r * (math.sin(yaw1) - math.sin(yaw)), y - r * (math.cos(yaw1) - math.cos(yaw)), wrap_angle(yaw1)


class Robot:
    """The simulated robot.

    Parameters
    ----------
    params : RobotParams
    start : tuple of float
        (x, y, yaw) in ``map``; odometry starts at the same pose, so ``map -> odom`` starts as the
        identity and only drifts when the odometry error parameters are non-zero.
    """

    def __init__(self, params: RobotParams, start: Tuple[float, float, float]) -> None:
        params.validate()
        self.params = params
        x, y, yaw = map(float, start)
        self.state = RobotState(x, y, yaw, 0.0, 0.0, x, y, yaw)
        self._cmd = (0.0, 0.0)
        self._cmd_time: Optional[float] = None
        self._contacts: set = set()
        self.collisions: List[CollisionEvent] = []
        self._polygon = np.array(params.footprint, dtype=float).reshape(-1, 2)

    # --- commands ------------------------------------------------------------------------------------
    def command(self, v: float, w: float, t: float) -> CommandResult:
        """Set the commanded velocity (m/s, rad/s) received at time ``t`` (s).

        Non-finite values are refused (the previous command stays and keeps timing out);
        finite ones are clamped to the limits.
        """
        if not (math.isfinite(v) and math.isfinite(w)):
            return CommandResult(False, f"non-finite cmd_vel (v={v}, w={w}) ignored")
        p = self.params
        self._cmd = (min(max(v, p.min_linear_speed), p.max_linear_speed),
                     min(max(w, -p.max_angular_speed), p.max_angular_speed))
        self._cmd_time = t
        return CommandResult(True)

    def _target(self, t: float) -> Tuple[float, float]:
        if self._cmd_time is None or t - self._cmd_time > self.params.cmd_timeout:
            return 0.0, 0.0
        return self._cmd

    # --- collisions ----------------------------------------------------------------------------------
    def _static_contact(self, x: float, y: float, yaw: float, world: World) -> Optional[Tuple[str, int]]:
        """(kind, index) of an obstacle the footprint at (x, y, yaw) touches, or None."""
        centre = np.array([[x, y]])
        if len(self._polygon) == 0:
            r = self.params.footprint_radius
            if len(world.seg_a):
                d = point_segment_distances(centre, world.seg_a, world.seg_b)[0]
                j = int(np.argmin(d))
                if d[j] < r:
                    return ("wall" if world.seg_is_wall[j] else "clutter"), j
            if len(world.circles):
                d = np.hypot(*(world.circles[:, :2] - centre).T) - world.circles[:, 2]
                j = int(np.argmin(d))
                if d[j] < r:
                    return "clutter", j
            return None
        poly = transform_points(self._polygon, x, y, yaw)
        pa, pb = polygon_edges(poly)
        if len(world.seg_a):
            hit = segments_intersect(world.seg_a, world.seg_b, pa, pb).any(axis=1)
            hit |= points_in_polygon(world.seg_a, poly)
            if hit.any():
                j = int(np.argmax(hit))
                return ("wall" if world.seg_is_wall[j] else "clutter"), j
        if len(world.circles):
            hit = self._circles_touch_polygon(world.circles, poly)
            if hit.any():
                return "clutter", int(np.argmax(hit))
        return None

    @staticmethod
    def _circles_touch_polygon(circles: np.ndarray, poly: np.ndarray) -> np.ndarray:
        pa, pb = polygon_edges(poly)
        d = point_segment_distances(circles[:, :2], pa, pb).min(axis=1)
        return (d < circles[:, 2]) | points_in_polygon(circles[:, :2], poly)

    def _people_in_contact(self, people_positions: np.ndarray, people_ids: np.ndarray) -> List[int]:
        if len(people_positions) == 0:
            return []
        s = self.state
        circles = np.column_stack([people_positions, np.full(len(people_positions),
                                                               self.params.person_contact_radius)])
        if len(self._polygon) == 0:
            d = np.hypot(*(people_positions - [s.x, s.y]).T)
            touch = d < self.params.footprint_radius + self.params.person_contact_radius
        else:
            touch = self._circles_touch_polygon(circles, transform_points(self._polygon, s.x, s.y, s.yaw))
        return [int(i) for i in people_ids[touch]]

    # --- motion --------------------------------------------------------------------------------------
    def step(self, t: float, dt: float, world: World, people_positions: np.ndarray,
             people_ids: np.ndarray) -> List[CollisionEvent]:
        """Advance from ``t`` to ``t + dt`` (s); returns the contacts that began in this step."""
        p, s = self.params, self.state
        tv, tw = self._target(t)
        s.v += min(max(tv - s.v, -p.max_linear_accel * dt), p.max_linear_accel * dt)
        s.w += min(max(tw - s.w, -p.max_angular_accel * dt), p.max_angular_accel * dt)
        nx, ny, nyaw = _integrate(s.x, s.y, s.yaw, s.v, s.w, dt)
        contacts = set()
        hit = self._static_contact(nx, ny, nyaw, world)
        if hit is not None:
            contacts.add(("static",) + hit)
            s.v = s.w = 0.0                                   # blocked: stays where it was
        else:
            odo_v, odo_w = s.v * (1.0 + p.odom_linear_scale_error), s.w + p.odom_angular_bias
            s.odom_x, s.odom_y, s.odom_yaw = _integrate(s.odom_x, s.odom_y, s.odom_yaw, odo_v, odo_w, dt)
            s.x, s.y, s.yaw = nx, ny, nyaw
        for pid in self._people_in_contact(np.asarray(people_positions).reshape(-1, 2), np.asarray(people_ids)):
            contacts.add(("person", "person", pid))
        events = []
        started_static = hit is not None and not any(c[0] == "static" for c in self._contacts)
        for c in contacts:
            if c[0] == "static" and not started_static:
                continue
            if c[0] == "person" and c in self._contacts:
                continue
            events.append(CollisionEvent(t + dt, c[1], int(c[2]), (s.x, s.y)))
        self._contacts = contacts
        self.collisions.extend(events)
        return events

    @property
    def velocity_map(self) -> np.ndarray:
        """Robot velocity (vx, vy) in ``map``, m/s."""
        s = self.state
        return np.array([s.v * math.cos(s.yaw), s.v * math.sin(s.yaw)])

    def map_to_odom(self) -> Tuple[float, float, float]:
        """Pose of ``odom`` in ``map`` (x, y, yaw): identity unless odometry drifts."""
        s = self.state
        # map->base (true) = map->odom * odom->base (odometry); solve for map->odom.
        c, si = math.cos(s.odom_yaw), math.sin(s.odom_yaw)
        inv_odom = (-(c * s.odom_x + si * s.odom_y), -(-si * s.odom_x + c * s.odom_y), -s.odom_yaw)
        return compose((s.x, s.y, s.yaw), inv_odom)

    def odom_pose(self) -> Tuple[float, float, float]:
        """Pose of ``base_link`` in ``odom`` (x, y, yaw) as wheel odometry reports it."""
        s = self.state
        return s.odom_x, s.odom_y, s.odom_yaw
