"""Suite evaluation: Wilson intervals, robot-caused collisions, freezing, suite definitions, the report."""
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from helpers import straight_pass
from social_common.params import ParameterError
from social_eval.core.collisions import judge_contacts
from social_eval.core.episode import EpisodeTrace, padded_people
from social_eval.core.eval_params import EvalParams
from social_eval.core.freezing import freezing_time, way_open
from social_eval.core.metrics import compute_metrics
from social_eval.core.personal_space import PersonalSpaceParams
from social_eval.core.statistics import paired_median_ratio, wilson_interval
from social_eval.core.suite_definition import load_suite, suite_from_mapping
from social_eval.core.suite_report import (OVERALL, category_rows, check_targets, markdown_contacts,
                                           worst_episodes, write_suite_report)

ROOT = Path(__file__).resolve().parents[3]
SPACE = PersonalSpaceParams()
KNOWN = ("crossing", "head_on", "doorway")


# --- statistics -------------------------------------------------------------------------------------
def test_wilson_interval_known_values():
    # Reference values (Newcombe 1998, table I: 81/263 -> 0.2553, 0.3662).
    low, high = wilson_interval(81, 263)
    assert low == pytest.approx(0.2553, abs=5e-4) and high == pytest.approx(0.3662, abs=5e-4)
    low, high = wilson_interval(30, 30)
    assert high == pytest.approx(1.0) and low == pytest.approx(0.8865, abs=5e-4)
    low, high = wilson_interval(0, 10)
    assert low == 0.0 and high == pytest.approx(0.2775, abs=5e-4)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    with pytest.raises(ValueError):
        wilson_interval(5, 4)


def test_paired_median_ratio_skips_missing_pairs():
    assert paired_median_ratio([(2.0, 1.0), (3.0, 1.0), (float("nan"), 1.0), (1.0, 0.0)]) == pytest.approx(2.5)


# --- collisions -------------------------------------------------------------------------------------
def _contact_trace(robot_speed: float, person_velocity=(0.0, 0.0), lateral=0.35):
    """Robot along y = 0 at robot_speed; a person whose boundary touches the robot at t = 1 s."""
    trace = straight_pass(lateral, speed=0.5, x0=-0.5, x1=0.5, person_velocity=person_velocity)
    trace.robot_twist[:, 0] = robot_speed
    trace.robot_pose[:, 0] = robot_speed * (trace.t - 1.0)  # at x = 0 when the contact is counted
    return dataclasses.replace(trace, collision_times=np.array([1.0]),
                               info=dataclasses.replace(trace.info, collisions=1))


def test_contact_of_a_driving_robot_is_the_robots():
    (judged,) = judge_contacts(_contact_trace(0.3))
    assert judged.with_person and judged.robot_caused


def test_walker_into_a_standing_robot_is_not_the_robots():
    (judged,) = judge_contacts(_contact_trace(0.0, person_velocity=(0.0, -0.1)))
    assert judged.with_person and not judged.robot_caused
    m = compute_metrics(_contact_trace(0.0, person_velocity=(0.0, -0.1)), SPACE, EvalParams())
    assert m.collisions == 1 and m.robot_collisions == 0 and m.outcome == "collision"


def test_slow_creep_toward_the_person_is_the_robots():
    # 0.03 m/s is below the speed threshold, but straight at a person ahead.
    trace = _contact_trace(0.03, lateral=0.0)
    trace.people_xy[:] = trace.robot_pose[:, None, :2] + np.array([0.4, 0.0])
    (judged,) = judge_contacts(trace)
    assert judged.approach_speed > 0.0 and judged.robot_caused


def test_wall_contact_is_always_the_robots():
    trace = _contact_trace(0.0, lateral=5.0)
    (judged,) = judge_contacts(trace)
    assert not judged.with_person and judged.robot_caused


