"""Fused vs LiDAR-only vs camera-only tracking on social_sim scenarios, without ROS.

One :class:`social_sim.core.simulation.Simulation` run feeds three trackers side by side: the
simulated LD19 scans go through the leg detector core (``LegDetector``) and the emulated camera
frames (``CameraFrame.to_detection_batch``, optical frame) go in as they are, both transformed into
``map`` with the simulated robot pose at their own stamps (``Scan.laser_pose``,
``CameraFrame.camera_pose``) and the scenario's sensor mounts. ``fused`` gets both sensors,
``lidar_only`` the scans, ``camera_only`` the frames. Batches are ``submit``-ted, so the reorder
buffer absorbs the camera latency as in the node.

At every scan (10 Hz by default) the confirmed tracks, predicted to that instant, are scored
against ``sim.people()`` (all pedestrians of the scenario, also those no sensor can see):
CLEAR-MOT and precision/recall at ``match_distance`` and the position RMSE of matched pairs
(:mod:`human_tracker.core.mot_metrics`). With a finite ``truth_range`` only the people that near the
robot are ground truth; a track on a person just beyond it is neither a hit nor a false positive
(a *don't-care* person, as MOT benchmarks treat people outside the annotated area). The runs' RMSE
is also given where both sensors see the person (``common_rmse``): the (frame, person) pairs in which
the scan has a leg detection within ``match_distance`` of the person and the newest camera frame
delivered detected them (the emulated detections carry the true id), and that every run matched, so
the fused figure is compared with each sensor's on the same frames.

The tracker's camera model (horizontal FoV, range band) is set to the simulated camera's, so the
false-positive correction expects the camera to see exactly where the emulated one can.
"""
from __future__ import annotations

import dataclasses
import hashlib
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from human_tracker.core.mot_metrics import MotEvaluator, MotSummary, matched_distances
from human_tracker.core.tracker import CameraView, Tracker
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.transform_buffer import RigidTransform, transform_batch
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, DetectionBatch
from social_common.yaml_files import params_from_yaml_subset
from social_sim.core.scenario import Scenario, load_scenario
from social_sim.core.simulation import Simulation
from tracker_tools.core.sim_scans import leg_scan

#: Frame the trackers run in and the ground truth is given in.
FIXED_FRAME = "map"
#: Frame of the leg detections (social_sim's laser frame).
LASER_FRAME = "laser"
#: The three configurations compared, with the sources each one is fed.
RUNS: Dict[str, Tuple[int, ...]] = {"fused": (SOURCE_LIDAR, SOURCE_CAMERA),
                                    "lidar_only": (SOURCE_LIDAR,),
                                    "camera_only": (SOURCE_CAMERA,)}
#: Robot behaviours: drive to the scenario goal, or stand at the start.
DRIVE_MODES = ("goal", "stand")

#: Axes of the optical frame (z forward, x right, y down) as columns in camera_link (x forward,
#: y left, z up).
_OPTICAL_IN_LINK = np.array([[0.0, 0.0, 1.0],
                             [-1.0, 0.0, 0.0],
                             [0.0, -1.0, 0.0]])

#: A leg detector as a function: simulated scan -> LiDAR batch in the laser frame (None: unusable).
LegDetectFn = Callable[[object], Optional[DetectionBatch]]


def planar_transform(pose: Sequence[float], z: float, parent: str, child: str) -> RigidTransform:
    """Transform of a z-up frame at planar pose (x, y, yaw) (m, m, rad) and height ``z`` (m)."""
    x, y, yaw = (float(v) for v in pose)
    c, s = math.cos(yaw), math.sin(yaw)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return RigidTransform(rotation, np.array([x, y, float(z)]), parent, child)


def laser_to_map(laser_pose: Sequence[float], mount_z: float) -> RigidTransform:
    """``laser -> map`` from the laser pose in map (``Scan.laser_pose``) and scan height (m)."""
    return planar_transform(laser_pose, mount_z, FIXED_FRAME, LASER_FRAME)


def optical_to_map(camera_pose: Sequence[float], mount_z: float, optical_frame: str
                   ) -> RigidTransform:
    """``optical -> map`` from the camera_link pose in map (``CameraFrame.camera_pose``).

    The optical axis is horizontal (social_sim models no pitch); ``mount_z``: camera height, m.
    """
    link = planar_transform(camera_pose, mount_z, FIXED_FRAME, "camera_link")
    return link.compose(RigidTransform(_OPTICAL_IN_LINK, np.zeros(3), "camera_link", optical_frame))


