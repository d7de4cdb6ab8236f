"""Robot kinematics, limits, command timeout, NaN commands, collisions and odometry drift."""
import math

import numpy as np
import pytest

from social_sim.core.robot import Robot, RobotParams
from social_sim.core.world import world_from_mapping

OPEN = world_from_mapping({"walls": [{"segment": [[100.0, -1.0], [100.0, 1.0]]}]})
NOBODY = (np.zeros((0, 2)), np.zeros(0, dtype=int))
FAST = RobotParams(max_linear_accel=100.0, max_angular_accel=100.0)


def drive(robot, v, w, seconds, dt=0.05, world=OPEN, people=NOBODY, t0=0.0, resend=True):
    events = []
    for k in range(int(round(seconds / dt))):
        t = t0 + k * dt
        if resend:
            robot.command(v, w, t)
        events += robot.step(t, dt, world, *people)
    return events


def test_straight_drive_covers_v_times_t():
    r = Robot(FAST, (1.0, 2.0, math.pi / 2))
    drive(r, 0.5, 0.0, 2.0)
    assert (r.state.x, r.state.y) == pytest.approx((1.0, 3.0), abs=0.03)


def test_constant_turn_follows_a_circle_of_radius_v_over_w():
    r = Robot(FAST, (0.0, 0.0, 0.0))
    drive(r, 0.5, 0.5, math.pi / 0.5)          # half a circle of radius 1 m
    assert (r.state.x, r.state.y) == pytest.approx((0.0, 2.0), abs=0.05)
    assert abs(abs(r.state.yaw) - math.pi) < 0.05


def test_commands_are_clamped_to_speed_limits():
    r = Robot(FAST, (0.0, 0.0, 0.0))
    drive(r, 5.0, 9.0, 0.5)
    assert r.state.v == pytest.approx(FAST.max_linear_speed)
    assert r.state.w == pytest.approx(FAST.max_angular_speed)
    drive(r, -5.0, 0.0, 0.5)
    assert r.state.v == pytest.approx(FAST.min_linear_speed)


def test_acceleration_limit_ramps_speed():
    params = RobotParams(max_linear_accel=0.5)
    r = Robot(params, (0.0, 0.0, 0.0))
    drive(r, 0.6, 0.0, 0.4)
    assert r.state.v == pytest.approx(0.2, abs=1e-9)


def test_command_timeout_stops_the_robot():
    r = Robot(RobotParams(cmd_timeout=0.5), (0.0, 0.0, 0.0))
    r.command(0.5, 0.0, 0.0)
    drive(r, 0, 0, 3.0, resend=False)
    assert r.state.v == 0.0
    x_stopped = r.state.x
    assert 0.1 < x_stopped < 0.5
    drive(r, 0, 0, 1.0, resend=False, t0=3.0)
    assert r.state.x == x_stopped


def test_nan_command_is_ignored_and_previous_command_kept():
    r = Robot(FAST, (0.0, 0.0, 0.0))
    assert r.command(0.4, 0.0, 0.0).accepted
    result = r.command(float("nan"), 0.0, 0.05)
    assert not result.accepted and "non-finite" in result.reason
    assert not r.command(0.1, float("inf"), 0.05).accepted
    r.step(0.0, 0.05, OPEN, *NOBODY)
    assert r.state.v == pytest.approx(0.4)


def test_driving_into_a_wall_is_blocked_and_recorded_once():
    wall = world_from_mapping({"walls": [{"segment": [[1.0, -2.0], [1.0, 2.0]]}]})
    r = Robot(FAST, (0.0, 0.0, 0.0))
    events = drive(r, 0.5, 0.0, 4.0, world=wall)
    assert r.state.x < 1.0 - FAST.footprint_radius + 1e-9
    assert len(events) == 1 and events[0].kind == "wall"
    assert r.collisions == events


def test_polygon_footprint_hits_clutter_circle():
    chair_leg = world_from_mapping({"clutter": [{"circle": {"center": [1.0, 0.25], "radius": 0.02}}]})
    params = RobotParams(max_linear_accel=100.0, footprint=((0.3, 0.3), (-0.3, 0.3), (-0.3, -0.3), (0.3, -0.3)))
    r = Robot(params, (0.0, 0.0, 0.0))
    events = drive(r, 0.5, 0.0, 3.0, world=chair_leg)
    assert [e.kind for e in events] == ["clutter"]
    assert r.state.x == pytest.approx(1.0 - 0.32, abs=0.03)
    assert params.bounding_radius == pytest.approx(math.hypot(0.3, 0.3))


def test_touching_a_person_is_recorded_per_contact():
    r = Robot(FAST, (0.0, 0.0, 0.0))
    people = (np.array([[1.0, 0.0]]), np.array([7]))
    events = drive(r, 0.5, 0.0, 4.0, people=people)
    assert [(e.kind, e.object_id) for e in events] == [("person", 7)]


def test_odometry_drift_moves_map_to_odom_away_from_identity():
    exact = Robot(FAST, (2.0, 1.0, 0.3))
    drive(exact, 0.5, 0.2, 5.0)
    assert exact.map_to_odom() == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)
    drifting = Robot(RobotParams(max_linear_accel=100.0, odom_linear_scale_error=0.05,
                                 odom_angular_bias=0.02), (2.0, 1.0, 0.3))
    drive(drifting, 0.5, 0.2, 5.0)
    mx, my, myaw = drifting.map_to_odom()
    assert math.hypot(mx, my) > 0.05 and abs(myaw) == pytest.approx(0.1, abs=1e-6)
    # map->odom * odom->base must give the true pose.
    from social_sim.core.geometry import compose
    assert compose(drifting.map_to_odom(), drifting.odom_pose()) == pytest.approx(
        (drifting.state.x, drifting.state.y, drifting.state.yaw), abs=1e-9)