def _tracked(trace, since: float, step: float = 0.1, offset: float = 0.1):
    """Tracker messages every `step` s up to the contact at 1 s: the person (truth + offset) from `since`
    on, a far-away false track before."""
    tt = np.arange(0.0, 1.0 + 1e-9, step)
    rows = []
    for stamp in tt:
        k = int(np.searchsorted(trace.t, stamp + 1e-9, side="right")) - 1
        truth = trace.people_xy[k, 0]
        rows.append([truth + [offset, 0.0]] if stamp >= since - 1e-9 else [[50.0, 50.0]])
    return dataclasses.replace(trace, tracked_t=tt, tracked_xy=padded_people([np.array(r) for r in rows]))


def test_a_contact_says_how_long_the_touched_person_had_been_tracked():
    base = _contact_trace(0.0, person_velocity=(0.0, -0.1))
    (late,) = judge_contacts(_tracked(base, since=0.6))
    assert late.tracked_for == pytest.approx(0.4)
    (early,) = judge_contacts(_tracked(base, since=0.0))
    assert early.tracked_for == pytest.approx(1.0)
    # A track 0.7 m off is someone else's: not tracked at the contact.
    (off,) = judge_contacts(_tracked(base, since=0.0, offset=0.7))
    assert off.tracked_for == 0.0
    # No tracker recording (ground truth fed): unknown.
    (unknown,) = judge_contacts(base)
    assert math.isnan(unknown.tracked_for)
    m = compute_metrics(_tracked(base, since=0.6), SPACE, EvalParams())
    assert m.contact_tracked_for == pytest.approx(0.4)
    assert math.isnan(compute_metrics(base, SPACE, EvalParams()).contact_tracked_for)
    wall = _tracked(_contact_trace(0.0, lateral=5.0), since=0.0)
    (judged,) = judge_contacts(wall)
    assert not judged.with_person and math.isnan(judged.tracked_for)


def test_tracked_people_survive_save_and_load_and_old_traces_load_without(tmp_path):
    trace = _tracked(_contact_trace(0.0, person_velocity=(0.0, -0.1)), since=0.5)
    back = EpisodeTrace.load(trace.save(tmp_path / "e.npz"))
    np.testing.assert_allclose(back.tracked_t, trace.tracked_t)
    np.testing.assert_allclose(back.tracked_xy, trace.tracked_xy)
    with np.load(tmp_path / "e.npz") as data:
        old = {k: data[k] for k in data.files if not k.startswith("tracked_")}
    np.savez(tmp_path / "old.npz", **old)
    old_trace = EpisodeTrace.load(tmp_path / "old.npz")
    assert old_trace.tracked_t.shape == (0,) and old_trace.tracked_xy.shape == (0, 0, 2)
    assert padded_people([np.zeros((2, 2)), np.zeros((0, 2))]).shape == (2, 2, 2)


def test_the_suite_report_lists_the_contacts_with_their_tracking():
    hit = compute_metrics(_tracked(_contact_trace(0.0, person_velocity=(0.0, -0.1)), since=0.6), SPACE,
                          EvalParams())
    text = markdown_contacts([hit], {"synthetic": "head_on"})
    assert "| synthetic | head_on | 1 / 0 | 0.4 |" in text
    assert markdown_contacts([], {}) == ""


# --- freezing ---------------------------------------------------------------------------------------
def _world(walls):
    from social_sim.core.world import world_from_mapping
    return world_from_mapping({"walls": walls})


CORRIDOR = _world([{"polygon": [[-6.0, -1.0], [6.0, -1.0], [6.0, 1.0], [-6.0, 1.0]]}])  # 2 m wide, 12 m long


def _stopped_trace(people_xy):
    """Robot standing at (-3, 0) for 10 s, goal (4, 0); people fixed at people_xy."""
    t = np.arange(0.0, 10.0, 0.05)
    pose = np.tile([-3.0, 0.0, 0.0], (len(t), 1))
    people = np.broadcast_to(np.asarray(people_xy, float), (len(t),) + np.asarray(people_xy, float).shape).copy()
    trace = straight_pass(5.0, x0=-3.0, x1=4.0)
    return dataclasses.replace(trace, t=t, robot_pose=pose, robot_twist=np.zeros((len(t), 2)),
                               people_xy=people, people_v=np.zeros_like(people), person_ids=np.arange(len(people_xy)),
                               info=dataclasses.replace(trace.info, goal=(4.0, 0.0, 0.0), end_time=float(t[-1])))