@dataclass(frozen=True)
class GoalController:
    """Drives the simulated robot straight to a goal: turn towards it, slow when facing away.

    Attributes
    ----------
    goal : tuple of float
        (x, y) in map, m.
    max_speed : float
        Forward speed, m/s.
    max_turn : float
        Largest turn rate, rad/s.
    heading_gain : float
        Turn rate per rad of heading error, 1/s.
    tolerance : float
        Stops within this distance of the goal, m.
    """

    goal: Tuple[float, float]
    max_speed: float = 0.5
    max_turn: float = 1.0
    heading_gain: float = 1.5
    tolerance: float = 0.3

    def __call__(self, sim: Simulation) -> Tuple[float, float]:
        s = sim.robot.state
        dx, dy = self.goal[0] - s.x, self.goal[1] - s.y
        if math.hypot(dx, dy) < self.tolerance:
            return 0.0, 0.0
        error = (math.atan2(dy, dx) - s.yaw + math.pi) % (2.0 * math.pi) - math.pi
        turn = max(-self.max_turn, min(self.max_turn, self.heading_gain * error))
        return self.max_speed * max(0.0, math.cos(error)), turn


@dataclass(frozen=True)
class ModelInfo:
    """Which leg classifier file was used (it changes when the model is retrained)."""

    path: str
    size_bytes: int
    modified: str          # local time of the file's mtime, ISO 8601
    sha256: str            # first 12 hex digits

    @classmethod
    def of(cls, path: Union[str, Path]) -> "ModelInfo":
        p = Path(path)
        digest = hashlib.sha256(p.read_bytes()).hexdigest()[:12]
        return cls(str(p), p.stat().st_size,
                   time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(p.stat().st_mtime)), digest)


@dataclass
class ScenarioResult:
    """Scores and trajectories of one scenario.

    Attributes
    ----------
    name : str
        Scenario name.
    duration : float
        Simulated time, s.
    drive : str
        One of :data:`DRIVE_MODES`.
    summaries : dict of str to MotSummary
        Per run (keys of :data:`RUNS` that were run).
    truth : dict of int to list of (t, x, y)
        True paths in map (s, m, m).
    tracks : dict of str to dict of int to list of (t, x, y)
        Confirmed tracks per run at the scoring instants.
    tracker_stats : dict of str to dict
        ``Tracker.stats`` per run.
    counts : dict of str to int
        Scans, camera frames, LiDAR and camera detections, scans the leg detector refused.
    robot_path : list of (t, x, y)
    common_rmse : dict of str to float
        Per run, RMSE on the (frame, person) pairs in which both sensors detected the person and
        every run matched them (NaN when there are none, or only one run), m.
    common_pairs : int
        Number of those pairs.
    """

    name: str
    duration: float
    drive: str
    summaries: Dict[str, MotSummary]
    truth: Dict[int, List[Tuple[float, float, float]]]
    tracks: Dict[str, Dict[int, List[Tuple[float, float, float]]]]
    tracker_stats: Dict[str, dict]
    counts: Dict[str, int]
    robot_path: List[Tuple[float, float, float]] = field(default_factory=list)
    common_rmse: Dict[str, float] = field(default_factory=dict)
    common_pairs: int = 0


def make_leg_detector(config: Optional[Union[str, Path]] = None
                      ) -> Tuple[LegDetectFn, ModelInfo]:
    """The leg detector core (parameters from ``config``, model from it or the package's own).

    Returns
    -------
    (detect, model) : function of a social_sim ``Scan`` giving a LiDAR DetectionBatch in the laser
    frame (None when the detector refuses the scan), and the model file used.

    Raises
    ------
    human_tracker.core.leg_classifier.LegModelError
        The model is missing or does not load.
    """
    from human_tracker.core.leg_classifier import LegClassifier, default_model_path
    from human_tracker.core.leg_detector import LegDetector
    from human_tracker.core.leg_params import LegDetectorParams

    params = params_from_yaml_subset(LegDetectorParams, config)
    model = Path(params.model_path) if params.model_path else default_model_path()
    detector = LegDetector(params, LegClassifier(model, threads=params.inference_threads))

    def detect(scan) -> Optional[DetectionBatch]:
        result = detector.detect(leg_scan(scan.ranges, scan.angle_min, scan.angle_increment,
                                          scan.range_min, scan.range_max), scan.stamp)
        if result.problem is not None:
            return None
        return DetectionBatch(scan.stamp, LASER_FRAME, SOURCE_LIDAR, list(result.people))
    return detect, ModelInfo.of(model)


