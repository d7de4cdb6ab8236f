"""Simulated leg-training recordings: social_sim scenarios run through its core API, every scan with
the true legs, labelled with :func:`human_tracker.core.sim_leg_labels.label_sim_clusters`.

Scans come from ``social_sim.core.training_data.leg_training_samples``, which gives the true leg
circles with every scan; :class:`SimRecipe` is the set of recordings the shipped leg model is
trained on.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, List, Optional

import numpy as np

import social_sim.core
from human_tracker.core.leg_dataset import ClusterDataset, empty_dataset
from human_tracker.core.leg_params import LEG_DEFAULTS
from human_tracker.core.scan import Scan
from human_tracker.core.sim_leg_labels import SimScan, label_sim_clusters
from social_sim.core.scenario import load_scenario
from social_sim.core.training_data import leg_training_samples

#: LiDAR layouts of the simulated scans: name -> (field of view rad, beams). "ld19" is social_sim's
#: default LDROBOT LD19 (0.8 deg); "768x270" is the real training data's laser (0.35 deg).
SIM_LIDARS = {"ld19": (2.0 * math.pi, 450), "768x270": (4.712389, 768)}


def leg_scan(ranges, angle_min: float, angle_increment: float, range_min: float, range_max: float) -> Scan:
    """The perception layer's :class:`~human_tracker.core.scan.Scan` of a simulated scan's beams
    (social_sim gives the first angle and the step; the last angle follows from the beam count)."""
    n = len(ranges)
    return Scan(np.asarray(ranges, dtype=float), angle_min, angle_min + angle_increment * (n - 1),
                angle_increment, range_min, range_max)


def social_sim_worlds_dir() -> Path:
    """``social_sim/worlds`` of the social_sim package."""
    # social_sim.core, not social_sim: through a catkin devel space the top-level package is a relay
    # __init__.py in devel/lib/python3/dist-packages, while its subpackages load from the source tree.
    return Path(social_sim.core.__file__).resolve().parents[3] / "worlds"


@dataclass(frozen=True)
class SimRun:
    """One simulated recording.

    Attributes
    ----------
    world : str
        Scenario file in ``social_sim/worlds`` (e.g. ``"leg_training_clutter.yaml"``).
    seed : int
        Overrides the scenario's seed (people's gait, start jitter, sensor noise).
    lidar : str
        Key of :data:`SIM_LIDARS`.
    drive : bool
        The robot drives a circle (0.4 m/s, turning left on even seeds, right on odd ones) instead of
        standing at its start.
    duration : float
        Simulated seconds.
    """

    world: str
    seed: int
    lidar: str = "ld19"
    drive: bool = False
    duration: float = 20.0

    @property
    def name(self) -> str:
        """Sequence name, e.g. ``social_sim:crowd_hall:ld19:standing:seed3``."""
        motion = "driving" if self.drive else "standing"
        return f"social_sim:{Path(self.world).stem}:{self.lidar}:{motion}:seed{self.seed}"


def circle_controller(turn_left: bool) -> Callable:
    """social_sim controller: drive a 1.1 m-radius circle at 0.4 m/s (social_sim stops the robot at
    contact, so a blocked robot simply stands)."""
    w = 0.35 if turn_left else -0.35
    return lambda sim: (0.4, w)


def load_sim_scenario(world: str, lidar: str = "ld19"):
    """social_sim scenario ``world`` (file name in its worlds directory or a path) with the LiDAR
    layout ``lidar`` (key of :data:`SIM_LIDARS`); the other LiDAR parameters stay the scenario's."""
    path = Path(world)
    if not path.is_file():
        path = social_sim_worlds_dir() / world
    scenario = load_scenario(path)
    fov, beams = SIM_LIDARS[lidar]
    return dataclasses.replace(scenario, lidar=dataclasses.replace(scenario.lidar, fov=fov,
                                                                   num_beams=beams))


