"""Leg pairing: pairs become one confident person at the midpoint, lone legs weaker persons."""
import numpy as np
import pytest

from human_tracker.core.leg_pairing import Leg, pair_legs
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.types import SOURCE_LIDAR

SPREAD = np.diag([0.002, 0.001])


def leg(x, y, p=0.8, k=0):
    return Leg(np.array([x, y]), SPREAD, p, k)


def test_two_close_legs_are_one_person_at_the_midpoint_with_higher_confidence():
    params = LegDetectorParams()
    people = pair_legs([leg(2.0, 0.1, 0.8), leg(2.2, -0.1, 0.6)], params)
    assert len(people) == 1
    person = people[0]
    np.testing.assert_allclose(person.position, [2.1, 0.0, 0.0])
    assert person.confidence == pytest.approx(1 - 0.2 * 0.4)
    assert person.confidence > 0.8
    assert person.source == SOURCE_LIDAR
    expected = 0.25 * (SPREAD + SPREAD) + params.position_std_floor ** 2 * np.eye(2)
    np.testing.assert_allclose(person.covariance, expected)


def test_lone_leg_is_a_less_confident_and_less_certain_person():
    params = LegDetectorParams(lone_leg_probability_threshold=0.7)   # lone legs of p 0.8 reported
    far = pair_legs([leg(2.0, 0.0, 0.8), leg(2.0, 2.0, 0.8)], params)
    pair = pair_legs([leg(2.0, 0.0, 0.8), leg(2.0, 0.3, 0.8)], params)[0]
    assert len(far) == 2
    for person in far:
        assert person.confidence == pytest.approx(0.8 * params.lone_leg_confidence_scale)
        assert person.confidence < pair.confidence
        assert np.all(np.linalg.eigvalsh(person.covariance) > np.linalg.eigvalsh(pair.covariance))


def test_each_leg_joins_at_most_one_person_closest_pair_first():
    params = LegDetectorParams(max_leg_pair_distance=0.6, lone_leg_probability_threshold=0.7)
    legs = [leg(1.0, 0.0, k=0), leg(1.0, 0.2, k=1), leg(1.0, 0.5, k=2)]
    people = pair_legs(legs, params)
    assert len(people) == 2
    np.testing.assert_allclose(people[0].position[:2], [1.0, 0.1])   # the 0.2 m pair
    np.testing.assert_allclose(people[1].position[:2], [1.0, 0.5])   # the leftover leg


def test_lone_legs_can_be_suppressed():
    params = LegDetectorParams(publish_lone_legs=False)
    assert pair_legs([leg(1.0, 0.0), leg(3.0, 0.0)], params) == []
    assert len(pair_legs([leg(1.0, 0.0), leg(1.0, 0.3)], params)) == 1


def test_no_legs_no_people():
    assert pair_legs([], LegDetectorParams()) == []


def test_mid_stride_legs_seventy_cm_apart_are_one_person_by_default():
    # A walking person's legs are up to ~0.75 m apart mid-stride (social_sim gait at 1 m/s).
    people = pair_legs([leg(2.0, -0.35), leg(2.0, 0.35)], LegDetectorParams())
    assert len(people) == 1
    np.testing.assert_allclose(people[0].position[:2], [2.0, 0.0])


def test_a_lone_leg_needs_the_lone_leg_threshold_a_paired_one_does_not():
    params = LegDetectorParams(leg_probability_threshold=0.5, lone_leg_probability_threshold=0.9)
    assert pair_legs([leg(1.0, 0.0, 0.6)], params) == []
    assert len(pair_legs([leg(1.0, 0.0, 0.95)], params)) == 1
    pair = pair_legs([leg(1.0, 0.0, 0.6), leg(1.0, 0.3, 0.6)], params)
    assert len(pair) == 1 and pair[0].confidence == pytest.approx(1 - 0.4 * 0.4)


def test_a_weak_lone_leg_is_reported_only_near_a_recent_person_and_is_not_confident():
    from human_tracker.core.leg_pairing import pair_legs_confident

    params = LegDetectorParams(leg_probability_threshold=0.5, lone_leg_probability_threshold=0.9)
    legs = [leg(2.0, 0.0, 0.6, k=0), leg(2.0, 3.0, 0.95, k=1), leg(4.0, 0.0, 0.6, k=2)]
    people, confident = pair_legs_confident(legs, params, np.array([True, False, False]))
    xy = [tuple(np.round(p.position[:2], 3)) for p in people]
    assert xy == [(2.0, 0.0), (2.0, 3.0)]          # the one near a person and the strong one
    assert confident == [False, True]
    assert len(pair_legs(legs, params)) == 1         # without the memory only the strong one
    pair, flags = pair_legs_confident([leg(1.0, 0.0, 0.6), leg(1.0, 0.3, 0.6)], params)
    assert len(pair) == 1 and flags == [True]        # a pair is always confident
