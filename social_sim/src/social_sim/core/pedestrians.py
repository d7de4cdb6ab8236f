"""Pedestrians: waypoint scripts and the social-force model, with the robot as an agent people avoid.

Each person follows a list of waypoints (with optional waits; loop or stop at the end). Two behaviours:

* ``scripted``: walks straight at its preferred speed from waypoint to waypoint and ignores everyone
  (reproducible timing for paper scenarios, e.g. a person crossing at a known moment).
* ``social_force``: Helbing & Molnar (1995) with the anisotropic (circular) neighbour term of Helbing
  et al. (2000):

      dv_i/dt = (v0_i e_i - v_i) / tau
                + sum_j A exp((2 R - d_ij) / B) w_lambda(phi_ij) n_ij          (people)
                + sum_k A_w exp((R - d_ik) / B_w) n_ik                         (walls, clutter)
                + a_i A_r exp((d_p - g_i) / B_r) w_lambda_r(phi_ir) n_ir       (the robot)

  with ``w_lambda(phi) = lambda + (1 - lambda) (1 + cos phi) / 2`` (phi: angle between the person's
  heading and the direction to the source), ``d_ij`` centre distances, ``R`` the body radius.

The robot term (Ferrer, Garrell & Sanfeliu 2013, "Robot companion: a social-force based approach with
human awareness-navigation in crowded environments", IROS): ``g_i = |x_i - x_r(t - T_r)| - R - R_r`` is
the gap between the person's and the robot's boundaries, ``d_p`` a personal distance people like to keep
from a robot (Hall's personal zone starts at 0.45 m), ``A_r = 2.66 m/s^2, B_r = 0.79 m, lambda_r = 0.59``
Ferrer et al.'s person-robot calibration. People perceive the robot with a reaction time ``T_r``: the
term uses the robot position ``T_r`` seconds before the newest robot state, as it was then (no
extrapolation: a person reacts to what it saw, so a change of course is noticed ``T_r`` later).
``a_i`` = 0 for an inattentive person (``react_to_robot: false``, or drawn with
``inattentive_fraction``): the robot neither deflects nor slows it; it can walk into the robot (the
robot records the contact). Person-person A = 5 m/s^2, B = 0.5 m lie inside published ranges (A from
1.33 m/s^2, Zanlungo et al. 2011, via 7 m/s^2, Helbing & Molnar 1995's V0 / sigma = 2.1 m^2/s^2 / 0.3 m,
to 10 m/s^2, Ferrer et al.'s person-person set; B from 0.3 m, Helbing & Molnar's sigma, to 0.64 m);
A = 2.1 m/s^2, B = 0.3 m (Helbing's V0 taken as a strength) let two people walking head-on overlap in
this isotropic-desire setting (centres 0.19 m apart at 1.2 m/s), these keep them >= 0.5 m apart. The
README lists every parameter with its source.

A hard constraint backs up the wall force: a move whose path would cross an obstacle segment is
cancelled and the velocity keeps only its component along that segment, so no one walks through a wall
however large the step. Per-person variation (preferred speed, leg geometry, step timing, start jitter,
inattention) comes from each person's own child generator of the simulation seed.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

from social_common.params import require

from .gait import Gait, GaitParams, sample_leg_geometry
from .geometry import closest_points_on_segments, segments_intersect
from .world import World

BEHAVIOURS = ("social_force", "scripted")


@dataclass(frozen=True)
class Waypoint:
    """A point to walk to (map frame, m) and how long to stand there on arrival (s)."""

    position: Tuple[float, float]
    wait: float = 0.0


@dataclass(frozen=True)
class PedestrianSpec:
    """One scripted person of a scenario.

    Attributes
    ----------
    id : int
        Ground-truth id (published in /sim/people).
    start : tuple of float
        Start position in ``map``, m.
    heading : float
        Initial facing, rad (matters for standing people: the leg pair is perpendicular to it).
    behaviour : str
        ``social_force`` or ``scripted``.
    speed : float
        Preferred walking speed, m/s (before per-person variation).
    waypoints : tuple of Waypoint
        Visited in order; empty = stand at ``start``.
    loop : bool
        After the last waypoint go back to the first; otherwise stop at the last one.
    start_time : float
        s of simulated time before the person starts walking.
    react_to_robot : bool
        Whether the robot repels this person (social_force only).
    gait : GaitParams or None
        Per-person override of the scenario gait ranges.
    """

    id: int
    start: Tuple[float, float]
    heading: float = 0.0
    behaviour: str = "social_force"
    speed: float = 1.2
    waypoints: Tuple[Waypoint, ...] = ()
    loop: bool = False
    start_time: float = 0.0
    react_to_robot: bool = True
    gait: Optional[GaitParams] = None

    def validate(self) -> None:
        require(self.behaviour in BEHAVIOURS, "behaviour",
                f"must be one of {', '.join(BEHAVIOURS)}, got {self.behaviour!r}")
        require(self.speed > 0.0, "speed", f"must be > 0 m/s, got {self.speed}")
        require(self.start_time >= 0.0, "start_time", f"must be >= 0 s, got {self.start_time}")
        for w in self.waypoints:
            require(w.wait >= 0.0, "waypoints.wait", f"must be >= 0 s, got {w.wait}")


@dataclass(frozen=True)
class PedestrianParams:
    """Social-force constants and per-person variation shared by all pedestrians of a scenario.

    Sources of the defaults are in the module docstring and the README parameter table.
    """

    relaxation_time: float = 0.5        # s, tau (Helbing & Molnar 1995: 0.5 s)
    person_strength: float = 5.0        # m/s^2, A of the neighbour repulsion (published 1.33-10)
    person_range: float = 0.5           # m, B of the neighbour repulsion (published 0.3-0.64)
    anisotropy: float = 0.35            # lambda in [0, 1]: weight of people behind relative to ahead
    person_radius: float = 0.25         # m, body radius used by the social force
    wall_strength: float = 10.0         # m/s^2, A of the obstacle repulsion
    wall_range: float = 0.1             # m, B of the obstacle repulsion (published 0.08-0.6)
    robot_strength: float = 2.66        # m/s^2, A_r of the robot repulsion (Ferrer et al. 2013)
    robot_range: float = 0.79           # m, B_r of the robot repulsion (Ferrer et al. 2013)
    robot_anisotropy: float = 0.59      # lambda_r in [0, 1] of the robot repulsion (Ferrer et al. 2013)
    robot_personal_distance: float = 0.45  # m, d_p: boundary gap at which the robot term equals A_r
    robot_reaction_time: float = 0.5    # s, T_r: people react to the robot as it was T_r ago
    react_to_robot: bool = True         # global switch for the robot-as-agent term
    inattentive_fraction: float = 0.0   # probability that a social-force walker ignores the robot
    interaction_range: float = 4.0      # m, neighbours and obstacles farther than this are ignored
    max_speed_factor: float = 1.3       # speed cap as a multiple of the preferred speed
    waypoint_tolerance: float = 0.3     # m, a waypoint counts as reached within this distance
    speed_variation: float = 0.1        # relative 1-sigma spread of the preferred speed between people
    start_jitter: float = 0.0           # m, 1-sigma jitter of start positions

    def validate(self) -> None:
        for name in ("relaxation_time", "person_range", "person_radius", "wall_range", "robot_range",
                     "interaction_range", "waypoint_tolerance"):
            require(getattr(self, name) > 0.0, name, f"must be > 0, got {getattr(self, name)}")
        for name in ("person_strength", "wall_strength", "robot_strength", "speed_variation", "start_jitter",
                     "robot_personal_distance", "robot_reaction_time"):
            require(getattr(self, name) >= 0.0, name, f"must be >= 0, got {getattr(self, name)}")
        for name in ("anisotropy", "robot_anisotropy", "inattentive_fraction"):
            require(0.0 <= getattr(self, name) <= 1.0, name, f"must be in [0, 1], got {getattr(self, name)}")
        require(self.robot_reaction_time <= 5.0, "robot_reaction_time",
                f"must be <= 5 s, got {self.robot_reaction_time}")
        require(self.max_speed_factor >= 1.0, "max_speed_factor", f"must be >= 1, got {self.max_speed_factor}")


@dataclass(frozen=True)
class PeopleState:
    """Ground truth of all pedestrians at one instant (``map`` frame).

    Attributes
    ----------
    ids : np.ndarray, shape (N,) int
    positions, velocities : np.ndarray, shape (N, 2)
        m and m/s.
    legs : np.ndarray, shape (N, 2, 2)
        Leg centres (left, right), m.
    leg_radius : np.ndarray, shape (N,)
        m.
    """

    ids: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    legs: np.ndarray
    leg_radius: np.ndarray


@dataclass
class _Script:
    """Mutable waypoint progress of one person."""

    waypoints: List[Waypoint]
    loop: bool
    index: int = 0
    wait_until: float = -1.0
    finished: bool = False
    goal: np.ndarray = field(default_factory=lambda: np.zeros(2))


class Crowd:
    """All pedestrians of a scenario, stepped together.

    Parameters
    ----------
    specs : list of PedestrianSpec
    params : PedestrianParams
    gait : GaitParams
        Default gait ranges (a spec's own ``gait`` overrides them for that person).
    world : World
        Obstacles people avoid and cannot cross.
    rng : np.random.Generator
        Parent generator; each person gets its own child so adding a person does not change the others.
    """

    def __init__(self, specs: List[PedestrianSpec], params: PedestrianParams, gait: GaitParams,
                 world: World, rng: np.random.Generator) -> None:
        params.validate()
        gait.validate()
        for s in specs:
            s.validate()
            if s.gait is not None:
                s.gait.validate()
        self.params, self.world = params, world
        self.specs = list(specs)
        n = len(specs)
        children = rng.spawn(n) if n else []
        self.ids = np.array([s.id for s in specs], dtype=int)
        self.pref_speed = np.array([max(0.1, s.speed * (1.0 + params.speed_variation * g.standard_normal()))
                                    for s, g in zip(specs, children)])
        starts = np.array([s.start for s in specs], dtype=float).reshape(n, 2)
        if params.start_jitter > 0.0:
            starts = starts + np.array([g.normal(0.0, params.start_jitter, 2) for g in children]).reshape(n, 2)
        self.positions = starts
        self.velocities = np.zeros((n, 2))
        self.social = np.array([s.behaviour == "social_force" for s in specs], dtype=bool)
        # Inattentive people ignore the robot: explicitly (react_to_robot: false) or drawn with
        # inattentive_fraction from a generator spawned off the person's own child (deterministic for the
        # seed, and it does not shift the person's other draws).
        drawn = np.zeros(n, dtype=bool)
        if params.inattentive_fraction > 0.0:
            drawn = np.array([g.spawn(1)[0].random() < params.inattentive_fraction for g in children],
                             dtype=bool).reshape(n)
        self.react = np.array([s.react_to_robot and params.react_to_robot for s in specs], dtype=bool) & ~drawn
        self.start_time = np.array([s.start_time for s in specs], dtype=float)
        self._scripts = [_Script(list(s.waypoints), s.loop, goal=starts[i].copy()) for i, s in enumerate(specs)]
        for sc in self._scripts:
            if sc.waypoints:
                sc.goal = np.array(sc.waypoints[0].position, dtype=float)
        geometry = np.array([np.concatenate(sample_leg_geometry(s.gait or gait, g, 1))
                             for s, g in zip(specs, children)]).reshape(n, 3)
        self.gait = Gait(geometry[:, 0], geometry[:, 1], geometry[:, 2], starts,
                         np.array([s.heading for s in specs], dtype=float), gait.standing_speed,
                         gait.plant_tolerance)
        # Obstacles as seen by walkers: every segment and circle, whatever its height.
        self._seg_a, self._seg_b = world.seg_a, world.seg_b
        self._circles = world.circles
        # Robot states people have seen: (stamp s, position (2,), velocity (2,)), oldest first; only what
        # the reaction time still needs is kept.
        self._robot_history: deque = deque()

    def __len__(self) -> int:
        return len(self.specs)

    def _desired_velocity(self, t: float) -> np.ndarray:
        """Preferred velocity (N, 2) from each person's waypoint script at time ``t``."""
        out = np.zeros((len(self), 2))
        tol = self.params.waypoint_tolerance
        for i, sc in enumerate(self._scripts):
            if t < self.start_time[i] or t < sc.wait_until:
                continue
            delta = sc.goal - self.positions[i]
            dist = float(np.hypot(*delta))
            hops = 0
            while sc.waypoints and not sc.finished and dist < tol and hops <= len(sc.waypoints):
                hops += 1
                wp = sc.waypoints[sc.index]
                if wp.wait > 0.0 and sc.wait_until < 0.0:
                    sc.wait_until = t + wp.wait          # arrived: stand here for `wait` seconds
                    break
                sc.wait_until = -1.0
                if sc.index + 1 < len(sc.waypoints):
                    sc.index += 1
                elif sc.loop:
                    sc.index = 0
                else:
                    sc.finished = True                   # stay at the last waypoint
                    break
                sc.goal = np.array(sc.waypoints[sc.index].position, dtype=float)
                delta = sc.goal - self.positions[i]
                dist = float(np.hypot(*delta))
            if t < sc.wait_until or dist < tol:
                continue
            out[i] = delta / dist * self.pref_speed[i]
        return out

    def _social_force(self, desired: np.ndarray, robot_pos: np.ndarray, robot_vel: np.ndarray,
                      robot_radius: float) -> np.ndarray:
        """Acceleration (N, 2), m/s^2, of every person."""
        p = self.params
        pos, vel = self.positions, self.velocities
        acc = (desired - vel) / p.relaxation_time
        speed = np.linalg.norm(vel, axis=1, keepdims=True)
        heading = np.where(speed > 1e-6, vel / np.maximum(speed, 1e-9), desired / np.maximum(
            np.linalg.norm(desired, axis=1, keepdims=True), 1e-9))

        def repel(diff: np.ndarray, dist: np.ndarray, reach: float, strength: float,
                  rng_b: float, lam: float) -> np.ndarray:
            """Anisotropic exponential repulsion; diff (N, K, 2) from the source to the person."""
            nrm = diff / np.maximum(dist, 1e-9)[..., None]
            mag = strength * np.exp((reach - dist) / rng_b)
            cos_phi = -np.einsum("nkc,nc->nk", nrm, heading)
            weight = lam + (1.0 - lam) * (1.0 + cos_phi) / 2.0
            mag = np.where(dist < p.interaction_range, mag * weight, 0.0)
            return np.einsum("nk,nkc->nc", mag, nrm)

        n = len(pos)
        if n > 1:
            diff = pos[:, None, :] - pos[None, :, :]
            dist = np.linalg.norm(diff, axis=2)
            np.fill_diagonal(dist, np.inf)
            acc += repel(diff, dist, 2.0 * p.person_radius, p.person_strength, p.person_range, p.anisotropy)
        if len(self._seg_a):
            closest = closest_points_on_segments(pos, self._seg_a, self._seg_b)
            diff = pos[:, None, :] - closest
            dist = np.linalg.norm(diff, axis=2)
            acc += self._obstacle_force(diff, dist)
        if len(self._circles):
            diff = pos[:, None, :] - self._circles[None, :, :2]
            centre = np.linalg.norm(diff, axis=2)
            acc += self._obstacle_force(diff, np.maximum(centre - self._circles[None, :, 2], 1e-3),
                                        centre)
        if self.react.any():
            # Boundary gap minus the personal distance: exp((R + R_r + d_p - d) / B_r).
            diff = (pos - robot_pos)[:, None, :]
            dist = np.linalg.norm(diff, axis=2)
            f = repel(diff, dist, p.person_radius + robot_radius + p.robot_personal_distance, p.robot_strength,
                      p.robot_range, p.robot_anisotropy)
            acc += np.where(self.react[:, None], f, 0.0)
        return acc

    def _obstacle_force(self, diff: np.ndarray, dist: np.ndarray, norm: np.ndarray | None = None) -> np.ndarray:
        """Isotropic wall repulsion; ``dist`` is the surface distance, ``norm`` the length of ``diff``."""
        p = self.params
        norm = dist if norm is None else norm
        nrm = diff / np.maximum(norm, 1e-9)[..., None]
        mag = np.where(dist < p.interaction_range,
                       p.wall_strength * np.exp((p.person_radius - dist) / p.wall_range), 0.0)
        return np.einsum("nk,nkc->nc", mag, nrm)

    def step(self, t: float, dt: float, robot_pos: np.ndarray, robot_vel: np.ndarray,
             robot_radius: float) -> None:
        """Advance all people from ``t`` to ``t + dt``.

        Parameters
        ----------
        t, dt : float
            s.
        robot_pos, robot_vel : np.ndarray, shape (2,)
            Newest robot position (m) and velocity (m/s) in ``map``, stamped ``t + dt`` (the simulation
            moves the robot first). People react to the robot as it was ``robot_reaction_time`` before
            this newest state (quantised to the step; before that much history exists, the oldest).
        robot_radius : float
            m, radius of the robot's footprint circle (bounding circle for polygons).
        """
        if len(self) == 0:
            return
        seen_pos, seen_vel = self._perceive_robot(t + dt, np.asarray(robot_pos, float),
                                                  np.asarray(robot_vel, float))
        desired = self._desired_velocity(t)
        vel = desired.copy()                                         # scripted people: exactly desired
        if self.social.any():
            acc = self._social_force(desired, seen_pos, seen_vel, robot_radius)
            v_soc = self.velocities + acc * dt
            cap = (self.pref_speed * self.params.max_speed_factor)[:, None]
            norm = np.linalg.norm(v_soc, axis=1, keepdims=True)
            v_soc = np.where(norm > cap, v_soc * cap / np.maximum(norm, 1e-9), v_soc)
            vel = np.where(self.social[:, None], v_soc, vel)
        # Scripted people stop exactly on their goal instead of overshooting it.
        if (~self.social).any():
            goals = np.array([sc.goal for sc in self._scripts])
            remaining = np.linalg.norm(goals - self.positions, axis=1, keepdims=True)
            speed = np.linalg.norm(vel, axis=1, keepdims=True)
            limit = np.where(speed * dt > remaining, remaining / np.maximum(speed * dt, 1e-9), 1.0)
            vel = np.where(self.social[:, None], vel, vel * limit)
        new_pos = self.positions + vel * dt
        if len(self._seg_a):
            new_pos, vel = self._block_wall_crossings(new_pos, vel)
        self.positions, self.velocities = new_pos, vel
        self.gait.update(self.positions, self.velocities, dt)

    def _perceive_robot(self, stamp: float, pos: np.ndarray, vel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Record the newest robot state and return the one people react to (``robot_reaction_time`` older)."""
        history = self._robot_history
        history.append((stamp, pos.copy(), vel.copy()))
        target = stamp - self.params.robot_reaction_time + 1e-9
        while len(history) > 1 and history[1][0] <= target:
            history.popleft()                                       # the next one is old enough
        _, seen_pos, seen_vel = history[0]
        return seen_pos, seen_vel

    def _block_wall_crossings(self, new_pos: np.ndarray, vel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        crosses = segments_intersect(self.positions, new_pos, self._seg_a, self._seg_b)   # (N, M)
        blocked = crosses.any(axis=1)
        if not blocked.any():
            return new_pos, vel
        new_pos, vel = new_pos.copy(), vel.copy()
        for i in np.flatnonzero(blocked):
            j = int(np.argmax(crosses[i]))
            tangent = self._seg_b[j] - self._seg_a[j]
            tangent = tangent / max(float(np.hypot(*tangent)), 1e-9)
            new_pos[i] = self.positions[i]
            vel[i] = tangent * float(vel[i] @ tangent)
        return new_pos, vel

    def state(self) -> PeopleState:
        """Copy of the current ground truth."""
        return PeopleState(self.ids.copy(), self.positions.copy(), self.velocities.copy(),
                           self.gait.feet.copy(), self.gait.leg_radius.copy())
