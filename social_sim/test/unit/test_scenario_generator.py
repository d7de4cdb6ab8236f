"""Scenario generator: every category yields valid, loadable, deterministic worlds inside its documented
ranges (checked on the generated geometry); invalid worlds are rejected with a reason; timing works."""
from __future__ import annotations

import copy
import functools
import json
import math
from pathlib import Path
from typing import List

import numpy as np
import pytest
import yaml

from social_sim.core import scenario_generator as sg
from social_sim.core.scenario import Scenario, load_scenario, scenario_from_mapping
from social_sim.core.scenario_generator import (CATEGORIES, NOMINAL_ROBOT_SPEED, GeneratedScenario, generate_scenario,
                                               generate_suite)
from social_sim.core.scenario_validation import validate_world
from social_sim.core.simulation import Simulation

SEEDS = range(20)
TOL = 2e-3          # m / s: coordinates are rounded to 1 mm


@functools.lru_cache(maxsize=None)
def generated(category: str, seed: int) -> GeneratedScenario:
    return generate_scenario(category, seed)


def worlds(category: str) -> List[GeneratedScenario]:
    return [generated(category, s) for s in SEEDS]


def parsed(g: GeneratedScenario) -> Scenario:
    return scenario_from_mapping(g.scenario)


def within(value: float, lo: float, hi: float, tol: float = TOL) -> bool:
    return lo - tol <= value <= hi + tol


def outline(g: GeneratedScenario) -> np.ndarray:
    """Corner points of the outer hall / corridor polygon (the first wall item)."""
    return np.array(g.scenario["world"]["walls"][0]["polygon"], dtype=float)


def extent(g: GeneratedScenario) -> tuple:
    pts = outline(g)
    return float(np.ptp(pts[:, 0])), float(np.ptp(pts[:, 1]))


def robot(g: GeneratedScenario) -> tuple:
    r = g.scenario["robot"]
    return np.array(r["start"][:2], float), np.array(r["goal"][:2], float)


def people(g: GeneratedScenario) -> list:
    return g.scenario["pedestrians"]


def points(person: dict) -> List[np.ndarray]:
    """Waypoint positions of a person."""
    return [np.array(w["point"] if isinstance(w, dict) else w, float) for w in person.get("waypoints", [])]


def walkers(g: GeneratedScenario) -> list:
    return [p for p in people(g) if p.get("waypoints")]


# --- every category ---------------------------------------------------------------------------------
def test_categories_are_the_nine_names_in_order():
    assert CATEGORIES == ("standing_person", "standing_group", "crossing", "head_on", "overtaking", "overtaken",
                          "doorway", "crowd_hall", "blocked_goal")


@pytest.mark.parametrize("category", CATEGORIES)
def test_every_seed_generates_a_valid_world_that_loads(category, tmp_path):
    for g in worlds(category):
        assert g.category == category and g.name == f"{category}_{g.seed}" and g.scenario["seed"] == g.seed
        assert validate_world(g.scenario) is None
        json.dumps(g.parameters)                                   # JSON-serialisable
        path = sg.write_scenario(g, tmp_path)
        assert path == tmp_path / f"{g.name}.yaml"
        text = path.read_text()
        assert text.startswith("#") and f"--world-seed {g.seed}" in text and category in text.splitlines()[0]
        assert yaml.safe_load(text) == g.scenario                  # the header is only comments
        sc = load_scenario(path)
        assert sc.name == g.name and sc.seed == g.seed and len(sc.pedestrians) == len(people(g))
        assert sc.robot.footprint_radius == 0.2 and sc.robot.max_linear_speed == 0.6   # default robot
        sx, sy = extent(g)
        assert sx <= 26.0 and sy <= 16.0
        start, goal = robot(g)
        expected = max(40.0, np.hypot(*(goal - start)) / 0.25 + 20.0)
        if category == "blocked_goal":
            expected += g.parameters["block_duration"]
        assert g.scenario["time_limit"] == pytest.approx(expected, abs=0.06)
        for w in walkers(g):
            assert w["behaviour"] == "social_force" and isinstance(w["react_to_robot"], bool)


