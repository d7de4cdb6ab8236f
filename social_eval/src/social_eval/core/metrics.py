"""Social and efficiency metrics of one episode, from the simulator's ground truth.

Definitions (distances in map, m; times in simulated s; only samples from the goal to the end count):

* outcome: ``collision`` when the simulator reported a contact or the robot's and a person's boundary
  circles overlapped; else ``success`` when the true position ended within ``goal_tolerance`` of the
  goal before the time limit; else ``timeout`` after the time limit, ``graph_down`` when the graph
  shut down first (a required node, e.g. the navigator, died: the launch log says which),
  ``aborted`` when the navigator gave up, ``goal_missed`` when it reported success farther than the
  tolerance, ``timeout`` otherwise.
* time to goal: end time - goal time of a success (NaN otherwise).
* path length: sum of the distances between consecutive true robot positions.
* minimum distance: smallest robot-centre to person-centre distance over all steps and people;
  boundary distance = that - robot radius - person body radius.
* personal-space intrusion: simulated time during which the personal-space cost (the Python port of
  the social layer's formula, max over people, 254 inside a body radius) at the robot centre is
  >= ``intrusion_cost_threshold``; each sample weighs the time to the next sample.
* discomfort frequency: fraction of samples whose smallest boundary distance is below
  ``discomfort_distance`` (0.2 m).
* jerk: RMS of the second time derivative of the true v (m/s^3) and omega (rad/s^3), by finite
  differences of the /odom twist at the sample times.
* omega sign flips: sign changes of the commanded omega, ignoring |omega| < ``omega_deadband``.
* controller cycle time: median and 95th percentile (ms) of the durations the navigator reports.
* collisions: every contact the simulator counted; robot collisions: those the robot caused
  (social_eval.core.collisions: faster than ``robot_collision_speed``, toward the person, or a wall).
* freezing time: s stopped while a collision-free way to the goal was open among the people present
  (social_eval.core.freezing); needs the scenario's world (NaN without it).
* scan -> cmd_vel latency: median and 99th percentile (ms) of the navigator's ``~cmd_latency``.
* loops: full-speed loops of the true robot (heading spanning ``loop_angle`` within ``loop_window``
  while faster than ``loop_speed``; social_eval.core.loops).
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Optional

import numpy as np

from social_eval.core.collisions import judge_contacts
from social_eval.core.episode import END_ABORTED, END_GOAL, END_SHUTDOWN, EpisodeTrace, goal_distance
from social_eval.core.eval_params import EvalParams
from social_eval.core.freezing import FreezingParams, freezing_time
from social_eval.core.loops import count_loops
from social_eval.core.personal_space import PersonalSpaceParams, max_personal_space_cost

OUTCOME_SUCCESS = "success"
OUTCOME_COLLISION = "collision"
OUTCOME_TIMEOUT = "timeout"
OUTCOME_ABORTED = "aborted"
OUTCOME_GOAL_MISSED = "goal_missed"
OUTCOME_GRAPH_DOWN = "graph_down"

NAN = float("nan")


@dataclass(frozen=True)
class ClosestApproach:
    """Where the robot came closest to a person.

    Attributes
    ----------
    index : int
        Sample index into the trace (-1: no person was ever present).
    person : int
        Column of the person in the trace's people arrays (-1: none).
    distance : float
        Centre distance, m (inf without people).
    """

    index: int
    person: int
    distance: float


@dataclass(frozen=True)
class EpisodeMetrics:
    """Metrics of one episode (units in the field names' docs of the module)."""

    scenario: str
    seed: int
    social: bool
    outcome: str
    time_to_goal: float          # s
    path_length: float           # m
    min_person_distance: float   # m, centre to centre
    min_boundary_distance: float  # m
    intrusion_time: float        # s
    discomfort_frequency: float  # fraction of samples
    linear_jerk_rms: float       # m/s^3
    angular_jerk_rms: float      # rad/s^3
    omega_sign_flips: int
    cycle_time_median_ms: float
    cycle_time_p95_ms: float
    duration: float              # s of simulated time from the goal to the end
    real_time_factor: float      # simulated s per wall s
    collisions: int              # every contact
    final_goal_distance: float   # m
    robot_collisions: int = 0    # contacts the robot caused
    freezing_time: float = NAN   # s stopped with a way to the goal open
    latency_p50_ms: float = NAN  # scan -> cmd_vel
    latency_p99_ms: float = NAN
    contact_tracked_for: float = NAN  # s, shortest time a touched person had been tracked (collisions.py)
    loops: int = 0               # full-speed loops (loops.py)

    def to_dict(self) -> Dict[str, Any]:
        """Plain JSON-friendly mapping (NaN stays NaN; the report writes it as null)."""
        return asdict(self)


def episode_window(trace: EpisodeTrace) -> np.ndarray:
    """Boolean mask of the samples from the goal to the end of the episode."""
    t = np.asarray(trace.t, dtype=float)
    return (t >= trace.info.goal_sent_time - 1e-9) & (t <= trace.info.end_time + 1e-9)


def sample_weights(t: np.ndarray) -> np.ndarray:
    """Time each sample stands for (s): the gap to the next one; the last one gets the median gap."""
    t = np.asarray(t, dtype=float)
    if len(t) < 2:
        return np.zeros(len(t))
    gaps = np.diff(t)
    return np.append(gaps, np.median(gaps)).clip(min=0.0)


def path_length(xy: np.ndarray) -> float:
    """Polyline length (m) of (T, 2) positions; non-finite rows are skipped."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    return float(np.sum(np.hypot(*np.diff(xy, axis=0).T))) if len(xy) > 1 else 0.0


def person_distances(robot_xy: np.ndarray, people_xy: np.ndarray) -> np.ndarray:
    """Centre distances (T, P), m; NaN where a person is absent."""
    return np.hypot(people_xy[..., 0] - robot_xy[:, None, 0], people_xy[..., 1] - robot_xy[:, None, 1])


def closest_approach(trace: EpisodeTrace, mask: Optional[np.ndarray] = None) -> ClosestApproach:
    """Sample and person of the smallest centre distance within ``mask`` (default: the episode)."""
    mask = episode_window(trace) if mask is None else mask
    d = person_distances(trace.robot_pose[:, :2], trace.people_xy)
    d = np.where(mask[:, None], d, np.nan) if d.size else d
    if d.size == 0 or not np.any(np.isfinite(d)):
        return ClosestApproach(-1, -1, math.inf)
    index, person = np.unravel_index(np.nanargmin(d), d.shape)
    return ClosestApproach(int(index), int(person), float(d[index, person]))


def rms_second_derivative(t: np.ndarray, x: np.ndarray) -> float:
    """RMS of d^2x/dt^2 by finite differences (units of x per s^2); NaN with fewer than 3 samples."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    keep = np.isfinite(t) & np.isfinite(x)
    t, x = t[keep], x[keep]
    if len(t) < 3:
        return NAN
    dt = np.diff(t)
    good = dt > 1e-9
    rate = np.diff(x)[good] / dt[good]
    mid = 0.5 * (t[1:] + t[:-1])[good]
    if len(rate) < 2:
        return NAN
    dmid = np.diff(mid)
    ok = dmid > 1e-9
    second = np.diff(rate)[ok] / dmid[ok]
    return float(np.sqrt(np.mean(second ** 2))) if len(second) else NAN


def sign_flips(values: np.ndarray, deadband: float) -> int:
    """Sign changes of ``values`` ignoring entries with |value| < deadband (and non-finite ones)."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values) & (np.abs(values) >= deadband)]
    signs = np.sign(values)
    return int(np.count_nonzero(signs[1:] != signs[:-1])) if len(signs) > 1 else 0


def classify_outcome(trace: EpisodeTrace, min_boundary: float, params: EvalParams) -> str:
    """Outcome of an episode (see the module docstring)."""
    info = trace.info
    if info.collisions > 0 or min_boundary <= 0.0:
        return OUTCOME_COLLISION
    if info.end_time - info.goal_sent_time > info.time_limit + 1e-6:
        return OUTCOME_TIMEOUT
    distance = goal_distance(trace)
    if distance is not None and distance <= params.goal_tolerance:
        return OUTCOME_SUCCESS
    if info.end_reason == END_SHUTDOWN:
        return OUTCOME_GRAPH_DOWN
    if info.end_reason == END_ABORTED:
        return OUTCOME_ABORTED
    if info.end_reason == END_GOAL:
        return OUTCOME_GOAL_MISSED
    return OUTCOME_TIMEOUT


def compute_metrics(trace: EpisodeTrace, space: PersonalSpaceParams, params: EvalParams,
                    world: Any = None) -> EpisodeMetrics:
    """All metrics of one episode.

    Parameters
    ----------
    trace : EpisodeTrace
        Ground truth in map.
    space : PersonalSpaceParams
        The social layer's personal-space parameters (config/social_layer.yaml).
    params : EvalParams
        Thresholds (config/social_eval.yaml).
    world : social_sim.core.world.World, optional
        The scenario's walls and clutter, for the freezing time (NaN without it).
    """
    info = trace.info
    mask = episode_window(trace)
    t = np.asarray(trace.t, dtype=float)[mask]
    robot_xy = trace.robot_pose[mask, :2]
    people_xy = trace.people_xy[mask]
    people_v = trace.people_v[mask]

    d = person_distances(robot_xy, people_xy) if people_xy.size else np.zeros((len(t), 0))
    finite = np.isfinite(d)
    nearest = np.where(finite.any(axis=1), np.nanmin(np.where(finite, d, np.inf), axis=1), np.inf) \
        if d.shape[1] else np.full(len(t), np.inf)
    min_distance = float(nearest.min()) if len(nearest) and np.isfinite(nearest.min()) else math.inf
    radii = info.robot_radius + info.person_radius
    boundary = nearest - radii
    min_boundary = min_distance - radii

    weights = sample_weights(t)
    intrusion = np.zeros(len(t), dtype=bool)
    for k in range(len(t)):
        present = np.all(np.isfinite(people_xy[k]), axis=1)
        if np.any(present):
            cost = max_personal_space_cost(space, people_xy[k][present], people_v[k][present], robot_xy[k])
            intrusion[k] = cost >= params.intrusion_cost_threshold
    discomfort = float(np.mean(boundary < params.discomfort_distance)) if len(t) else NAN

    outcome = classify_outcome(trace, min_boundary, params)
    duration = info.end_time - info.goal_sent_time
    twist = trace.robot_twist[mask]
    cmd_mask = (trace.cmd_t >= info.goal_sent_time - 1e-9) & (trace.cmd_t <= info.end_time + 1e-9)
    cycles = np.asarray(trace.cycle_times, dtype=float)
    cycles = cycles[np.isfinite(cycles)]
    distance = goal_distance(trace)
    rtf = duration / info.wall_duration if info.wall_duration and info.wall_duration > 0 else NAN
    judged = judge_contacts(trace, params.robot_collision_speed)
    freeze = NAN if world is None else freezing_time(
        trace, world, mask, FreezingParams(stop_speed=params.freeze_speed))
    latencies = np.asarray(trace.cmd_latencies, dtype=float)
    latencies = latencies[np.isfinite(latencies)]
    return EpisodeMetrics(
        scenario=info.scenario, seed=info.seed, social=info.social, outcome=outcome,
        time_to_goal=duration if outcome == OUTCOME_SUCCESS else NAN,
        path_length=path_length(robot_xy),
        min_person_distance=min_distance, min_boundary_distance=min_boundary,
        intrusion_time=float(np.sum(weights[intrusion])),
        discomfort_frequency=discomfort,
        linear_jerk_rms=rms_second_derivative(t, twist[:, 0]) if len(twist) else NAN,
        angular_jerk_rms=rms_second_derivative(t, twist[:, 1]) if len(twist) else NAN,
        omega_sign_flips=sign_flips(trace.cmd[cmd_mask, 1], params.omega_deadband) if len(trace.cmd) else 0,
        cycle_time_median_ms=float(np.median(cycles) * 1e3) if len(cycles) else NAN,
        cycle_time_p95_ms=float(np.percentile(cycles, 95) * 1e3) if len(cycles) else NAN,
        duration=duration, real_time_factor=float(rtf), collisions=int(info.collisions),
        final_goal_distance=NAN if distance is None else distance,
        robot_collisions=sum(j.robot_caused for j in judged), freezing_time=freeze,
        latency_p50_ms=float(np.median(latencies) * 1e3) if len(latencies) else NAN,
        latency_p99_ms=float(np.percentile(latencies, 99) * 1e3) if len(latencies) else NAN,
        contact_tracked_for=min((j.tracked_for for j in judged if j.with_person and math.isfinite(j.tracked_for)),
                                default=NAN),
        loops=count_loops(t, trace.robot_pose[mask, 2], twist[:, 0], params.loop_params()) if len(twist) else 0)
