"""Social metrics on synthetic traces with analytically known answers."""
import dataclasses
import math

import numpy as np
import pytest

from helpers import straight_pass
from social_eval.core.episode import END_ABORTED, END_GOAL, END_TIME_LIMIT
from social_eval.core.eval_params import EvalParams
from social_eval.core.metrics import (OUTCOME_ABORTED, OUTCOME_COLLISION, OUTCOME_GOAL_MISSED, OUTCOME_SUCCESS,
                                      OUTCOME_TIMEOUT, compute_metrics, path_length,
                                      rms_second_derivative, sign_flips)
from social_eval.core.personal_space import PersonalSpaceParams

SPACE = PersonalSpaceParams()
PARAMS = EvalParams()


def metrics(trace, params=PARAMS):
    return compute_metrics(trace, SPACE, params)


def test_closest_approach_of_a_straight_pass_is_the_lateral_offset():
    m = metrics(straight_pass(0.7))
    assert m.min_person_distance == pytest.approx(0.7, abs=1e-9)
    assert m.min_boundary_distance == pytest.approx(0.3, abs=1e-9)
    assert m.path_length == pytest.approx(10.0, abs=1e-6)
    assert m.outcome == OUTCOME_SUCCESS and m.time_to_goal == pytest.approx(20.0)


def test_intrusion_time_equals_the_chord_inside_the_threshold_contour():
    # cost >= 64 <=> 252 exp(-r^2 / 0.5) + 0.5 >= 64 <=> r^2 <= 0.5 ln(252 / 63.5) = 0.68920
    # lateral 0.7 m: chord half length sqrt(0.68920 - 0.49) = 0.44631 m -> 0.89262 m at 0.5 m/s = 1.785 s
    m = metrics(straight_pass(0.7))
    assert m.intrusion_time == pytest.approx(1.785, abs=0.051)
    # 0.9 m lateral never reaches cost 64 (r^2 = 0.81 > 0.689)
    assert metrics(straight_pass(0.9)).intrusion_time == 0.0


def test_intrusion_threshold_is_a_parameter():
    low = dataclasses.replace(PARAMS, intrusion_cost_threshold=20.0)
    assert metrics(straight_pass(0.9), low).intrusion_time > 0.0


def test_discomfort_counts_steps_closer_than_0_2_m_between_boundaries():
    # boundary < 0.2 m <=> centre distance < 0.6 m; lateral 0.5: chord 2 sqrt(0.36 - 0.25) = 0.66332 m of 10 m
    m = metrics(straight_pass(0.5))
    assert m.discomfort_frequency == pytest.approx(0.066332, abs=0.006)
    assert metrics(straight_pass(0.7)).discomfort_frequency == 0.0


def test_overlapping_bodies_are_a_collision_even_without_a_reported_contact():
    assert metrics(straight_pass(0.3)).outcome == OUTCOME_COLLISION


def test_reported_contact_is_a_collision():
    assert metrics(straight_pass(1.0, collisions=1)).outcome == OUTCOME_COLLISION


def test_outcomes_when_the_goal_is_not_reached():
    short = straight_pass(1.0, x1=2.0, goal=(5.0, 0.0, 0.0), end_reason=END_TIME_LIMIT)
    assert metrics(short).outcome == OUTCOME_TIMEOUT
    assert math.isnan(metrics(short).time_to_goal)
    assert metrics(dataclasses.replace(short, info=dataclasses.replace(short.info, end_reason=END_ABORTED))
                   ).outcome == OUTCOME_ABORTED
    assert metrics(dataclasses.replace(short, info=dataclasses.replace(short.info, end_reason=END_GOAL))
                   ).outcome == OUTCOME_GOAL_MISSED


def test_arriving_after_the_time_limit_is_not_a_success():
    assert metrics(straight_pass(1.0, time_limit=10.0)).outcome == OUTCOME_TIMEOUT


def test_samples_before_the_goal_do_not_count():
    trace = straight_pass(0.7, goal_sent_time=12.0)  # the closest approach (t = 10 s) is before the goal
    m = metrics(trace)
    assert m.min_person_distance > 0.7 + 0.5
    assert m.path_length == pytest.approx(4.0, abs=1e-6)
    assert m.intrusion_time == 0.0


