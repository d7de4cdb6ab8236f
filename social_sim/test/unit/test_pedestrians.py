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
    from social_common.params import ParameterError
    with pytest.raises(ParameterError, match="behaviour"):
        crowd([PedestrianSpec(1, (0.0, 0.0), behaviour="teleport")])


# --- the robot as people see it: reaction time, personal distance, inattentive people -------------------

CORRIDOR = world_from_mapping({"walls": [{"polygon": [[-10, -1.5], [10, -1.5], [10, 1.5], [-10, 1.5]]}]})
ROBOT_RADIUS = 0.2


def _drive(c, robot_at, seconds, dt=0.05):
    """Step crowd ``c`` with the robot at ``robot_at(k)`` (position after step k); returns positions
    (K, N, 2), velocities (K, N, 2) and robot positions (K, 2)."""
    pos, vel, rob = [], [], []
    prev = None
    for k in range(int(round(seconds / dt))):
        r = np.asarray(robot_at(k), float)
        v = np.zeros(2) if prev is None else (r - prev) / dt
        prev = r
        c.step(k * dt, dt, r, v, ROBOT_RADIUS)
        pos.append(c.positions.copy())
        vel.append(c.velocities.copy())
        rob.append(r)
    return np.array(pos), np.array(vel), np.array(rob)


def _walker(start, goal, world=ROOM, seed=0, speed=1.2, react=True, **params):
    spec = PedestrianSpec(1, start, speed=speed, react_to_robot=react, waypoints=(Waypoint(goal),))
    return Crowd([spec], PedestrianParams(speed_variation=0.0, **params), GaitParams(), world,
                 np.random.default_rng(seed))


def test_defaults_are_the_published_robot_parameters():
    p = PedestrianParams()
    # Ferrer, Garrell & Sanfeliu 2013 person-robot calibration; Hall's personal zone; reaction time.
    assert (p.robot_strength, p.robot_range, p.robot_anisotropy) == (2.66, 0.79, 0.59)
    assert p.robot_personal_distance == 0.45
    assert 0.2 <= p.robot_reaction_time <= 1.0
    assert p.inattentive_fraction == 0.0


def test_a_person_reacts_to_a_robot_that_appears_only_after_the_reaction_time():
    # A person stands; the robot appears 0.6 m in front of it at step 20 (t = 1.05 s after that step).
    dt, appear = 0.05, 20
    spot = np.array([0.6, 0.0])
    c = Crowd([PedestrianSpec(1, (0.0, 0.0), heading=0.0)], PedestrianParams(speed_variation=0.0), GaitParams(),
              ROOM, np.random.default_rng(0))
    _, vel, _ = _drive(c, lambda k: spot if k >= appear else FAR, 3.0, dt)
    speed = np.linalg.norm(vel[:, 0], axis=1)
    delay_steps = int(round(PedestrianParams().robot_reaction_time / dt))   # 10 steps = 0.5 s
    assert np.all(speed[:appear + delay_steps] < 1e-9)                 # nothing before the delay has passed
    assert speed[appear + delay_steps] > 0.05                         # then the push builds at once
    assert np.all(vel[appear + delay_steps:appear + delay_steps + 10, 0, 0] < 0.0)   # away from the robot


def test_zero_reaction_time_reacts_in_the_same_step():
    c = Crowd([PedestrianSpec(1, (0.0, 0.0))], PedestrianParams(speed_variation=0.0, robot_reaction_time=0.0),
              GaitParams(), ROOM, np.random.default_rng(0))
    _, vel, _ = _drive(c, lambda k: np.array([0.6, 0.0]) if k >= 20 else FAR, 1.5)
    assert np.all(np.linalg.norm(vel[:20, 0], axis=1) < 1e-9) and np.linalg.norm(vel[20, 0]) > 0.05


def test_a_change_of_robot_course_is_noticed_only_after_the_reaction_time():
    # Same walker, same robot path up to step 40 (the robot is within the interaction range); from
    # step 41 the robot either keeps going or turns towards the walker. The walker's tracks are
    # identical until the turn could have been seen, T_r later.
    dt, turn = 0.05, 40

    def robot(turns):
        def at(k):
            y = 1.5 if (k <= turn or not turns) else 1.5 - 0.04 * (k - turn)
            return np.array([2.0 - 0.04 * k, y])
        return at

    a, _, rob = _drive(_walker((-4.0, 0.0), (6.0, 0.0)), robot(False), 5.0, dt)
    b, _, _ = _drive(_walker((-4.0, 0.0), (6.0, 0.0)), robot(True), 5.0, dt)
    assert np.linalg.norm(a[turn, 0] - rob[turn]) < PedestrianParams().interaction_range - 1.0
    delay_steps = int(round(PedestrianParams().robot_reaction_time / dt))
    first_seen = turn + 1 + delay_steps                         # step using the first turned robot state
    same = np.all(np.abs(a - b) < 1e-12, axis=(1, 2))
    assert np.all(same[:first_seen])                            # no reaction before the delay
    assert not same[first_seen]                                  # then it does react
    assert np.max(np.abs(a - b)) > 0.05


def _passing(react, speed=1.2, offset=0.05, world=ROOM, seed=0):
    c = _walker((-5.0, offset), (5.0, offset), world=world, seed=seed, speed=speed, react=react)
    pos, vel, _ = _drive(c, lambda k: np.zeros(2), 20.0)
    gap = np.linalg.norm(pos[:, 0], axis=1) - PedestrianParams().person_radius - ROBOT_RADIUS
    return pos[:, 0], vel[:, 0], gap