def tracker_params_for(scenario: Scenario, params: TrackerParams) -> TrackerParams:
    """``params`` with the camera model (FoV, range band) of the scenario's simulated camera."""
    cam = scenario.camera
    hfov = math.degrees(cam.horizontal_fov)
    return dataclasses.replace(params, camera_hfov_deg=hfov,
                               camera_fov_margin_deg=min(params.camera_fov_margin_deg, hfov / 4.0),
                               camera_min_range=cam.min_range, camera_max_range=cam.max_range)


def evaluate_scenario(scenario: Union[str, Path, Scenario], duration: Optional[float] = None,
                      seed: Optional[int] = None, drive: str = "goal",
                      params: TrackerParams = TrackerParams(),
                      leg_detector: Optional[LegDetectFn] = None, match_distance: float = 0.3,
                      progress: Optional[Callable[[float], None]] = None,
                      truth_range: float = math.inf) -> ScenarioResult:
    """Simulate one scenario and score the three tracker configurations.

    Parameters
    ----------
    scenario : path or Scenario
        Scenario YAML (social_sim schema) or a loaded scenario.
    duration : float, optional
        Simulated seconds (default: the scenario's ``time_limit``).
    seed : int, optional
        Overrides the scenario's seed.
    drive : str
        ``goal``: :class:`GoalController` to the scenario's goal (stands still without one);
        ``stand``: the robot never moves.
    params : TrackerParams
        Tracker parameters (camera model replaced by the simulated camera's, see
        :func:`tracker_params_for`).
    leg_detector : callable, optional
        From :func:`make_leg_detector`; without it only ``camera_only`` runs.
    match_distance : float
        Track-to-truth match distance, m.
    progress : callable, optional
        Called with the simulated seconds advanced after every step (e.g. a tqdm bar's ``update``).
    truth_range : float
        Only people within this distance of the robot (m) are ground truth, and only tracks within
        ``truth_range + match_distance`` are scored; ``inf`` scores everybody everywhere (people
        behind walls or 15 m away count as misses then).
    """
    if drive not in DRIVE_MODES:
        raise ValueError(f"drive must be one of {DRIVE_MODES}, got {drive!r}")
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(str(scenario))
    sim = Simulation(scenario, seed=seed)
    params = tracker_params_for(scenario, params)
    names = list(RUNS) if leg_detector is not None else ["camera_only"]
    trackers = {n: Tracker(params) for n in names}
    evaluators = {n: MotEvaluator(match_distance) for n in names}
    tracks: Dict[str, Dict[int, list]] = {n: {} for n in names}
    truth: Dict[int, list] = {}
    robot_path: list = []
    counts = dict(scans=0, camera_frames=0, lidar_detections=0, camera_detections=0,
                  scans_refused=0)
    controller = None
    if drive == "goal" and scenario.robot_goal is not None:
        controller = GoalController(tuple(scenario.robot_goal[:2]),
                                    max_speed=min(0.5, scenario.robot.max_linear_speed))
    lidar_z, cam_z = scenario.lidar.mount_z, scenario.camera.mount_z

    def feed(batch: DetectionBatch, transform: RigidTransform, view: Optional[CameraView]) -> None:
        fixed = transform_batch(batch, transform, FIXED_FRAME)
        for n in names:
            if batch.source in RUNS[n]:
                trackers[n].submit(fixed, view)

    camera_saw: set = set()              # true ids in the newest camera frame delivered
    both_saw: set = set()                # (frame index, true id) both sensors detected
    frame_index = 0
    for out in sim.run(duration, controller):
        for frame in out.camera_frames:
            camera_saw = {d.true_id for d in frame.detections if d.true_id >= 0}
            batch = frame.to_detection_batch()
            T = optical_to_map(frame.camera_pose, cam_z, batch.frame_id)
            counts["camera_frames"] += 1
            counts["camera_detections"] += len(batch.detections)
            feed(batch, T, CameraView.from_optical_frame(T.rotation, T.translation, params))
        for scan in out.scans:
            counts["scans"] += 1
            if leg_detector is not None:
                batch = leg_detector(scan)
                if batch is None:
                    counts["scans_refused"] += 1
                else:
                    counts["lidar_detections"] += len(batch.detections)
                    laser = laser_to_map(scan.laser_pose, lidar_z)
                    feed(batch, laser, None)
                    both_saw.update((frame_index, pid) for pid in _seen_by_lidar(
                        sim, transform_batch(batch, laser, FIXED_FRAME), camera_saw, match_distance))
            _score(sim, out.time, trackers, evaluators, tracks, truth, truth_range, match_distance)
            frame_index += 1
            s = sim.robot.state
            robot_path.append((out.time, s.x, s.y))
        if progress is not None:
            progress(sim.dt)
    common, pairs = common_rmse(evaluators, both_saw)
    return ScenarioResult(name=scenario.name, duration=sim.time, drive=drive,
                          summaries={n: e.summary() for n, e in evaluators.items()},
                          truth=truth, tracks=tracks,
                          tracker_stats={n: dict(t.stats) for n, t in trackers.items()},
                          counts=counts, robot_path=robot_path, common_rmse=common,
                          common_pairs=pairs)