def test_stopping_with_a_gap_open_is_freezing():
    trace = _stopped_trace([[0.0, 0.55]])  # one person by the wall leaves ~1 m
    mask = np.ones(len(trace.t), dtype=bool)
    assert freezing_time(trace, CORRIDOR, mask) == pytest.approx(10.0, abs=0.1)


def test_waiting_behind_a_blocking_group_is_not_freezing():
    trace = _stopped_trace([[0.0, -0.6], [0.0, 0.0], [0.0, 0.6]])  # wall to wall
    mask = np.ones(len(trace.t), dtype=bool)
    assert freezing_time(trace, CORRIDOR, mask) == 0.0


def test_way_open_respects_the_robot_radius():
    def room_with_door(half_gap):
        return _world([{"polygon": [[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0]]},
                       {"segment": [[0.0, -3.0], [0.0, -half_gap]]}, {"segment": [[0.0, half_gap], [0.0, 3.0]]}])
    start, goal, nobody = np.array([-2.0, 0.0]), np.array([2.0, 0.0]), np.zeros((0, 2))
    assert not way_open(room_with_door(0.2), start, goal, nobody, 0.2, 0.2)  # 0.4 m gap
    assert way_open(room_with_door(0.45), start, goal, nobody, 0.2, 0.2)  # 0.9 m door
    assert not way_open(room_with_door(0.45), start, goal, np.array([[0.0, 0.0]]), 0.2, 0.2)  # a person in it


def test_moving_robot_never_freezes():
    trace = straight_pass(1.0)
    assert freezing_time(trace, CORRIDOR, np.ones(len(trace.t), dtype=bool)) == 0.0


# --- latency in the trace -----------------------------------------------------------------------------
def test_latency_percentiles_and_old_traces(tmp_path):
    trace = dataclasses.replace(straight_pass(1.0), cmd_latencies=np.linspace(0.01, 0.1, 100))
    m = compute_metrics(trace, SPACE, EvalParams())
    assert m.latency_p50_ms == pytest.approx(55.0, abs=0.6) and m.latency_p99_ms == pytest.approx(99.1, abs=0.2)
    path = trace.save(tmp_path / "t.npz")
    assert np.allclose(EpisodeTrace.load(path).cmd_latencies, trace.cmd_latencies)
    # a trace written before cmd_latencies existed
    with np.load(path) as data:
        arrays = {k: data[k] for k in data.files if k != "cmd_latencies"}
    np.savez(tmp_path / "old.npz", **arrays)
    assert len(EpisodeTrace.load(tmp_path / "old.npz").cmd_latencies) == 0
    assert math.isnan(compute_metrics(straight_pass(1.0), SPACE, EvalParams()).latency_p50_ms)


# --- suite definitions --------------------------------------------------------------------------------
def test_suite_definition_validation():
    suite = suite_from_mapping({"name": "q", "seed": 3, "categories": {"crossing": 2, "doorway": 1}}, KNOWN)
    assert suite.worlds == 3 and suite.episodes == 6 and suite.variants == ("social", "ablation")
    for bad, key in (({"name": "q", "seed": 3, "categories": {"nope": 1}}, "categories.nope"),
                     ({"name": "q", "seed": -1, "categories": {"crossing": 1}}, "seed"),
                     ({"name": "q", "seed": 1, "categories": {"crossing": 0}}, "categories.crossing"),
                     ({"name": "q", "seed": 1, "categories": {"crossing": 1}, "variants": ["x"]}, "variants"),
                     ({"name": "q", "seed": 1, "categories": {"crossing": 1}, "real_time_factor": 0}, "real_time_factor"),
                     ({"name": "q", "seed": 1, "categories": {"crossing": 1}, "extra": 1}, "extra"),
                     ({"seed": 1, "categories": {"crossing": 1}}, "name")):
        with pytest.raises(ParameterError, match=key):
            suite_from_mapping(bad, KNOWN, "bad.yaml")


