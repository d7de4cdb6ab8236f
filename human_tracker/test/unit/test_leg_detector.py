"""Leg detector end to end on synthetic scans, with the committed model, and its bad-input results."""
import math

import numpy as np
import pytest

from human_tracker.core.leg_classifier import LegClassifier, default_model_path
from human_tracker.core.leg_detector import LegDetector, Scan
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.synthetic_scan import render_synthetic_scan
from human_tracker.core.types import SOURCE_LIDAR

WALLS = [(4.5, -3.0, 4.5, 3.0), (-1.0, 2.5, 4.5, 2.5)]


@pytest.fixture(scope="module")
def detector():
    return LegDetector(LegDetectorParams(), LegClassifier(default_model_path()))


def person_scan(x, y, seed=1, **kwargs):
    """Two 6 cm-radius legs 24 cm apart centred on (x, y), walls behind, 5 mm range noise."""
    legs = [(x, y + 0.12, 0.06), (x, y - 0.12, 0.06)]
    return render_synthetic_scan(circles=legs, segments=WALLS, noise_std=0.005,
                                 rng=np.random.default_rng(seed), **kwargs)


@pytest.mark.parametrize("x, y", [(1.0, 0.0), (2.0, 0.5), (3.0, -0.8)])
def test_two_leg_arcs_in_front_of_walls_are_one_person_between_them(detector, x, y):
    result = detector.detect(person_scan(x, y))
    assert result.problem is None
    assert len(result.legs) == 2
    assert len(result.people) == 1
    person = result.people[0]
    # The leg centres, not the visible arcs' centroids (which sit ~5 cm nearer the laser).
    assert np.hypot(person.position[0] - x, person.position[1] - y) < 0.02
    assert person.confidence > 0.9
    assert person.source == SOURCE_LIDAR
    assert np.all(np.linalg.eigvalsh(person.covariance) > 0)
    # The walls are clusters but not legs.
    assert result.clusters.n_clusters >= 4


def test_negative_angle_increment_finds_the_same_person(detector):
    forward = person_scan(2.0, 0.5)
    backward = Scan(forward.ranges[::-1], forward.angle_max, forward.angle_min,
                    -forward.angle_increment, forward.range_min, forward.range_max)
    a, b = detector.detect(forward), detector.detect(backward)
    assert len(b.people) == 1
    np.testing.assert_allclose(b.people[0].position, a.people[0].position, atol=1e-9)
    assert b.people[0].confidence == pytest.approx(a.people[0].confidence)


def test_person_beyond_max_detect_distance_is_ignored():
    near_only = LegDetector(LegDetectorParams(max_detect_distance=1.5),
                            LegClassifier(default_model_path()))
    result = near_only.detect(person_scan(3.0, 0.0))
    assert result.people == []
    assert np.isnan(result.probabilities).any()


def test_scan_of_nans_gives_no_detections_and_no_problem(detector):
    scan = person_scan(2.0, 0.0)
    nan_scan = Scan(np.full(scan.ranges.size, np.nan), scan.angle_min, scan.angle_max,
                    scan.angle_increment, scan.range_min, scan.range_max)
    result = detector.detect(nan_scan)
    assert result.people == [] and result.legs == []
    assert result.n_valid_beams == 0 and result.problem is None


def test_sparse_nan_and_inf_beams_do_not_hide_the_person(detector):
    scan = person_scan(2.0, 0.0)
    ranges = scan.ranges.copy()
    ranges[::7] = np.nan
    ranges[3::11] = -np.inf
    result = detector.detect(Scan(ranges, scan.angle_min, scan.angle_max, scan.angle_increment,
                                  scan.range_min, scan.range_max))
    assert len(result.people) == 1


@pytest.mark.parametrize("ranges, angle_max, expected", [
    (np.zeros(0), 1.0, "empty"),
    (np.full(100, 2.0), 2.0, "100 ranges"),   # 100 beams cannot span 2 * 2.0 rad at 0.01 rad
])
def test_malformed_scan_is_a_problem_without_detections(detector, ranges, angle_max, expected):
    result = detector.detect(Scan(ranges, -angle_max, angle_max, 0.01, 0.05, 10.0))
    assert result.problem is not None and expected in result.problem
    assert result.people == [] and result.clusters.n_clusters == 0


def test_ld19_style_360_degree_scan_detects_a_person_whose_leg_straddles_the_seam(detector):
    n = 720
    inc = 2 * math.pi / n
    # One leg exactly behind the robot, split by the +-180 deg seam of the scan.
    scan = render_synthetic_scan(circles=[(-2.0, 0.0, 0.06), (-2.0, 0.24, 0.06)],
                                 segments=[(-4.0, -3.0, -4.0, 3.0)], n_beams=n, angle_min=-math.pi,
                                 angle_increment=inc, range_max=12.0, noise_std=0.005,
                                 rng=np.random.default_rng(5))
    result = detector.detect(scan)
    assert len(result.people) == 1
    np.testing.assert_allclose(result.people[0].position[:2], [-2.0, 0.12], atol=0.02)


class Constant:
    """A classifier that calls every cluster a leg with the same probability."""

    def __init__(self, p):
        self.p = p

    def predict_proba(self, features):
        return np.full(features.shape[0], self.p)


def test_a_weak_lone_leg_is_reported_only_shortly_after_a_confident_person_there():
    params = LegDetectorParams(leg_probability_threshold=0.5, lone_leg_probability_threshold=0.9,
                               lone_leg_track_memory=1.0, lone_leg_track_radius=0.5)
    det = LegDetector(params, Constant(0.7))
    pair = render_synthetic_scan(circles=[(2.0, 0.2, 0.06), (2.0, -0.2, 0.06)])
    lone = render_synthetic_scan(circles=[(2.05, 0.1, 0.06)])
    assert det.detect(lone, 10.0).people == []              # nothing remembered yet
    assert len(det.detect(pair, 10.1).people) == 1          # a pair: confident, remembered
    assert len(det.detect(lone, 10.5).people) == 1          # near it 0.4 s later: reported
    assert det.detect(lone, 11.5).people == []              # 1.4 s after the pair: forgotten
    # (the lone leg at 10.5 s did not refresh the memory)
    assert len(det.detect(pair, 12.0).people) == 1
    assert len(det.detect(lone, 12.2).people) == 1
    det.reset()
    assert det.detect(lone, 12.3).people == []
    assert LegDetector(params, Constant(0.7)).detect(lone).people == []    # no stamp: stateless
