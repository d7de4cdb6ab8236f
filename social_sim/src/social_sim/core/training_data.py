"""Labelled scans for training a leg detector: every scan with the true leg centres in the laser frame.

Run any scenario (the ``leg_training_clutter`` world is made for it: people among chair and table legs,
bins and boxes that look like legs to a naive detector) and get, per scan, the ranges and where the
legs really are. A leg is ``visible`` when some beam's hit point lies on its circle (within
``hit_tolerance``), so a training script can ignore legs hidden behind others.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterator, Optional

import numpy as np

from .geometry import inverse_transform_points
from .scenario import Scenario
from .simulation import Controller, Simulation


@dataclass(frozen=True)
class LegScanSample:
    """One scan with its leg labels.

    Attributes
    ----------
    stamp : float
        s.
    ranges : np.ndarray, shape (B,), float32
        m, REP-117 values (inf / -inf / NaN) as in the published scan.
    angle_min, angle_increment : float
        rad, laser frame.
    legs : np.ndarray, shape (K, 2)
        True leg centres in the ``laser`` frame, m (two per person, all people).
    leg_radius : np.ndarray, shape (K,)
        m.
    person_ids : np.ndarray, shape (K,)
        Owner of each leg.
    visible : np.ndarray, shape (K,) bool
        At least one beam hits the leg.
    """

    stamp: float
    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    legs: np.ndarray
    leg_radius: np.ndarray
    person_ids: np.ndarray
    visible: np.ndarray


def leg_training_samples(scenario: Scenario, duration: Optional[float] = None, seed: Optional[int] = None,
                         controller: Optional[Controller] = None,
                         hit_tolerance: float = 0.03) -> Iterator[LegScanSample]:
    """Run ``scenario`` and yield a :class:`LegScanSample` per LiDAR scan.

    Parameters
    ----------
    scenario : Scenario
    duration : float or None
        Simulated seconds (default: the scenario's time limit).
    seed : int or None
        Overrides the scenario seed (vary it to get more data).
    controller : callable or None
        Drives the robot (see :data:`~social_sim.core.simulation.Controller`); None = robot stays put.
    hit_tolerance : float
        m, how close a beam end must be to a leg's surface to make the leg ``visible``.
    """
    sim = Simulation(scenario, seed)
    for out in sim.run(duration, controller):
        for scan in out.scans:
            people = sim.people()
            legs_map = people.legs.reshape(-1, 2)
            legs = inverse_transform_points(legs_map, *scan.laser_pose)
            radius = np.repeat(people.leg_radius, 2)
            ids = np.repeat(people.ids, 2)
            r = scan.ranges.astype(float)
            ok = np.isfinite(r)
            ang = scan.angle_min + scan.angle_increment * np.arange(len(r))
            hits = np.column_stack([r[ok] * np.cos(ang[ok]), r[ok] * np.sin(ang[ok])])
            if len(legs) and len(hits):
                d = np.linalg.norm(hits[None, :, :] - legs[:, None, :], axis=2) - radius[:, None]
                visible = (np.abs(d) < hit_tolerance).any(axis=1)
            else:
                visible = np.zeros(len(legs), dtype=bool)
            yield LegScanSample(scan.stamp, scan.ranges, scan.angle_min, scan.angle_increment, legs, radius,
                                ids, visible)