def _seen_by_lidar(sim: Simulation, lidar: DetectionBatch, candidates: set, match_distance: float
                   ) -> List[int]:
    """The ids among ``candidates`` with a detection of ``lidar`` (map frame) within ``match_distance``."""
    if not candidates or not lidar.detections:
        return []
    people = sim.people()
    xy = np.array([d.position[:2] for d in lidar.detections], dtype=float)
    out = []
    for pid, p in zip(people.ids, np.asarray(people.positions, dtype=float).reshape(-1, 2)):
        if int(pid) in candidates and np.linalg.norm(xy - p, axis=1).min() <= match_distance:
            out.append(int(pid))
    return out


def common_rmse(evaluators: Dict[str, MotEvaluator], within: Optional[set] = None
                ) -> Tuple[Dict[str, float], int]:
    """Per run, the RMSE (m) over the (frame index, true id) pairs that every run matched (and that
    are in ``within``, when given), and their number.

    The evaluators must have been fed the same ground-truth frames. With fewer than two runs, or no
    such pair, every value is NaN.
    """
    dists = {n: matched_distances(e) for n, e in evaluators.items()}
    keys = set.intersection(*(set(d) for d in dists.values())) if len(dists) > 1 else set()
    if within is not None:
        keys &= within
    if not keys:
        return {n: float("nan") for n in dists}, 0
    return ({n: float(math.sqrt(np.mean([d[k] ** 2 for k in keys]))) for n, d in dists.items()},
            len(keys))


def _score(sim: Simulation, now: float, trackers: Dict[str, Tracker],
           evaluators: Dict[str, MotEvaluator], tracks: Dict[str, Dict[int, list]],
           truth: Dict[int, list], truth_range: float = math.inf, match_distance: float = 0.3) -> None:
    """One ground-truth frame: every run's confirmed tracks at ``now`` against ``sim.people()``,
    both restricted to ``truth_range`` of the robot (tracks with a ``match_distance`` margin)."""
    people = sim.people()
    robot = np.array([sim.robot.state.x, sim.robot.state.y])
    positions = np.asarray(people.positions, dtype=float).reshape(-1, 2)
    near = np.linalg.norm(positions - robot, axis=1) <= truth_range
    ids = [int(i) for i, k in zip(people.ids, near) if k]
    beyond = positions[~near]                # don't-care people: just outside the scored range
    positions = positions[near]
    for pid, p in zip(ids, positions):
        truth.setdefault(pid, []).append((now, float(p[0]), float(p[1])))
    for name, tracker in trackers.items():
        confirmed = [t for t in tracker.confirmed(now)
                     if np.linalg.norm(np.asarray(t.position[:2]) - robot) <= truth_range + match_distance
                     and not _on_dont_care(np.asarray(t.position[:2]), positions, beyond,
                                           match_distance)]
        xy = np.array([t.position for t in confirmed]).reshape(-1, 2)
        evaluators[name].add_frame(ids, positions, [t.track_id for t in confirmed], xy)
        for t, p in zip(confirmed, xy):
            tracks[name].setdefault(t.track_id, []).append((now, float(p[0]), float(p[1])))