@pytest.mark.parametrize("speed, offset", [(1.0, 0.05), (1.2, 0.05), (1.2, 0.4), (0.8, 0.2)])
def test_an_attentive_walker_keeps_the_personal_distance_from_a_standing_robot(speed, offset):
    track, _, gap = _passing(True, speed, offset)
    assert gap.min() >= PedestrianParams().robot_personal_distance - 0.05
    assert track[-1, 0] > 4.5                                   # and still gets past it


def test_an_inattentive_walker_keeps_its_line_and_speed_and_walks_into_the_robot():
    track, vel, gap = _passing(False, 1.2, 0.05)
    assert np.max(np.abs(track[:, 1] - 0.05)) < 1e-9             # no sideways step at all
    walking = slice(60, 140)                                     # 3-7 s: after accelerating, before the goal
    assert np.all(np.linalg.norm(vel[walking], axis=1) > 1.2 * 0.99)   # does not slow down for it
    assert gap.min() < 0.0                                       # it walks into the robot (a contact)


def _head_on(react, seed=0, **params):
    # 3 m corridor; the walker comes towards a robot driving -x at 0.4 m/s on the centre line.
    c = _walker((-6.0, 0.05), (8.0, 0.05), world=CORRIDOR, seed=seed, react=react, **params)
    pos, vel, rob = _drive(c, lambda k: np.array([4.0 - 0.02 * k, 0.0]), 10.0)
    gap = np.linalg.norm(pos[:, 0] - rob, axis=1) - PedestrianParams().person_radius - ROBOT_RADIUS
    return pos[:, 0], gap


def test_head_on_in_a_corridor_the_attentive_person_yields_sideways_the_inattentive_does_not():
    # The robot does not avoid: the attentive walker brakes and steps aside (the circular social force
    # steers late, so with the reaction time it may brush the robot: gap >= -0.2 m); the inattentive one
    # walks straight into it.
    track, gap = _head_on(True)
    assert np.max(np.abs(track[:, 1])) > 0.5                      # stepped aside
    assert track[-1, 0] > 1.5                                     # then went on past the robot
    inattentive_track, inattentive_gap = _head_on(False)
    assert np.max(np.abs(inattentive_track[:, 1] - 0.05)) < 0.05  # kept its line (walls barely matter)
    assert inattentive_gap.min() < -0.3                            # and ran into the robot
    assert gap.min() > -0.2 and gap.min() > inattentive_gap.min() + 0.2


def test_inattentive_fraction_draws_inattentive_walkers_deterministically_per_seed():
    specs = [PedestrianSpec(i, (float(i), 0.0)) for i in range(40)]

    def react(seed, fraction=0.3, specs=specs):
        return Crowd(specs, PedestrianParams(inattentive_fraction=fraction), GaitParams(), ROOM,
                     np.random.default_rng(seed)).react

    assert np.array_equal(react(7), react(7))
    assert not np.array_equal(react(7), react(8))
    assert 4 <= np.count_nonzero(~react(7)) <= 20                   # ~30 % of 40
    assert react(7, 0.0).all() and not react(7, 1.0).any()
    # explicit react_to_robot: false stays inattentive whatever is drawn
    forced = [PedestrianSpec(0, (0.0, 0.0), react_to_robot=False)] + specs[1:]
    assert not react(7, 0.3, forced)[0]
    # drawing inattention does not move anything else the person drew
    a = Crowd(specs, PedestrianParams(), GaitParams(), ROOM, np.random.default_rng(7))
    b = Crowd(specs, PedestrianParams(inattentive_fraction=0.3), GaitParams(), ROOM, np.random.default_rng(7))
    assert np.array_equal(a.pref_speed, b.pref_speed) and np.array_equal(a.gait.leg_radius, b.gait.leg_radius)


def test_the_robot_reaction_is_deterministic_for_a_seed(worlds_dir):
    def run_once(seed):
        sim = Simulation(load_scenario(worlds_dir / "crowd_hall.yaml"), seed=seed)
        for _ in sim.run(20.0, controller=lambda s: (0.5, 0.2)):
            pass
        return sim.people().positions

    assert np.array_equal(run_once(3), run_once(3))
    assert not np.array_equal(run_once(3), run_once(4))


def test_robot_parameters_load_from_scenario_yaml_and_bad_ones_are_refused(tmp_path):
    from social_sim.core.scenario import WorldFileError
    text = """
world: {walls: [{rectangle: {center: [0, 0], size: [10, 10]}}]}
robot: {start: [0, 0, 0]}
pedestrian_params: {robot_reaction_time: 0.3, robot_personal_distance: 0.6, robot_anisotropy: 0.5,
                    inattentive_fraction: 0.25}
"""
    path = tmp_path / "s.yaml"
    path.write_text(text)
    p = load_scenario(path).pedestrian_params
    assert (p.robot_reaction_time, p.robot_personal_distance, p.robot_anisotropy, p.inattentive_fraction) == \
        (0.3, 0.6, 0.5, 0.25)
    path.write_text(text.replace("inattentive_fraction: 0.25", "inattentive_fraction: 1.5"))
    with pytest.raises(WorldFileError, match="inattentive_fraction"):
        load_scenario(path)
    path.write_text(text.replace("robot_reaction_time: 0.3", "robot_reaction_time: -0.1"))
    with pytest.raises(WorldFileError, match="robot_reaction_time"):
        load_scenario(path)
