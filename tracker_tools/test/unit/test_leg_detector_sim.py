"""The committed leg detector on simulated LD19 scans (360 deg, 450 beams) of social_sim worlds.

The person counts as found in a scan when some person
detection is within 0.15 m of the true body centre (the midpoint of the two true leg centres). Only
scans with the person within 3 m are scored: at 0.8 deg an LD19 puts fewer than the detector's
minimum of 3 points on a 12 cm leg beyond ~3.3 m.
"""
import dataclasses

import numpy as np
import pytest

from human_tracker.core.leg_classifier import LegClassifier, default_model_path
from human_tracker.core.leg_detector import LegDetector
from human_tracker.core.leg_params import LegDetectorParams
from tracker_tools.core.sim_scans import SimRun, iter_sim_scans, load_sim_scenario

FOUND_WITHIN = 0.15   # m
SCORED_RANGE = 3.0    # m
SEEDS = (1, 2, 3)     # fixed; the rates below pool all three


@pytest.fixture(scope="module")
def detector():
    return LegDetector(LegDetectorParams(), LegClassifier(default_model_path()))


def found_rate(detector, world, robot_start, controller, duration, seeds):
    """Fraction of scored scans in which the person (id 1) is detected, and the scan count."""
    scenario = dataclasses.replace(load_sim_scenario(world, "ld19"), robot_start=robot_start)
    assert scenario.lidar.num_beams == 450
    found = []
    items = (item for seed in seeds for item in iter_sim_scans(
        SimRun(world, seed, "ld19", False, duration), scenario=scenario, controller=controller))
    for item in items:
        if item.stamp <= 0.0:
            detector.reset()      # a new recording (the memory of recent people starts empty)
        truth = item.legs[item.person_ids == 1].mean(axis=0)
        if item.scan.ranges.size != 450 or np.hypot(*truth) > SCORED_RANGE:
            continue
        people = detector.detect(item.scan, item.stamp).people
        found.append(any(np.hypot(*(p.position[:2] - truth)) <= FOUND_WITHIN for p in people))
    return float(np.mean(found)), len(found)


def test_robot_driving_up_a_corridor_finds_the_standing_person_in_most_ld19_scans(detector):
    # Robot from 3.1 m to 1.3 m of the person at 0.4 m/s; the person faces the corridor centre, so
    # one leg is often hidden behind the other and a lone leg is reported where it is, ~0.1 m beside
    # the body centre. Measured with the committed model: 112 of 141 scans (79 %; the previous, shape-only
    # model: 122, 87 %).
    rate, n = found_rate(detector, "corridor_standing_person.yaml", (5.0, 0.0, 0.0),
                         lambda sim: (0.4, 0.0), duration=5.0, seeds=SEEDS)
    assert n >= 120
    assert rate >= 0.75


def test_standing_robot_finds_the_person_walking_across_its_path_in_most_ld19_scans(detector):
    # The person crosses 2 m in front of the robot at 1 m/s, legs up to 0.75 m apart mid-stride
    # (keeping its personal distance from the robot it bends ~0.35 m away, passing 2.2 m from it).
    # Misses are mostly a lone visible leg mid-stride, ~0.3 m from the body centre. Measured with the
    # committed model: 96 of 127 scans (76 %; the previous model: 95, 75 %).
    rate, n = found_rate(detector, "crossing_person.yaml", (3.0, 0.0, 0.0), None, duration=12.0,
                         seeds=SEEDS)
    assert n >= 100
    assert rate >= 0.70