def test_committed_suites_are_valid_and_large_enough():
    from social_sim.core.scenario_generator import CATEGORIES
    suites = {p.stem: load_suite(p, CATEGORIES) for p in (ROOT / "social_eval" / "suites").glob("*.yaml")}
    assert {"smoke", "quick", "full", "dev"} <= set(suites)
    full, quick, dev = suites["full"], suites["quick"], suites["dev"]
    assert full.episodes >= 300 and set(full.categories) == set(CATEGORIES)
    assert all(n * len(full.variants) >= 30 for n in full.categories.values())
    assert quick.episodes >= 60
    assert suites["smoke"].episodes <= 6
    # the tuning suite never shares a generation seed with the suites that are reported
    assert dev.seed not in {full.seed, quick.seed, suites["smoke"].seed}


# --- the report -----------------------------------------------------------------------------------------
def _metrics(scenario, social, outcome="success", ttg=20.0, intrusion=0.0, flips=1, jerk=2.0, robot_collisions=0):
    m = compute_metrics(straight_pass(1.0, scenario=scenario, social=social), SPACE, EvalParams())
    return dataclasses.replace(m, outcome=outcome, time_to_goal=ttg if outcome == "success" else float("nan"),
                               intrusion_time=intrusion, omega_sign_flips=flips, angular_jerk_rms=jerk,
                               robot_collisions=robot_collisions, collisions=robot_collisions)


def _suite_metrics():
    ms, cats = [], {}
    for k in range(10):
        for category in ("crossing", "doorway"):
            name = f"{category}_{k}"
            cats[name] = category
            ms.append(_metrics(name, True, ttg=22.0, intrusion=0.5, jerk=2.4))
            ms.append(_metrics(name, False, ttg=20.0, intrusion=3.0,
                               outcome="collision" if (k == 0 and category == "doorway") else "success"))
    ms[0] = dataclasses.replace(ms[0], outcome="timeout", time_to_goal=float("nan"))
    return ms, cats


def test_category_rows_rates_ratios_and_targets():
    ms, cats = _suite_metrics()
    rows = category_rows(ms, cats)
    get = {(r.category, r.social): r for r in rows}
    assert [r.category for r in rows].count(OVERALL) == 2
    crossing = get[("crossing", True)]
    assert crossing.episodes == 10 and crossing.successes == 9
    assert crossing.success_ci_low < 0.9 < crossing.success_ci_high
    assert crossing.time_to_goal_ratio == pytest.approx(1.1)
    assert get[("doorway", False)].contact_episodes == 0 and get[("doorway", False)].successes == 9
    checks = {c.target: c for c in check_targets(rows)}
    assert checks["success overall"].passed is True  # 19/20 = 95 %
    assert checks["success crossing"].passed is True
    assert checks["time to goal / ablation's (medians)"].passed is True
    assert checks["intrusion time / ablation's (means)"].passed is True  # 0.5 / 3
    assert checks["angular jerk / ablation's (medians)"].passed is True  # 1.2x


def test_targets_fail_when_they_should():
    ms, cats = _suite_metrics()
    ms = [dataclasses.replace(m, outcome="collision", robot_collisions=1, time_to_goal=float("nan"))
          if (m.social and m.scenario.startswith("doorway")) else m for m in ms]
    checks = {c.target: c for c in check_targets(category_rows(ms, cats))}
    assert checks["success overall"].passed is False
    assert checks["success doorway"].passed is False
    assert checks["robot-caused collisions (% of episodes)"].passed is False


def test_worst_episodes_put_failures_first():
    ms, _ = _suite_metrics()
    ms[2] = dataclasses.replace(ms[2], intrusion_time=9.0)
    worst = worst_episodes(ms, 2)
    assert worst[0].outcome == "timeout" and worst[1].intrusion_time == 9.0
    assert all(m.social for m in worst)


def test_write_suite_report_files(tmp_path):
    ms, cats = _suite_metrics()
    text, checks = write_suite_report(tmp_path, ms, cats, {"command": "x"})
    assert "| crossing | on | 10 |" in text and "success overall" in text
    doc = json.loads((tmp_path / "suite.json").read_text())
    assert len(doc["episodes"]) == 40 and doc["episodes"][0]["category"] == "crossing"
    assert (tmp_path / "suite_categories.png").stat().st_size > 10_000