def _on_dont_care(xy: np.ndarray, scored: np.ndarray, beyond: np.ndarray, match_distance: float
                  ) -> bool:
    """The track at ``xy`` is within ``match_distance`` of a person beyond the truth range and of
    no scored person: it is on a real person who is simply not scored, not a false positive."""
    if not len(beyond) or np.linalg.norm(beyond - xy, axis=1).min() > match_distance:
        return False
    return not len(scored) or np.linalg.norm(scored - xy, axis=1).min() > match_distance


def results_table(results: Sequence[ScenarioResult]) -> str:
    """Markdown table: one row per scenario and run."""
    lines = ["| scenario | run | RMSE (m) | RMSE where both sensors see (m, pairs) | MOTA | MOTP (m) | ID sw. | "
             "precision | recall | matches / true |",
             "|---|---|---|---|---|---|---|---|---|---|"]

    def num(v: float) -> str:
        return "–" if not math.isfinite(v) else f"{v:.3f}"

    for r in results:
        for run, s in r.summaries.items():
            common = r.common_rmse.get(run, float("nan"))
            lines.append(f"| {r.name} | {run} | {num(s.rmse)} | {num(common)} ({r.common_pairs}) | "
                         f"{num(s.mota)} | {num(s.motp)} | "
                         f"{s.id_switches} | {num(s.precision)} | {num(s.recall)} | "
                         f"{s.num_matches} / {s.num_objects} |")
    return "\n".join(lines)


#: Issue 10's fused-MOTA goals per scenario (others: none); fused must also beat each single sensor
#: by :data:`MOTA_MARGIN` and not be less accurate where both sensors see the person.
MOTA_GOALS = {"crossing_person": 0.8, "corridor_standing_person": 0.8, "standing_group": 0.8,
              "crowd_hall": 0.6}
MOTA_MARGIN = 0.05


def _spread(values: Sequence[float]) -> str:
    v = np.array([x for x in values if math.isfinite(x)], dtype=float)
    if not v.size:
        return "–"
    return f"{v.mean():.3f} ± {v.std():.3f} ({v.min():.3f}–{v.max():.3f})"


def seeds_table(results: Dict[str, List[ScenarioResult]]) -> str:
    """Markdown table over seeds: per scenario and run, MOTA and the RMSE where both sensors see the
    person as mean ± standard deviation (min–max) over the N seeds, and whether the fused run meets
    the goals (:data:`MOTA_GOALS`, the margin over each single sensor, and fused RMSE <= the better
    sensor's), judged on the means."""
    lines = ["| scenario | run | seeds N | MOTA mean ± std (min–max) | "
             "RMSE where both sensors see (m) | fused goals met? |", "|---|---|---|---|---|---|"]
    for name, rs in results.items():
        runs = list(rs[0].summaries)
        mota = {n: [r.summaries[n].mota for r in rs] for n in runs}
        both = {n: [r.common_rmse.get(n, float("nan")) for r in rs] for n in runs}
        verdict = "–"
        if "fused" in runs and len(runs) > 1:
            mean = {n: float(np.nanmean(mota[n])) for n in runs}
            rmse = {n: float(np.nanmean(both[n])) if np.isfinite(both[n]).any() else float("nan")
                    for n in runs}
            singles = [n for n in runs if n != "fused"]
            checks = [f"margin {mean['fused'] - max(mean[n] for n in singles):+.3f} "
                      f"({'yes' if mean['fused'] >= max(mean[n] for n in singles) + MOTA_MARGIN else 'no'})"]
            if name in MOTA_GOALS:
                checks.append(f">= {MOTA_GOALS[name]}: {'yes' if mean['fused'] >= MOTA_GOALS[name] else 'no'}")
            if all(math.isfinite(rmse[n]) for n in runs):
                checks.append(f"RMSE: {'yes' if rmse['fused'] <= min(rmse[n] for n in singles) else 'no'}")
            verdict = "; ".join(checks)
        for n in runs:
            lines.append(f"| {name} | {n} | {len(rs)} | {_spread(mota[n])} | {_spread(both[n])} | "
                         f"{verdict if n == 'fused' else ''} |")
    return "\n".join(lines)