@pytest.mark.parametrize("category", CATEGORIES)
def test_generation_is_deterministic_and_seeds_differ(category):
    a, b = generate_scenario(category, 11), generate_scenario(category, 11)
    assert a == b and a.scenario is not b.scenario
    bodies = set()
    for g in worlds(category):
        body = copy.deepcopy(g.scenario)
        for key in ("name", "seed"):
            body.pop(key)
        body["world"].pop("name")
        bodies.add(yaml.safe_dump(body))
    assert len(bodies) == len(SEEDS)


def test_a_world_does_not_depend_on_what_was_generated_before():
    forward = generate_suite(["crossing", "crowd_hall", "doorway"], 2, 4)
    backward = generate_suite(["doorway", "crowd_hall", "crossing"], 2, 4)
    assert {g.name: g for g in forward} == {g.name: g for g in backward}
    assert generate_scenario("crowd_hall", 4001) == next(g for g in forward if g.name == "crowd_hall_4001")


def test_suite_seeds_are_seed_times_1000_plus_index():
    suite = generate_suite(["head_on", "overtaking"], 3, 2)
    assert [g.name for g in suite] == ["head_on_2000", "head_on_2001", "head_on_2002",
                                       "overtaking_2000", "overtaking_2001", "overtaking_2002"]
    assert all(g.seed == int(g.name.rsplit("_", 1)[1]) for g in suite)


def test_at_least_a_fifth_of_all_walkers_ignore_the_robot():
    suite = generate_suite(CATEGORIES, 20, 0)
    assert all(g == generated(g.category, g.seed) for g in suite[::17])
    flags = [w["react_to_robot"] for g in suite for w in walkers(g)]
    assert len(flags) > 200
    assert sum(not f for f in flags) / len(flags) >= 0.2
    counted = sum(g.parameters["inattentive_walkers"] for g in suite)
    assert counted == sum(not f for f in flags)


# --- per-category ranges, measured on the geometry ----------------------------------------------------
def test_standing_person_ranges():
    kinds = set()
    for g in worlds("standing_person"):
        (p,) = people(g)
        assert not p.get("waypoints") and within(p["heading"], -math.pi, math.pi)
        start, goal = robot(g)
        offset = abs(p["start"][1] - start[1])
        assert within(offset, 0.4, 1.5)
        assert within((p["start"][0] - start[0]) / (goal[0] - start[0]), 0.2, 0.8)
        width = extent(g)[1]
        kinds.add(g.parameters["kind"])
        if g.parameters["kind"] == "corridor":
            assert within(width, 2.4, 4.0) and offset <= width / 2 - 0.35 + TOL
    assert kinds == {"corridor", "hall"}


def test_standing_group_ranges():
    kinds = set()
    for g in worlds("standing_group"):
        group = people(g)
        assert 2 <= len(group) <= 5 and not any(p.get("waypoints") for p in group)
        pos = np.array([p["start"] for p in group], float)
        centre = pos.mean(axis=0)                     # equally spaced on the circle
        radii = np.hypot(*(pos - centre).T)
        assert np.ptp(radii) < 2 * TOL and within(radii.mean(), 0.4, 0.8)
        for p, q in zip(group, pos):                  # everyone faces the centre
            facing = math.atan2(centre[1] - q[1], centre[0] - q[0])
            assert abs(math.remainder(p["heading"] - facing, 2 * math.pi)) < 0.01
        start, _ = robot(g)
        kinds.add(g.parameters["kind"])
        if g.parameters["kind"] == "beside":
            assert within(abs(centre[1] - start[1]), 1.0, 2.5)
        else:
            pts = outline(g)
            y_lo, y_hi = pts[:, 1].min(), pts[:, 1].max()
            assert within(y_hi - y_lo, 3.0, 4.0)
            gaps = sorted([pos[:, 1].min() - 0.25 - y_lo, y_hi - pos[:, 1].max() - 0.25])
            assert within(gaps[1], 1.0, 1.8)          # free gap between bodies and the other wall
            assert 0.05 <= gaps[0] < 2 * 0.22         # the robot cannot pass behind the group
    assert kinds == {"beside", "corridor_block"}


