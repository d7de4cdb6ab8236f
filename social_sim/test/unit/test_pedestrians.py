"""Pedestrians: waypoints (wait, loop, stop), walls are never crossed, the robot as a switchable agent."""
import numpy as np
import pytest

from social_sim.core.gait import GaitParams
from social_sim.core.geometry import segments_intersect
from social_sim.core.pedestrians import Crowd, PedestrianParams, PedestrianSpec, Waypoint
from social_sim.core.scenario import load_scenario
from social_sim.core.simulation import Simulation
from social_sim.core.world import world_from_mapping

ROOM = world_from_mapping({"walls": [{"rectangle": {"center": [0, 0], "size": [20, 20]}}]})
FAR = np.array([100.0, 100.0])


def crowd(specs, **params):
    return Crowd(specs, PedestrianParams(speed_variation=0.0, **params), GaitParams(), ROOM,
                 np.random.default_rng(0))


def run(c, seconds, dt=0.05, robot=FAR, robot_vel=np.zeros(2)):
    track = []
    for k in range(int(round(seconds / dt))):
        c.step(k * dt, dt, robot, robot_vel, 0.25)
        track.append(c.positions.copy())
    return np.array(track)


def test_crowd_world_walkers_never_cross_a_wall_in_60_s(worlds_dir):
    sim = Simulation(load_scenario(worlds_dir / "crowd_hall.yaml"))
    seg_a, seg_b = sim.world.seg_a, sim.world.seg_b
    prev = sim.people().positions
    start = prev.copy()
    farthest = np.zeros(len(prev))
    crossings = 0
    min_clearance = np.inf
    for _ in sim.run(60.0, controller=lambda s: (0.5, 0.3)):
        now = sim.people().positions
        crossings += int(segments_intersect(prev, now, seg_a, seg_b).sum())
        prev = now
        farthest = np.maximum(farthest, np.linalg.norm(now - start, axis=1))
        lo, hi = np.array([-10.0, -7.0]), np.array([10.0, 7.0])
        min_clearance = min(min_clearance, float(np.min(np.minimum(now - lo, hi - now))))
    assert crossings == 0
    assert min_clearance > 0.0
    walked_far = np.count_nonzero(farthest > 3.0)
    assert walked_far >= 9                              # everyone but the stander really walked around


def test_a_person_pushed_at_a_wall_slides_along_it_instead_of_through():
    c = crowd([PedestrianSpec(1, (9.7, 0.0), behaviour="scripted", speed=1.5, waypoints=(Waypoint((12.0, 3.0)),))])
    track = run(c, 5.0)
    assert np.all(track[:, 0, 0] < 10.0)


def test_scripted_person_waits_at_a_waypoint_then_continues():
    spec = PedestrianSpec(1, (0.0, 0.0), behaviour="scripted", speed=1.0,
                          waypoints=(Waypoint((2.0, 0.0), wait=2.0), Waypoint((2.0, 3.0))))
    c = crowd([spec])
    track = run(c, 9.0)
    t = np.arange(1, len(track) + 1) * 0.05
    at_first = np.linalg.norm(track[:, 0] - [2.0, 0.0], axis=1) < 0.31
    assert (t[at_first].max() - t[at_first].min()) >= 2.0      # stood there for the wait
    assert np.linalg.norm(track[-1, 0] - [2.0, 3.0]) < 0.31      # then went on and stopped at the end
    assert np.linalg.norm(track[-1, 0] - track[-20, 0]) < 1e-9


def test_looping_person_returns_to_the_first_waypoint():
    spec = PedestrianSpec(1, (0.0, 0.0), behaviour="social_force", speed=1.2, loop=True,
                          waypoints=(Waypoint((4.0, 0.0)), Waypoint((0.0, 0.0))))
    track = run(crowd([spec]), 20.0)
    x = track[:, 0, 0]
    assert np.count_nonzero((x[1:] > 3.5) & (x[:-1] <= 3.5)) >= 2     # reached the far end twice


def test_start_time_delays_walking():
    spec = PedestrianSpec(1, (0.0, 0.0), behaviour="scripted", speed=1.0, start_time=2.0,
                          waypoints=(Waypoint((5.0, 0.0)),))
    track = run(crowd([spec]), 3.0)
    assert np.all(track[:39, 0, 0] == 0.0) and track[-1, 0, 0] > 0.5


def _closest_approach(react: bool) -> float:
    spec = PedestrianSpec(1, (-5.0, 0.0), behaviour="social_force", speed=1.0, react_to_robot=react,
                          waypoints=(Waypoint((5.0, 0.0)),))
    c = crowd([spec])
    robot = np.array([0.0, 0.05])
    track = run(c, 12.0, robot=robot)
    return float(np.min(np.linalg.norm(track[:, 0] - robot, axis=1)))


def test_person_avoids_robot_only_when_reacting_to_it():
    assert _closest_approach(True) > 0.5
    assert _closest_approach(False) < 0.1


def test_people_avoid_each_other_head_on():
    specs = [PedestrianSpec(1, (-5.0, 0.0), speed=1.2, waypoints=(Waypoint((5.0, 0.0)),)),
             PedestrianSpec(2, (5.0, 0.05), speed=1.2, waypoints=(Waypoint((-5.0, 0.0)),))]
    track = run(crowd(specs), 12.0)
    gap = np.linalg.norm(track[:, 0] - track[:, 1], axis=1)
    assert gap.min() > 0.45
    assert track[-1, 0, 0] > 4.0 and track[-1, 1, 0] < -4.0


def test_variation_draws_different_speeds_per_person_reproducibly():
    specs = [PedestrianSpec(i, (float(i), 0.0)) for i in range(5)]
    a = Crowd(specs, PedestrianParams(speed_variation=0.1), GaitParams(), ROOM, np.random.default_rng(4))
    b = Crowd(specs, PedestrianParams(speed_variation=0.1), GaitParams(), ROOM, np.random.default_rng(4))
    assert np.array_equal(a.pref_speed, b.pref_speed)
    assert len(np.unique(a.pref_speed)) == 5
    assert not np.array_equal(a.gait.leg_radius, Crowd(specs, PedestrianParams(speed_variation=0.1),
                                                       GaitParams(), ROOM, np.random.default_rng(5)).gait.leg_radius)


def test_invalid_behaviour_is_refused():
    from human_tracker.core.params import ParameterError
    with pytest.raises(ParameterError, match="behaviour"):
        crowd([PedestrianSpec(1, (0.0, 0.0), behaviour="teleport")])