def iter_sim_scans(run: SimRun, stride: int = 1, scenario=None,
                   controller: Optional[Callable] = None) -> Iterator[SimScan]:
    """Scans of one simulated recording (every ``stride``-th), with their true legs.

    ``scenario`` replaces the one :func:`load_sim_scenario` would load for ``run`` (e.g. a scenario
    with another robot start; its LiDAR layout is used as it is), and ``controller`` (a social_sim
    controller) replaces the one ``run.drive`` selects.
    """
    scenario = load_sim_scenario(run.world, run.lidar) if scenario is None else scenario
    lidar = scenario.lidar
    if controller is None and run.drive:
        controller = circle_controller(run.seed % 2 == 0)
    samples = leg_training_samples(scenario, duration=run.duration, seed=run.seed, controller=controller)
    for i, sample in enumerate(samples):
        if i % stride:
            continue
        scan = leg_scan(sample.ranges, sample.angle_min, sample.angle_increment, lidar.range_min,
                        lidar.range_max)
        yield SimScan(scan, np.asarray(sample.legs, float).reshape(-1, 2),
                      np.asarray(sample.leg_radius, float), np.asarray(sample.visible, bool),
                      np.asarray(sample.person_ids), run.name, float(sample.stamp))


def build_sim_dataset(runs: Iterable[SimRun], held_out: bool, stride: int = 1,
                      gap: float = LEG_DEFAULTS.cluster_distance,
                      min_points: int = LEG_DEFAULTS.min_points_per_cluster, on_leg_tolerance: float = 0.03,
                      progress: Optional[Callable[[Iterable], Iterable]] = None) -> ClusterDataset:
    """Labelled clusters of simulated recordings (see :func:`label_sim_clusters`), every cluster
    marked ``held_out``; ``progress`` wraps the scan iterator (e.g. tqdm)."""
    def scans() -> Iterator[SimScan]:
        for run in runs:
            yield from iter_sim_scans(run, stride)

    items = scans() if progress is None else progress(scans())
    feats: List[np.ndarray] = []
    labels: List[np.ndarray] = []
    seqs: List[str] = []
    for item in items:
        f, y, _, _ = label_sim_clusters(item, gap, min_points, on_leg_tolerance)
        feats.append(f)
        labels.append(y)
        seqs.extend([item.sequence] * y.size)
    if not feats:
        return empty_dataset()
    y = np.concatenate(labels)
    return ClusterDataset(np.vstack(feats), y, np.array(seqs), np.full(y.size, held_out))


@dataclass(frozen=True)
class SimRecipe:
    """The simulated training scans of the shipped model (``train_leg_classifier``'s defaults; the
    leave-one-recording-out refits of ``evaluate_legs_real`` use the same).

    Attributes
    ----------
    worlds : tuple of str
        social_sim worlds: a cluttered office, a crowded hall and a corridor with people walking
        towards the robot (``head_on_corridor``; without a corridor the LD19 detector found the
        standing person of ``corridor_standing_person`` -- a world never trained on -- in 73 % of
        the scans instead of 87 %). None of them is a scenario ``evaluate_sim`` scores except
        ``crowd_hall``.
    seeds, test_seeds : tuple of int
        Training seeds and the held-out simulated seeds.
    duration : float
        s per recording.
    stride : int
        One scan in ``stride``.
    lidars : tuple of str
        Simulated LiDAR layouts (keys of ``training_data.SIM_LIDARS``). Only the LD19: simulated
        scans of the real data's own 768-beam layout compete with the real scans (sim != real: no
        furniture clutter like the real rooms', ideal circles) and cost real recall, while the
        LD19's beam density does not occur in the real data, so its simulated clusters teach only
        the LD19 (issue 10: leave-one-recording-out real recall at 2 % FPR 0.56-0.60 with both
        layouts, 0.605 with LD19 only; held-out sim LD19 F1 0.943 -> 0.963).
    weight : float
        Total weight of the simulated clusters per class relative to the real ones. 1.0 (each domain
        weighs the same): the out-of-fold real recall at 2 % FPR is 0.590 against 0.605 at 0.25,
        but at 0.25 the LD19 detector misses a standing person in a corridor (a world not trained
        on) in 29 % of the scans instead of 22 % (test_leg_detector_sim).
    """

    worlds: tuple = ("leg_training_clutter.yaml", "crowd_hall.yaml", "head_on_corridor.yaml")
    seeds: tuple = (1, 2, 3)
    test_seeds: tuple = (101, 102)
    duration: float = 20.0
    stride: int = 3
    lidars: tuple = ("ld19",)
    weight: float = 1.0