def crossing_geometry(g: GeneratedScenario) -> dict:
    (w,) = walkers(g)
    start, goal = robot(g)
    p0, (p1,) = np.array(w["start"], float), points(w)
    d = (p1 - p0) / np.hypot(*(p1 - p0))
    t = (start[1] - p0[1]) / d[1]                    # route line: y = start y
    crossing = p0 + t * d
    return {"walker": w, "p0": p0, "p1": p1, "crossing": crossing, "start": start, "goal": goal,
            "angle": math.degrees(math.acos(float(np.clip(d @ (goal - start) / np.hypot(*(goal - start)), -1, 1)))),
            "before": float(np.hypot(*(crossing - p0))), "after": float(np.hypot(*(p1 - crossing)))}


def test_crossing_ranges_and_meeting_time():
    for g in worlds("crossing"):
        c = crossing_geometry(g)
        assert len(g.scenario["world"]["walls"]) == 1            # open hall
        assert within(c["angle"], 30.0, 150.0, 0.05)
        assert within(c["before"], 4.0, 7.0) and within(c["after"], 4.0, 7.0)
        assert c["start"][0] < c["crossing"][0] < c["goal"][0]
        speed, start_time = c["walker"]["speed"], c["walker"]["start_time"]
        assert within(speed, 0.5, 1.6) and start_time >= 0.0
        robot_arrival = np.hypot(*(c["crossing"] - c["start"])) / 0.45
        person_arrival = start_time + sg.WALKER_START_LAG + c["before"] / speed
        assert abs(person_arrival - robot_arrival) <= 1.5 + 0.01
        assert g.parameters["crossing_angle_deg"] == pytest.approx(c["angle"], abs=0.05)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_crossing_walker_reaches_the_route_when_predicted(seed):
    g, c = generated("crossing", seed), crossing_geometry(generated("crossing", seed))
    sim = Simulation(parsed(g))
    predicted = c["walker"]["start_time"] + sg.WALKER_START_LAG + c["before"] / c["walker"]["speed"]
    side = np.sign(c["p0"][1] - c["start"][1])
    crossed = None
    for out in sim.run(predicted + 3.0):                   # robot stays at its start
        if side * (sim.people().positions[0, 1] - c["start"][1]) <= 0.0:
            crossed = out.time
            break
    assert crossed is not None and abs(crossed - predicted) < 0.3


def test_head_on_ranges():
    for g in worlds("head_on"):
        pts = outline(g)
        width, length = np.ptp(pts[:, 1]), np.ptp(pts[:, 0])
        centre = pts[:, 1].mean()
        assert within(width, 1.8, 4.0) and within(length, 14.0, 20.0)
        start, goal = robot(g)
        assert within(abs(start[1] - centre), 0.0, 0.2) and goal[1] == start[1]
        (w,) = walkers(g)
        (end,) = points(w)
        assert within(w["speed"], 0.5, 1.6) and within(abs(w["start"][1] - centre), 0.0, 0.3)
        assert w["start"][0] > goal[0] and end[0] < start[0] + 0.5    # from the far end towards the robot


@pytest.mark.parametrize("category,speeds,gap", [("overtaking", (0.2, 0.45), (2.0, 4.0)),
                                                 ("overtaken", (1.0, 1.6), (2.0, 5.0))])
def test_same_way_walker_ranges(category, speeds, gap):
    for g in worlds(category):
        assert within(extent(g)[1], 2.4, 4.0)
        assert g.scenario["pedestrian_params"]["speed_variation"] == 0.0
        start, goal = robot(g)
        (w,) = walkers(g)
        (end,) = points(w)
        assert within(w["speed"], *speeds) and end[0] > w["start"][0]           # same way as the robot
        ahead = w["start"][0] - start[0]
        assert within(ahead if category == "overtaking" else -ahead, *gap)


