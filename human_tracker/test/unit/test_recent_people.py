"""RecentPeople: who is near a confident person of the last moments."""
import numpy as np

from human_tracker.core.recent_people import RecentPeople


def test_near_a_remembered_person_until_the_memory_runs_out():
    m = RecentPeople(memory=1.0, radius=0.5)
    m.remember(10.0, [[2.0, 0.0]])
    assert m.near(10.5, [[2.3, 0.1], [3.0, 0.0]]).tolist() == [True, False]
    assert m.near(11.0, [[2.3, 0.1]]).tolist() == [True]      # exactly the memory: still recent
    assert m.near(11.01, [[2.3, 0.1]]).tolist() == [False]
    assert len(m) == 0


def test_time_going_backwards_forgets_everything():
    m = RecentPeople(memory=5.0, radius=0.5)
    m.remember(10.0, [[1.0, 1.0]])
    assert m.near(9.0, [[1.0, 1.0]]).tolist() == [False]


def test_disabled_memory_and_unknown_stamps_never_gate():
    off = RecentPeople(memory=0.0, radius=0.5)
    off.remember(1.0, [[0.0, 0.0]])
    assert off.near(1.0, [[0.0, 0.0]]).tolist() == [False]
    m = RecentPeople(memory=1.0, radius=0.5)
    m.remember(float("nan"), [[0.0, 0.0]])
    assert len(m) == 0 and m.near(float("nan"), [[0.0, 0.0]]).tolist() == [False]
    assert m.near(1.0, np.zeros((0, 2))).shape == (0,)
