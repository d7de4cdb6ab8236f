"""Gait invariants: stance/swing, leg bounds, legs follow the body, standing people keep legs planted."""
import math

import numpy as np
import pytest

from social_sim.core.gait import Gait, GaitParams, swing_profile


def make_gait(n=1, width=0.3, step=0.55, radius=0.06, heading=0.0, pos=(0.0, 0.0)):
    return Gait(np.full(n, radius), np.full(n, width), np.full(n, step),
                np.tile(np.array(pos, float), (n, 1)), np.full(n, heading),
                GaitParams().standing_speed, GaitParams().plant_tolerance)


def walk(gait, velocity, duration, dt, start=(0.0, 0.0)):
    """Drive one body at constant velocity; returns body and leg trajectories."""
    pos = np.array([start], float)
    vel = np.array([velocity], float)
    bodies, feet = [], []
    for _ in range(int(round(duration / dt))):
        pos = pos + vel * dt
        gait.update(pos, vel, dt)
        bodies.append(pos[0].copy())
        feet.append(gait.feet[0].copy())
    return np.array(bodies), np.array(feet)


def test_swing_profile_covers_the_step_and_peaks_at_twice_the_mean_speed():
    u = np.linspace(0.0, 1.0, 1001)
    s = swing_profile(u)
    assert s[0] == pytest.approx(0.0) and s[-1] == pytest.approx(1.0)
    assert np.all(np.diff(s) >= 0.0)
    assert np.max(np.gradient(s, u)) == pytest.approx(2.0, rel=0.01)


def test_walking_alternates_one_stance_leg_with_one_swing_leg():
    dt, v = 0.01, 1.2
    _, feet = walk(make_gait(), (v, 0.0), 6.0, dt)
    speed = np.linalg.norm(np.diff(feet, axis=0), axis=2) / dt        # (T, 2)
    steady = speed[200:]
    # At every instant at most one leg moves; each leg is planted about half of the time.
    assert np.all(steady.min(axis=1) < 1e-9)
    planted = (steady < 1e-9).mean(axis=0)
    assert np.all((planted > 0.4) & (planted < 0.6))


def test_swing_speed_peaks_near_four_times_walking_speed():
    dt, v = 0.005, 1.0
    _, feet = walk(make_gait(), (v, 0.0), 6.0, dt)
    speed = np.linalg.norm(np.diff(feet, axis=0), axis=2) / dt
    assert np.max(speed[400:]) == pytest.approx(4.0 * v, rel=0.1)


def test_legs_stay_within_stance_bounds_of_the_body():
    dt, v, width, step = 0.05, 1.4, 0.3, 0.55
    bodies, feet = walk(make_gait(width=width, step=step), (v, 0.0), 10.0, dt)
    reach = np.linalg.norm(feet - bodies[:, None, :], axis=2)[40:]      # after the first steps
    stride = 2.0 * v * step
    # A stance leg is at most half a stride (+ one update) behind or ahead of the body.
    assert reach.max() <= math.hypot(stride / 4.0 + v * dt, width / 2.0) + 0.03
    separation = np.linalg.norm(feet[40:, 0] - feet[40:, 1], axis=1)
    assert separation.max() <= math.hypot(stride / 2.0 + v * dt, width) + 0.03
    assert separation.min() >= width - 1e-9
    # Left leg stays left of the direction of travel, right leg right (no crossing over).
    assert np.all(feet[20:, 0, 1] > 0.0) and np.all(feet[20:, 1, 1] < 0.0)


def test_mean_leg_position_follows_the_body():
    dt, v = 0.05, 1.2
    bodies, feet = walk(make_gait(), (v * math.cos(0.5), v * math.sin(0.5)), 12.0, dt)
    error = np.linalg.norm(feet.mean(axis=1) - bodies, axis=1)
    assert error[20:].max() < 0.2            # within a fraction of a step at any instant
    assert error[20:].mean() < 0.1


def test_standing_person_keeps_both_legs_planted():
    gait = make_gait(pos=(2.0, 1.0), heading=0.7)
    start = gait.feet.copy()
    bodies, feet = walk(gait, (0.0, 0.0), 5.0, 0.05, start=(2.0, 1.0))
    assert np.all(feet == start[0])
    assert np.linalg.norm(feet[0, 0] - feet[0, 1]) == pytest.approx(0.3)


def test_walker_that_stops_sets_both_feet_beside_the_body_and_stands_still():
    dt = 0.05
    gait = make_gait()
    walk(gait, (1.0, 0.0), 3.0, dt)
    body = np.array([3.0, 0.0])
    for _ in range(40):                       # 2 s standing
        gait.update(body[None, :], np.zeros((1, 2)), dt)
    before = gait.feet.copy()
    for _ in range(20):
        gait.update(body[None, :], np.zeros((1, 2)), dt)
    assert np.array_equal(before, gait.feet)
    assert np.linalg.norm(gait.feet[0].mean(axis=0) - body) < GaitParams().plant_tolerance


def test_sampled_people_get_leg_geometry_inside_the_configured_ranges():
    params = GaitParams()
    gait = Gait.sample(params, np.zeros((200, 2)), np.zeros(200), np.random.default_rng(1))
    assert gait.leg_radius.min() >= 0.05 and gait.leg_radius.max() <= 0.07
    assert gait.stance_width.min() >= 0.2 and gait.stance_width.max() <= 0.35
    assert gait.step_duration.min() >= 0.5 and gait.step_duration.max() <= 0.6
    assert gait.leg_circles().shape == (400, 3)