def door_gap(g: GeneratedScenario) -> tuple:
    segs = [np.array(w["segment"], float) for w in g.scenario["world"]["walls"] if "segment" in w]
    assert len(segs) == 2 and all(np.allclose(s[:, 0], 0.0) for s in segs)
    (lo_seg, hi_seg) = sorted(segs, key=lambda s: s[:, 1].min())
    return float(lo_seg[:, 1].max()), float(hi_seg[:, 1].min())


def test_doorway_ranges_and_door_timing():
    counts = set()
    for g in worlds("doorway"):
        lo, hi = door_gap(g)
        assert within(hi - lo, 0.8, 1.2)
        door = np.array([0.0, (lo + hi) / 2])
        start, goal = robot(g)
        assert start[0] < 0.0 < goal[0]
        counts.add(len(people(g)))
        assert len(people(g)) <= 2
        robot_time = np.hypot(*(door - start)) / 0.45
        for p in people(g):
            if not p.get("waypoints"):
                assert within(abs(p["start"][1] - door[1]), 0.8, 2.0) and abs(p["start"][0]) <= 1.2 + TOL
                continue
            path = [np.array(p["start"], float)] + points(p)
            through = [(a, b) for a, b in zip(path[:-1], path[1:]) if a[0] * b[0] < 0]
            assert len(through) == 1
            a, b = through[0]
            y = a[1] + (b[1] - a[1]) * (0 - a[0]) / (b[0] - a[0])
            assert lo + 0.25 <= y <= hi - 0.25                      # walks through the door, not the wall
            to_door = sum(np.hypot(*(q - r)) for q, r in zip(path[:-1], path[1:])
                          if q[0] * a[0] > 0 and r[0] * a[0] > 0)
            arrival = p["start_time"] + sg.WALKER_START_LAG + (to_door + abs(a[0])) / p["speed"]
            assert abs(arrival - robot_time) <= 5.0 + 0.01 and p["start_time"] >= 0.0
    assert counts == {0, 1, 2}


def test_crowd_hall_ranges():
    for g in worlds("crowd_hall"):
        lx, ly = extent(g)
        assert within(lx, 12.0, 22.0) and within(ly, 8.0, 14.0)
        pillars = [np.array(w["polygon"], float) for w in g.scenario["world"]["walls"][1:]]
        assert 1 <= len(pillars) <= 4
        for poly, info in zip(pillars, g.parameters["pillars"]):
            centre = poly.mean(axis=0)
            if len(poly) == 4:                                       # square: side length
                size = float(np.hypot(*(poly[1] - poly[0])))
            else:                                                    # round: diameter
                size = 2 * float(np.hypot(*(poly - centre).T).max())
            assert within(size, 0.3, 0.8, 0.005) and info["size"] == pytest.approx(size, abs=0.005)
        everyone = people(g)
        standers = [p for p in everyone if not p.get("waypoints")]
        assert 5 <= len(everyone) <= 20 and 0.1 <= len(standers) / len(everyone) <= 0.25
        for w in walkers(g):
            assert w["loop"] and 2 <= len(w["waypoints"]) <= 4
            for wp in w["waypoints"]:
                if isinstance(wp, dict):
                    assert within(wp["wait"], 1.0, 5.0)
        start, goal = robot(g)
        assert goal[0] - start[0] >= lx - 3.0 - TOL                  # the robot crosses the hall
    assert any(isinstance(wp, dict) for g in worlds("crowd_hall") for w in walkers(g) for wp in w["waypoints"])


def test_crowd_hall_walkers_first_leg_keeps_away_from_the_robots_start():
    # 1008 (the tuning crowd set) drew a walker whose first leg passed 0.37 m from the start: it walked
    # into the robot 1.8 s after the goal, before the robot had moved.
    from social_sim.core.geometry import point_segment_distances
    for g in worlds("crowd_hall") + [generated("crowd_hall", 1008)]:
        start = np.array(robot(g)[0][:2], float).reshape(1, 2)
        for w in walkers(g):
            first = w["waypoints"][0]
            first = np.array(first["point"] if isinstance(first, dict) else first, float).reshape(1, 2)
            d = point_segment_distances(start, np.array(w["start"], float).reshape(1, 2), first)[0, 0]
            assert d >= 1.0 - TOL, (g.name, w["id"], d)


