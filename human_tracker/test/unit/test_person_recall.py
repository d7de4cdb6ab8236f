"""Person-level scoring against labelled legs."""
import numpy as np
import pytest

from human_tracker.core.person_recall import labelled_people, people_found, point_segment_distance


def test_point_segment_distance_inside_beyond_and_degenerate():
    a, b = np.array([0.0, 0.0]), np.array([1.0, 0.0])
    d = point_segment_distance(np.array([[0.5, 0.3], [2.0, 0.0], [-1.0, 1.0]]), a, b)
    np.testing.assert_allclose(d, [0.3, 1.0, np.sqrt(2.0)])
    assert point_segment_distance(np.array([[3.0, 4.0]]), a, a)[0] == pytest.approx(5.0)


def test_two_labels_are_one_person_whatever_their_spacing():
    assert len(labelled_people(np.array([[0.0, 0.0], [1.5, 0.0]]), 0.8)) == 1
    assert len(labelled_people(np.array([[0.0, 0.0]]), 0.8)) == 1
    assert labelled_people(np.zeros((0, 2)), 0.8) == []


def test_four_labels_pair_closest_first():
    legs = np.array([[0.0, 0.0], [0.3, 0.0], [3.0, 0.0], [3.2, 0.1]])
    people = labelled_people(legs, 0.8)
    assert len(people) == 2
    mids = sorted(float((a + b)[0] / 2) for a, b in people)
    assert mids == pytest.approx([0.15, 3.1])


def test_people_found_uses_the_segment_not_the_midpoint():
    legs = np.array([[2.0, -0.4], [2.0, 0.4]])
    # Near one leg but 0.4 m from the midpoint: found (within 0.35 m of the segment).
    assert people_found(np.array([[2.2, 0.35]]), legs, 0.35, 0.8) == (1, 1)
    assert people_found(np.array([[2.5, 0.0]]), legs, 0.35, 0.8) == (0, 1)
    assert people_found(np.zeros((0, 2)), legs, 0.35, 0.8) == (0, 1)