def test_absent_people_are_nan_rows_and_ignored():
    trace = straight_pass(0.7)
    trace.people_xy[150:250] = np.nan  # gone around the closest approach (t = 10 s, sample 200)
    m = metrics(trace)
    assert m.min_person_distance > 0.7
    assert np.isfinite(m.discomfort_frequency)


def test_walking_person_egg_counts_longer_ahead_than_behind():
    # robot standing at the origin; a person walks +x at 1 m/s along y = 0.9 from x = -10 to 10
    # (passes at t = 10 s). sigma_h = 2, sigma_s = 4/3, sigma_r = 1; cost >= 64 <=> exponent <= 1.37840:
    # ahead dx^2 / 8 + 0.81 / (32 / 9) <= 1.37840 -> dx <= 3.034 m (3.03 s); behind dx^2 / 2 -> 1.517 m
    trace = straight_pass(0.9, speed=1.0, x0=-10.0, x1=10.0)
    person_xy = trace.robot_pose[:, :2] + [0.0, 0.9]
    trace.people_xy = person_xy[:, None, :]
    trace.people_v = np.broadcast_to([1.0, 0.0], trace.people_v.shape).copy()
    trace.robot_pose = np.zeros_like(trace.robot_pose)
    info = trace.info
    before = metrics(dataclasses.replace(trace, info=dataclasses.replace(info, end_time=10.0)))
    after = metrics(dataclasses.replace(trace, info=dataclasses.replace(info, goal_sent_time=10.0)))
    assert before.intrusion_time == pytest.approx(3.034, abs=0.06)
    assert after.intrusion_time == pytest.approx(1.517, abs=0.06)


def test_path_length_of_a_square():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0], [np.nan, np.nan]], float)
    assert path_length(square) == pytest.approx(4.0)


def test_jerk_of_a_quadratic_speed_profile_is_its_second_derivative():
    t = np.arange(0.0, 5.0, 0.05)
    assert rms_second_derivative(t, 0.5 * t ** 2) == pytest.approx(1.0, rel=1e-6)
    assert rms_second_derivative(t, 3.0 * t) == pytest.approx(0.0, abs=1e-9)
    assert math.isnan(rms_second_derivative(t[:2], t[:2]))


def test_jerk_of_a_smooth_swerve_held_at_the_control_rate_is_mostly_the_staircase():
    # What the suite's angular jerk measures (README, "what still fails"): a smooth swerve (0.4 rad/s
    # sine over 3 s), sampled at the simulator's 0.05 s step. Commanded at 10 Hz, each command held for
    # two steps, it reads ~17 rad/s^3; the same swerve as a continuous profile reads ~1.8.
    t = np.arange(0.0, 6.0, 0.05)
    held = np.floor(t * 10.0 + 1e-9) / 10.0
    swerve = lambda x: 0.4 * np.sin(2.0 * np.pi * x / 3.0) * (x < 3.0)
    smooth, stairs = rms_second_derivative(t, swerve(t)), rms_second_derivative(t, swerve(held))
    assert 1.5 < smooth < 2.1
    assert 14.0 < stairs < 20.0


def test_sign_flips_ignore_the_deadband_and_nan():
    assert sign_flips(np.array([0.3, 0.01, -0.02, 0.2, -0.4, np.nan, -0.3, 0.5]), 0.05) == 2
    assert sign_flips(np.array([]), 0.05) == 0


def test_cycle_times_and_real_time_factor():
    trace = straight_pass(1.0)
    trace.cycle_times = np.array([0.001, 0.002, 0.003, 0.004, np.nan])
    m = metrics(trace)
    assert m.cycle_time_median_ms == pytest.approx(2.5)
    assert m.cycle_time_p95_ms == pytest.approx(3.85)
    assert m.real_time_factor == pytest.approx(2.0)
    assert math.isnan(metrics(straight_pass(1.0)).cycle_time_median_ms)


def test_no_people_gives_infinite_distance_and_no_intrusion():
    trace = straight_pass(1.0)
    trace.people_xy = np.zeros((len(trace.t), 0, 2))
    trace.people_v = np.zeros((len(trace.t), 0, 2))
    m = metrics(trace)
    assert m.min_person_distance == math.inf and m.intrusion_time == 0.0 and m.discomfort_frequency == 0.0
    assert m.outcome == OUTCOME_SUCCESS