def test_blocked_goal_ranges():
    kinds = set()
    for g in worlds("blocked_goal"):
        start, goal = robot(g)
        (w,) = walkers(g)
        first, last = w["waypoints"][0], points(w)[-1]
        assert np.hypot(*(np.array(w["start"]) - goal)) <= 0.3 + TOL and w["start_time"] == 0.0
        assert first["point"] == w["start"] and within(first["wait"], 5.0, 20.0)
        assert within(np.hypot(*(last - goal)), 3.0, 5.0)
        kinds.add(g.parameters["kind"])
        if g.parameters["kind"] == "corridor":
            assert within(extent(g)[1], 2.4, 4.0)
    assert kinds == {"corridor", "hall"}


def test_blocked_goal_person_waits_on_the_goal_then_leaves():
    g = generated("blocked_goal", 0)
    (w,) = walkers(g)
    _, goal = robot(g)
    wait, away = w["waypoints"][0]["wait"], points(w)[-1]
    sim = Simulation(parsed(g))
    for _ in sim.run(wait - 0.5):                                    # the robot stays at its start
        assert np.hypot(*(sim.people().positions[0] - goal)) < 0.35
    list(sim.run(1.0 + np.hypot(*(away - goal)) / w["speed"] + 3.0))
    pos = sim.people().positions[0]
    assert np.hypot(*(pos - away)) < 0.5 and np.hypot(*(pos - goal)) > 2.5


@pytest.mark.parametrize("category", CATEGORIES)
def test_one_world_per_category_simulates_two_seconds(category, tmp_path):
    path = sg.write_scenario(generated(category, 3), tmp_path)
    sim = Simulation(load_scenario(path))
    outs = list(sim.run(2.0, controller=lambda s: (0.3, 0.0)))
    assert len(outs) == 40 and sim.time == pytest.approx(2.0)
    assert np.all(np.isfinite(sim.people().positions))


# --- rejection -----------------------------------------------------------------------------------------
def test_invalid_worlds_are_rejected_with_a_reason():
    g = generated("standing_person", 1)
    base = g.scenario
    top = outline(g)[:, 1].max()

    def variant(change):
        s = copy.deepcopy(base)
        change(s)
        return validate_world(s)

    in_wall = variant(lambda s: s["robot"].__setitem__("goal", [5.0, float(top), 0.0]))
    assert in_wall and "goal" in in_wall and "wall" in in_wall
    near_wall = variant(lambda s: s["robot"].__setitem__("goal", [5.0, float(top) - 0.2, 0.0]))
    assert near_wall and "0.20 m from a wall" in near_wall
    enclosed = variant(lambda s: s["world"]["walls"].append(
        {"rectangle": {"center": s["robot"]["goal"][:2], "size": [1.2, 1.2]}}))
    assert enclosed and "not reachable" in enclosed
    outside = variant(lambda s: s["robot"].__setitem__("goal", [60.0, 0.0, 0.0]))
    assert outside and "outside the world" in outside
    person = base["pedestrians"][0]["start"]
    on_person = variant(lambda s: s["robot"].__setitem__("goal", [person[0] + 0.3, person[1], 0.0]))
    assert on_person and "standing person 1" in on_person
    in_clutter = variant(lambda s: s["world"].setdefault("clutter", []).append(
        {"bin": {"center": s["robot"]["goal"][:2], "radius": 0.2}}))
    assert in_clutter and "clutter" in in_clutter
    blocked = variant(lambda s: s["world"]["walls"].append({"segment": [[3.0, -6.0], [3.0, 6.0]]}))
    assert blocked and "not reachable" in blocked
    no_goal = variant(lambda s: s["robot"].pop("goal"))
    assert no_goal == "the robot has no goal"
    schema = variant(lambda s: s.__setitem__("bogus", 1))
    assert schema and "bogus" in schema


