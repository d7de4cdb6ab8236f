"""Full-speed loops (core/loops.py) and the suite's loop column."""
import dataclasses
import math

import numpy as np
from helpers import straight_pass
from social_eval.core.eval_params import EvalParams
from social_eval.core.loops import LoopParams, count_loops
from social_eval.core.metrics import compute_metrics
from social_eval.core.personal_space import PersonalSpaceParams
from social_eval.core.suite_report import category_rows, markdown_rows

DT = 0.1


def drive(segments):
    """(t, wrapped yaw, v) of a robot driving ``segments`` of (seconds, v m/s, omega rad/s)."""
    t, yaw, v = [0.0], [0.0], [0.0]
    for seconds, speed, omega in segments:
        for _ in range(int(round(seconds / DT))):
            t.append(t[-1] + DT)
            yaw.append(yaw[-1] + omega * DT)
            v.append(speed)
    wrapped = (np.array(yaw) + math.pi) % (2 * math.pi) - math.pi
    return np.array(t), wrapped, np.array(v)


def test_a_circle_at_speed_is_a_loop():
    # 0.5 m/s, 0.6 rad/s: 270 deg after 7.9 s.
    assert count_loops(*drive([(9.0, 0.5, 0.6)])) == 1


def test_two_circles_far_apart_count_twice_and_one_long_spiral_counts_once_per_span():
    assert count_loops(*drive([(9.0, 0.5, 0.6), (20.0, 0.5, 0.0), (9.0, 0.5, -0.6)])) == 2
    # 19.8 rad in 33 s: four 270-deg spans (7.9 s each) one after another, without overlap.
    assert count_loops(*drive([(33.0, 0.5, 0.6)])) == 4


def test_turning_in_place_a_u_turn_and_a_slalom_are_not_loops():
    assert count_loops(*drive([(9.0, 0.0, 0.8)])) == 0                   # in place: not moving
    assert count_loops(*drive([(6.0, 0.5, 0.0), (5.3, 0.3, 0.6), (6.0, 0.5, 0.0)])) == 0  # 180 deg
    slalom = [(2.0, 0.5, 0.9), (2.0, 0.5, -0.9)] * 8                     # +-1.8 rad swings
    assert count_loops(*drive(slalom)) == 0


def test_a_slow_turn_is_no_loop_and_the_thresholds_apply():
    t, yaw, v = drive([(9.0, 0.5, 0.6)])
    assert count_loops(t, yaw, v, LoopParams(speed=0.6)) == 0             # slower than loop_speed
    assert count_loops(t, yaw, v, LoopParams(window=5.0)) == 0            # 270 deg takes 7.9 s
    assert count_loops(t, yaw, v, LoopParams(angle=2 * math.pi)) == 0     # 5.4 rad < 2 pi
    # Moving only 60 % of the window: stops inside the turn.
    t, yaw, v = drive([(1.5, 0.5, 0.6), (4.0, 0.0, 0.0), (7.0, 0.5, 0.6)])
    assert count_loops(t, yaw, v, LoopParams(window=12.0, moving_fraction=0.7)) == 0
    assert count_loops(t, yaw, v, LoopParams(window=12.0, moving_fraction=0.5)) == 1


def test_bad_samples_and_short_traces_are_survived():
    t, yaw, v = drive([(9.0, 0.5, 0.6)])
    yaw[5] = np.nan
    v[7] = np.inf
    assert count_loops(t, yaw, v) == 1
    assert count_loops(np.array([0.0]), np.array([0.0]), np.array([0.0])) == 0
    assert count_loops(np.array([]), np.array([]), np.array([])) == 0


def test_episode_metrics_and_the_suite_table_count_looping_episodes():
    space, params = PersonalSpaceParams(), EvalParams()
    straight = straight_pass(1.0)
    t, yaw, v = drive([(9.0, 0.5, 0.6)])
    n = min(len(t), len(straight.t))
    pose = straight.robot_pose.copy()
    pose[:n, 2] = yaw[:n]
    twist = straight.robot_twist.copy()
    twist[:n, 0] = v[:n]
    # straight_pass samples every 0.05 s: the same yaw samples twice as fast is a faster turn, still a loop.
    looping = dataclasses.replace(straight, robot_pose=pose, robot_twist=twist)
    assert compute_metrics(straight, space, params).loops == 0
    assert compute_metrics(looping, space, params).loops == 1
    assert compute_metrics(looping, space, dataclasses.replace(params, loop_speed=1.0)).loops == 0
    social = [compute_metrics(looping, space, params), compute_metrics(straight, space, params)]
    ablation = [compute_metrics(dataclasses.replace(straight, info=dataclasses.replace(straight.info, social=False)),
                                space, params)]
    rows = category_rows(social + ablation, {"synthetic": "crossing"})
    get = {(r.category, r.social): r for r in rows}
    assert get[("crossing", True)].loop_episodes == 1 and get[("crossing", False)].loop_episodes == 0
    table = markdown_rows(rows).splitlines()
    column = [c.strip() for c in table[0].split("|")].index("loops (episodes)")
    assert [c.strip() for c in table[2].split("|")][column] == "1"