def test_a_wall_of_standing_people_makes_the_goal_unreachable():
    g = generated("head_on", 2)
    s = copy.deepcopy(g.scenario)
    pts = outline(g)
    ys = np.arange(pts[:, 1].min() + 0.3, pts[:, 1].max() - 0.29, 0.4)
    s["pedestrians"] = [{"id": 10 + i, "start": [8.0, float(y)], "behaviour": "scripted"} for i, y in enumerate(ys)]
    assert "not reachable" in validate_world(s)


def test_rejected_attempts_are_retried_and_recorded(monkeypatch):
    real = sg._BUILDERS["head_on"]
    calls = []

    def flaky(rng):
        calls.append(1)
        draft = real(rng)
        if len(calls) == 1:
            draft.goal = (draft.goal[0] + 50.0, draft.goal[1], draft.goal[2])      # outside the world
        if len(calls) == 2:
            raise sg._Reject("cannot place something")
        return draft

    monkeypatch.setitem(sg._BUILDERS, "head_on", flaky)
    g = generate_scenario("head_on", 7)
    assert len(g.rejections) == 2 and g.parameters["attempt"] == 2
    assert g.rejections[0].startswith("attempt 0: robot goal") and "outside the world" in g.rejections[0]
    assert g.rejections[1] == "attempt 1: cannot place something"
    assert validate_world(g.scenario) is None


def test_all_attempts_failing_raises_with_every_reason(monkeypatch):
    monkeypatch.setitem(sg._BUILDERS, "doorway", lambda rng: (_ for _ in ()).throw(sg._Reject("no room")))
    with pytest.raises(ValueError) as info:
        generate_scenario("doorway", 3)
    assert str(info.value).count("no room") == sg.MAX_ATTEMPTS


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="unknown scenario category"):
        generate_scenario("dancing", 1)
    with pytest.raises(ValueError, match="seed"):
        generate_scenario("crossing", -1)
    with pytest.raises(ValueError, match="unknown"):
        generate_suite(["crossing", "nope"], 1, 0)


def test_command_line_tool_writes_worlds_and_a_table(tmp_path, capsys):
    import importlib.machinery
    import importlib.util
    script = Path(__file__).resolve().parents[2] / "scripts" / "generate_scenarios"
    loader = importlib.machinery.SourceFileLoader("generate_scenarios_cli", str(script))
    spec = importlib.util.spec_from_loader(loader.name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    assert module.main(["--categories", "crossing", "head_on", "--count", "2", "--seed", "1",
                        "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "crossing_1001" in out and "head_on_1000" in out and "rejections" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["crossing_1000.yaml", "crossing_1001.yaml",
                                                          "head_on_1000.yaml", "head_on_1001.yaml"]
    assert module.main(["--categories", "crossing", "--world-seed", "1001", "--out", str(tmp_path / "one")]) == 0
    assert (tmp_path / "one" / "crossing_1001.yaml").read_text() == (tmp_path / "crossing_1001.yaml").read_text()
    with pytest.raises(SystemExit):
        module.parse_args(["--help"])
    assert "corridor_block" in capsys.readouterr().out


def test_overtaken_walker_catches_up_on_the_way_not_at_the_start():
    for seed in range(20):
        g = generate_scenario("overtaken", seed)
        person = g.scenario["pedestrians"][0]
        length, gap, speed = g.parameters["route_length"], g.parameters["person_distance"], person["speed"]
        start_time = person["start_time"]
        # where the walker reaches the robot driving at the nominal speed
        catch = (gap + speed * start_time) / (speed - NOMINAL_ROBOT_SPEED) * NOMINAL_ROBOT_SPEED
        assert 0.3 * length - 0.05 <= catch <= 0.6 * length + 0.05 or start_time == 0.0, (seed, catch, length)
        assert catch >= 0.25 * length or start_time == 0.0
