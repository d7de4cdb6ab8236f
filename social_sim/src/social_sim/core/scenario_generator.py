"""Seeded generator of scenario worlds in nine social-navigation categories (ROS-free).

Every generated world is a mapping in the scenario YAML schema of :mod:`social_sim.core.scenario`
(``yaml.safe_dump`` it, or use :func:`write_scenario`, and :func:`~social_sim.core.scenario.load_scenario`
reads it back). The robot is the default :class:`~social_sim.core.robot.RobotParams` robot (0.2 m
footprint radius, 0.6 m/s); its route runs along +x from ``robot.start`` to ``robot.goal``. Walls are
``polygon``/``segment`` items, pillars small wall polygons (they are in the static map), optional bins
are clutter. All sampled ranges are listed in social_sim/README.md, section "Scenario generator".

Determinism: attempt ``a`` of ``(category, seed)`` draws everything from
``numpy.random.default_rng(SeedSequence([seed, CATEGORIES.index(category), a]))``; a draw that fails
:func:`~social_sim.core.scenario_validation.validate_world` (or cannot be sampled) is rejected with a
reason and attempt ``a + 1`` is tried, up to :data:`MAX_ATTEMPTS`. The result depends on
``(category, seed)`` only, never on what was generated before.

Use::

    from social_sim.core.scenario_generator import generate_scenario, generate_suite, write_scenario
    g = generate_scenario("crossing", 7)           # g.scenario: the YAML mapping, g.parameters, g.rejections
    for g in generate_suite(["head_on", "doorway"], count_per_category=5, seed=1):
        write_scenario(g, Path("/tmp/worlds"))     # /tmp/worlds/head_on_1000.yaml, ...
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Sequence, Tuple

import numpy as np
import yaml

from .geometry import point_segment_distances
from .pedestrians import PedestrianParams
from .scenario_validation import validate_world

#: The generator's categories, in this order (the order fixes the category index of the seed sequence).
CATEGORIES: Tuple[str, ...] = ("standing_person", "standing_group", "crossing", "head_on", "overtaking",
                               "overtaken", "doorway", "crowd_hall", "blocked_goal")
#: One line per category: what it is and the main sampled ranges (full list in the README section).
CATEGORY_SUMMARIES: Dict[str, str] = {
    "standing_person": "corridor 2.4-4 m wide or hall 5-10 m wide, route 10-16 m; one standing person 0.4-1.5 m "
                       "beside the path in the middle 60 % of the route, random heading",
    "standing_group": "2-5 people facing the centre of a 0.4-0.8 m circle; 'beside': hall, centre 1.0-2.5 m from "
                      "the path; 'corridor_block': 3-4 m corridor, group against a wall, 1.0-1.8 m gap",
    "crossing": "hall; a walker (0.5-1.6 m/s) crosses the route at 30-150 deg, arriving within +-1.5 s of the "
                "robot (nominal 0.45 m/s); starts 4-7 m before and walks 4-7 m past the crossing point",
    "head_on": "corridor 1.8-4 m x 14-20 m; a walker (0.5-1.6 m/s, +-0.3 m off centre) comes from the far end; "
               "robot +-0.2 m off centre",
    "overtaking": "corridor 2.4-4 m wide, route 12-18 m; a slow walker (0.2-0.45 m/s) 2-4 m ahead, same way",
    "overtaken": "corridor 2.4-4 m wide, route 10-16 m; a walker (1.0-1.6 m/s) starts 2-5 m behind, same way, "
                 "timed to catch up after 30-60 % of the route",
    "doorway": "two rooms (4-7 m deep, 5-9 m wide), door 0.8-1.2 m; 0-2 people: standing 0.8-2 m beside the "
               "door or walking through it within +-5 s of the robot",
    "crowd_hall": "hall 12-22 m x 8-14 m, 1-4 pillars 0.3-0.8 m; 5-20 people, 10-25 % standing, the others "
                  "loop over 2-4 waypoints (waits 1-5 s) at 0.6-1.5 m/s; the robot crosses the hall",
    "blocked_goal": "hall or 2.4-4 m corridor, route 8-14 m; a person stands within 0.3 m of the goal for "
                    "5-20 s, then walks 3-5 m away (0.6-1.4 m/s) and stays there",
}
#: Attempts per (category, seed) before :func:`generate_scenario` gives up.
MAX_ATTEMPTS = 20
#: Probability that a walker ignores the robot (``react_to_robot: false``).
INATTENTIVE_PROBABILITY = 0.25
#: m/s, nominal robot speed used to time crossings and door passages.
NOMINAL_ROBOT_SPEED = 0.45
#: s, a social-force walker starting from rest lags its nominal schedule by the relaxation time tau
#: (v(t) = v0 (1 - exp(-t / tau))): timed walkers start this much earlier.
WALKER_START_LAG = PedestrianParams().relaxation_time
#: m, body radius of people used for placement (the social force's default ``person_radius``).
BODY_RADIUS = 0.25
#: m, largest world extent accepted (x, y): keeps the simulator and the costmaps cheap.
MAX_WORLD_SIZE = (26.0, 16.0)
#: Item k of category c in :func:`generate_suite` gets seed ``suite_seed * SUITE_SEED_STRIDE + k``.
SUITE_SEED_STRIDE = 1000


def time_limit_for(distance: float) -> float:
    """Scenario time limit (s) for a straight-line start -> goal ``distance`` (m): max(40, d / 0.25 + 20)."""
    return max(40.0, distance / 0.25 + 20.0)


@dataclass(frozen=True)
class GeneratedScenario:
    """One generated world.

    Attributes
    ----------
    category : str
        One of :data:`CATEGORIES`.
    seed : int
        Generation seed (also the scenario's ``seed``).
    scenario : dict
        The scenario YAML mapping.
    parameters : dict
        The sampled parameters (JSON-serialisable), units as in the README section.
    rejections : tuple of str
        Reasons of the attempts rejected before this one ("attempt <a>: <reason>").
    """

    category: str
    seed: int
    scenario: dict
    parameters: dict
    rejections: Tuple[str, ...] = ()

    @property
    def name(self) -> str:
        """Scenario name ``<category>_<seed>`` (also the file stem of :func:`write_scenario`)."""
        return str(self.scenario["name"])


class _Reject(Exception):
    """A draw that cannot be completed; the message is the rejection reason."""


@dataclass
class _Draft:
    """A world under construction (all numbers plain Python floats, m / s / rad)."""

    walls: List[dict]
    start: Tuple[float, float, float]
    goal: Tuple[float, float, float]
    description: str
    parameters: Dict[str, Any]
    people: List[dict] = field(default_factory=list)
    clutter: List[dict] = field(default_factory=list)
    extra_time: float = 0.0


# --- small helpers ---------------------------------------------------------------------------------
def _r(x: float) -> float:
    """Round to 1 mm / 1 ms (keeps the YAML short)."""
    return round(float(x), 3)


def _u(rng: np.random.Generator, lo: float, hi: float) -> float:
    """Uniform draw in [lo, hi], rounded to 3 decimals."""
    return _r(rng.uniform(lo, hi)) if hi > lo else _r(lo)


def _side(rng: np.random.Generator) -> int:
    """+1 or -1 with equal probability."""
    return 1 if rng.random() < 0.5 else -1


def _pt(p: Sequence[float]) -> List[float]:
    return [_r(p[0]), _r(p[1])]


def _box_polygon(x0: float, y0: float, x1: float, y1: float) -> dict:
    """Closed axis-aligned outline (a hall or a corridor) as a wall polygon item."""
    return {"polygon": [_pt((x0, y0)), _pt((x1, y0)), _pt((x1, y1)), _pt((x0, y1))]}


def _heading(a: Sequence[float], b: Sequence[float]) -> float:
    return _r(math.atan2(b[1] - a[1], b[0] - a[0]))


def _stander(pid: int, position: Sequence[float], heading: float, behaviour: str = "scripted") -> dict:
    """A person without waypoints (``scripted``: never moves; ``social_force``: steps aside when pushed)."""
    return {"id": pid, "start": _pt(position), "heading": _r(heading), "behaviour": behaviour}


def _walker(rng: np.random.Generator, pid: int, start: Sequence[float], waypoints: Sequence[Any],
            speed: float, loop: bool = False, start_time: float = 0.0) -> dict:
    """A social-force walker; ``react_to_robot`` is False with probability INATTENTIVE_PROBABILITY."""
    react = bool(rng.random() >= INATTENTIVE_PROBABILITY)
    wps = [w if isinstance(w, dict) else _pt(w) for w in waypoints]
    first = wps[0]["point"] if isinstance(wps[0], dict) else wps[0]
    heading = _heading(start, first) if np.hypot(first[0] - start[0], first[1] - start[1]) > 1e-6 else 0.0
    return {"id": pid, "start": _pt(start), "heading": heading, "behaviour": "social_force",
            "speed": _r(speed), "waypoints": wps, "loop": bool(loop), "start_time": _r(max(0.0, start_time)),
            "react_to_robot": react}


def _path_of(person: dict) -> np.ndarray:
    """Polyline (K, 2) a person occupies: start, waypoints and the loop's closing leg, m."""
    pts = [person["start"]] + [w["point"] if isinstance(w, dict) else w for w in person.get("waypoints", [])]
    if person.get("loop") and len(pts) > 2:
        pts.append(pts[1])
    return np.asarray(pts, dtype=float)


def _polyline_distance(point: np.ndarray, poly: np.ndarray) -> float:
    """Distance (m) from ``point`` (2,) to the polyline (K, 2) (a single point for K = 1)."""
    if len(poly) == 1:
        return float(np.hypot(*(poly[0] - point)))
    return float(point_segment_distances(point.reshape(1, 2), poly[:-1], poly[1:]).min())


def _sample_point(rng: np.random.Generator, box: Sequence[float], ok: Callable[[np.ndarray], bool],
                  what: str, tries: int = 300) -> np.ndarray:
    """Uniform point in ``box`` (x0, y0, x1, y1) satisfying ``ok``; raises _Reject after ``tries``."""
    for _ in range(tries):
        p = np.array([_u(rng, box[0], box[2]), _u(rng, box[1], box[3])])
        if ok(p):
            return p
    raise _Reject(f"could not place {what} in {tries} tries")


def _add_clutter(rng: np.random.Generator, draft: _Draft, box: Sequence[float]) -> None:
    """0-3 bins (radius 0.15-0.25 m) in the hall ``box``, away from the route, people and walls.

    A bin is >= 1.5 m + radius from the straight route, >= 0.8 m + radius from every person's path,
    >= 0.5 m from the walls and other bins; a bin that cannot be placed is left out (clutter is optional).
    """
    start, goal = np.array(draft.start[:2]), np.array(draft.goal[:2])
    paths = [_path_of(p) for p in draft.people]
    placed: List[Tuple[float, float, float]] = []
    for _ in range(int(rng.integers(0, 4))):
        r = _u(rng, 0.15, 0.25)
        inner = (box[0] + 0.5 + r, box[1] + 0.5 + r, box[2] - 0.5 - r, box[3] - 0.5 - r)

        def ok(p: np.ndarray, r: float = r) -> bool:
            if _polyline_distance(p, np.array([start, goal])) < 1.5 + r:
                return False
            if any(_polyline_distance(p, q) < 0.8 + r for q in paths):
                return False
            return all(np.hypot(p[0] - c[0], p[1] - c[1]) >= r + c[2] + 0.5 for c in placed)

        try:
            p = _sample_point(rng, inner, ok, "a bin", tries=50)
        except _Reject:
            continue
        placed.append((float(p[0]), float(p[1]), r))
    draft.clutter = [{"bin": {"center": _pt(c[:2]), "radius": c[2], "height": 0.8}} for c in placed]
    draft.parameters["clutter_bins"] = [[_r(c[0]), _r(c[1]), c[2]] for c in placed]


def _route(x0: float, y0: float, x1: float, y1: float) -> Tuple[Tuple[float, float, float], Tuple[float, float, float]]:
    """Robot start and goal poses facing each other's direction."""
    yaw = _heading((x0, y0), (x1, y1))
    return (_r(x0), _r(y0), yaw), (_r(x1), _r(y1), yaw)


def _side_word(side: int) -> str:
    return "left" if side > 0 else "right"


# --- categories ------------------------------------------------------------------------------------
def _standing_person(rng: np.random.Generator) -> _Draft:
    kind = "corridor" if rng.random() < 0.5 else "hall"
    length = _u(rng, 10.0, 16.0)
    if kind == "corridor":
        width = _u(rng, 2.4, 4.0)
        box = (-1.5, -width / 2.0, length + 1.5, width / 2.0)
        max_offset = min(1.5, width / 2.0 - 0.35)
    else:
        width = _u(rng, 5.0, 10.0)
        box = (-1.5, -width / 2.0, length + 1.5, width / 2.0)
        max_offset = 1.5
    offset, side = _u(rng, 0.4, max_offset), _side(rng)
    fraction = _u(rng, 0.2, 0.8)
    heading = _u(rng, -math.pi, math.pi)
    person = (fraction * length, side * offset)
    start, goal = _route(0.0, 0.0, length, 0.0)
    params = {"kind": kind, "width": width, "route_length": length, "person_offset": offset, "side": side,
              "route_fraction": fraction, "person_heading": heading}
    d = _Draft([_box_polygon(*box)], start, goal,
               f"{kind} {width:.2f} m wide, route {length:.1f} m; one person stands {offset:.2f} m "
               f"{_side_word(side)} of the path at {100 * fraction:.0f} % of the route", params,
               [_stander(1, person, heading)])
    if kind == "hall":
        _add_clutter(rng, d, box)
    return d


def _circle_people(n: int, radius: float, phase: float, centre: Sequence[float]) -> np.ndarray:
    angles = phase + 2.0 * math.pi * np.arange(n) / n
    return np.asarray(centre, float) + radius * np.column_stack([np.cos(angles), np.sin(angles)])


def _standing_group(rng: np.random.Generator) -> _Draft:
    n = int(rng.integers(2, 6))
    kind = "beside" if rng.random() < 0.5 else "corridor_block"
    r_min = max(0.4, 0.27 / math.sin(math.pi / n))        # neighbours' bodies do not overlap
    length = _u(rng, 10.0, 16.0)
    x_c = _u(rng, 0.35, 0.65) * length
    side = _side(rng)
    params: Dict[str, Any] = {"kind": kind, "people": n, "route_length": length, "side": side}
    if kind == "beside":
        width = _u(rng, 8.0, 11.0)
        radius = _u(rng, r_min, 0.8)
        phase = _u(rng, 0.0, 2.0 * math.pi / n)
        dist = _u(rng, 1.0, 2.5)
        centre = (x_c, side * dist)
        box = (-1.5, -width / 2.0, length + 1.5, width / 2.0)
        params.update(hall_width=width, circle_radius=radius, centre_distance=dist)
        text = (f"hall {width:.2f} m wide; {n} people on a {radius:.2f} m circle {dist:.2f} m "
                f"{_side_word(side)} of the path")
    else:
        width = _u(rng, 3.0, 4.0)
        for _ in range(200):
            phase = _u(rng, 0.0, 2.0 * math.pi / n)
            sines = np.sin(phase + 2.0 * math.pi * np.arange(n) / n)
            k = float(sines.max() - sines.min())
            wall_gap = _u(rng, 0.1, 0.35)                # body to the wall behind the group: too narrow to pass
            lo = max(1.0, width - 2 * BODY_RADIUS - wall_gap - k * 0.8)
            hi = min(1.8, width - 2 * BODY_RADIUS - wall_gap - k * r_min)
            if k > 1e-6 and lo <= hi:
                break
        else:
            raise _Reject("no group geometry leaves a 1.0-1.8 m gap in this corridor")
        gap = _u(rng, lo, hi)
        radius = (width - 2 * BODY_RADIUS - wall_gap - gap) / k
        # side = wall the group stands against; the free gap is towards the other wall.
        if side > 0:
            y_c = -width / 2.0 + gap + BODY_RADIUS - radius * float(sines.min())
        else:
            y_c = width / 2.0 - gap - BODY_RADIUS - radius * float(sines.max())
        centre = (x_c, y_c)
        box = (-1.5, -width / 2.0, length + 1.5, width / 2.0)
        params.update(corridor_width=width, circle_radius=_r(radius), free_gap=gap, wall_gap=wall_gap)
        text = (f"corridor {width:.2f} m wide; {n} people on a {radius:.2f} m circle against the "
                f"{_side_word(side)} wall leave a {gap:.2f} m gap")
    pts = _circle_people(n, radius, phase, centre)
    people = [_stander(i + 1, p, math.atan2(centre[1] - p[1], centre[0] - p[0])) for i, p in enumerate(pts)]
    params.update(circle_phase=phase, centre=_pt(centre))
    start, goal = _route(0.0, 0.0, length, 0.0)
    d = _Draft([_box_polygon(*box)], start, goal, f"{text}, at x = {x_c:.1f} m of a {length:.1f} m route",
               params, people)
    if kind == "beside":
        _add_clutter(rng, d, box)
    return d


def _crossing(rng: np.random.Generator) -> _Draft:
    length = _u(rng, 10.0, 16.0)
    x_c = _u(rng, max(4.5, 0.3 * length), 0.7 * length)
    angle = _u(rng, 30.0, 150.0)
    side = _side(rng)                                   # +1: walks towards +y (comes from the right)
    speed = _u(rng, 0.5, 1.6)
    offset = _u(rng, -1.5, 1.5)
    robot_time = x_c / NOMINAL_ROBOT_SPEED
    meet_time = robot_time + offset
    before = _u(rng, 4.0, min(7.0, speed * (meet_time - WALKER_START_LAG)))
    after = _u(rng, 4.0, 7.0)
    direction = np.array([math.cos(math.radians(angle)), side * math.sin(math.radians(angle))])
    crossing = np.array([x_c, 0.0])
    p0, p1 = crossing - before * direction, crossing + after * direction
    start_time = meet_time - WALKER_START_LAG - before / speed
    # The walker waits at p0 until start_time: 1.5 m from the walls the wall force (10 exp(-6.25) m/s^2)
    # barely moves it; it stops at p1, 0.75 m from a wall.
    m0, m1 = 1.5, 0.75
    box = (min(-1.5, p0[0] - m0, p1[0] - m1), min(-3.0, p0[1] - m0, p1[1] - m1),
           max(length + 1.5, p0[0] + m0, p1[0] + m1), max(3.0, p0[1] + m0, p1[1] + m1))
    box = tuple(_r(v) for v in box)
    start, goal = _route(0.0, 0.0, length, 0.0)
    params = {"route_length": length, "crossing_x": x_c, "crossing_angle_deg": angle, "side": side,
              "speed": speed, "meeting_offset": offset, "robot_arrival": _r(robot_time),
              "start_distance": before, "end_distance": after, "start_time": _r(start_time),
              "hall": [box[2] - box[0], box[3] - box[1]]}
    person = _walker(rng, 1, p0, [p1], speed, start_time=start_time)
    d = _Draft([_box_polygon(*box)], start, goal,
               f"hall {box[2] - box[0]:.1f} m x {box[3] - box[1]:.1f} m; a walker at {speed:.2f} m/s crosses "
               f"x = {x_c:.1f} m at {angle:.0f} deg, {offset:+.1f} s from the robot's nominal arrival",
               params, [person])
    _add_clutter(rng, d, box)
    return d


def _head_on(rng: np.random.Generator) -> _Draft:
    width = _u(rng, 1.8, 4.0)
    length = _u(rng, 14.0, 20.0)
    robot_y = _u(rng, -0.2, 0.2)
    person_y = _u(rng, -0.3, 0.3)
    speed = _u(rng, 0.5, 1.6)
    start, goal = _route(1.0, robot_y, length - 1.5, robot_y)
    person = _walker(rng, 1, (length - 0.7, person_y), [(0.8, person_y)], speed)
    params = {"corridor_width": width, "corridor_length": length, "robot_offset": robot_y,
              "person_offset": person_y, "speed": speed}
    return _Draft([_box_polygon(0.0, -width / 2.0, length, width / 2.0)], start, goal,
                  f"corridor {length:.1f} m x {width:.2f} m; a walker at {speed:.2f} m/s comes from the far "
                  f"end ({person_y:+.2f} m off centre, robot {robot_y:+.2f} m)", params, [person])


def _same_way(rng: np.random.Generator, overtaking: bool) -> _Draft:
    width = _u(rng, 2.4, 4.0)
    length = _u(rng, 12.0, 18.0) if overtaking else _u(rng, 10.0, 16.0)
    if overtaking:
        gap, speed = _u(rng, 2.0, 4.0), _u(rng, 0.2, 0.45)
        x_p, x0 = gap, -1.5
    else:
        gap, speed = _u(rng, 2.0, 5.0), _u(rng, 1.0, 1.6)
        x_p, x0 = -gap, -gap - 1.0
    person_y = _u(rng, -0.3, 0.3)
    start, goal = _route(0.0, 0.0, length, 0.0)
    start_time = 0.0
    if not overtaking:
        # The walker catches up with the robot (at the nominal robot speed) after the robot has driven
        # a fraction 0.3-0.6 of the route: being overtaken on the way, not run into at the start line.
        catch_fraction = _u(rng, 0.3, 0.6)
        catch_time = catch_fraction * length / NOMINAL_ROBOT_SPEED
        start_time = max(0.0, catch_time - (catch_fraction * length + gap) / speed)
    person = _walker(rng, 1, (x_p, person_y), [(length + 2.0, person_y)], speed, start_time=start_time)
    where = "ahead of" if overtaking else "behind"
    params = {"corridor_width": width, "route_length": length, "person_distance": gap, "speed": speed,
              "person_offset": person_y, "start_time": _r(start_time)}
    return _Draft([_box_polygon(x0, -width / 2.0, length + 2.5, width / 2.0)], start, goal,
                  f"corridor {width:.2f} m wide, route {length:.1f} m; a walker at {speed:.2f} m/s starts "
                  f"{gap:.1f} m {where} the robot, same direction", params, [person])


def _doorway(rng: np.random.Generator) -> _Draft:
    depth_a, depth_b = _u(rng, 4.0, 7.0), _u(rng, 4.0, 7.0)
    height = _u(rng, 5.0, 9.0)
    door = _u(rng, 0.8, 1.2)
    y_lim = height / 2.0 - door / 2.0 - 1.0
    door_y = _u(rng, -y_lim, y_lim)
    walls = [_box_polygon(-depth_a, -height / 2.0, depth_b, height / 2.0),
             {"segment": [_pt((0.0, -height / 2.0)), _pt((0.0, door_y - door / 2.0))]},
             {"segment": [_pt((0.0, door_y + door / 2.0)), _pt((0.0, height / 2.0))]}]
    y_range = (-height / 2.0 + 0.8, height / 2.0 - 0.8)
    s = (_u(rng, -depth_a + 0.8, -2.0), _u(rng, *y_range))
    g = (_u(rng, 2.0, depth_b - 0.8), _u(rng, *y_range))
    door_pt = np.array([0.0, door_y])
    robot_door_time = float(np.hypot(s[0], s[1] - door_y)) / NOMINAL_ROBOT_SPEED
    start = (s[0], s[1], _heading(s, door_pt))
    goal = (g[0], g[1], _heading(door_pt, g))
    count = int(rng.integers(0, 3))

    def room_box(room: int) -> Tuple[float, float, float, float]:
        """Where a walker may start / end in room -1 (the robot's) or +1: >= 2 m from the door wall."""
        depth = depth_a if room < 0 else depth_b
        x_near, x_far = room * 2.0, room * (depth - 1.0)
        return min(x_near, x_far), y_range[0] + 0.2, max(x_near, x_far), y_range[1] - 0.2

    def far_from_others(p: np.ndarray) -> bool:
        """A door walker's start / end: >= 1 m from the robot start, 1.2 m from its goal, 0.8 m from others."""
        return bool(np.hypot(p[0] - s[0], p[1] - s[1]) >= 1.0 and np.hypot(p[0] - g[0], p[1] - g[1]) >= 1.2
                    and all(np.hypot(*(p - q)) >= 0.8 for q in taken))

    people: List[dict] = []
    kinds: List[dict] = []
    taken: List[np.ndarray] = []
    for pid in range(1, count + 1):
        if rng.random() < 0.5:
            room = _side(rng)
            lateral = _side(rng)
            limit = height / 2.0 - 0.5 - lateral * door_y
            if limit < 0.8:
                lateral = -lateral
                limit = height / 2.0 - 0.5 - lateral * door_y
            for _ in range(100):
                off = _u(rng, 0.8, min(2.0, limit))
                p = np.array([room * _u(rng, 0.5, 1.2), door_y + lateral * off])
                if all(np.hypot(*(p - q)) >= 0.8 for q in taken):
                    break
            else:
                raise _Reject("two people near the door overlap")
            taken.append(p)
            people.append(_stander(pid, p, _heading(p, door_pt)))
            kinds.append({"kind": "standing", "room": room, "door_offset": off, "wall_distance": _r(abs(p[0]))})
        else:
            direction = _side(rng)                       # +1: from the robot's room to the goal room
            speed = _u(rng, 0.6, 1.4)
            p0 = _sample_point(rng, room_box(-direction), far_from_others, "a door walker's start")
            p1 = _sample_point(rng, room_box(direction), far_from_others, "a door walker's end")
            before, after = np.array([-direction * 0.6, door_y]), np.array([direction * 0.6, door_y])
            walk_time = WALKER_START_LAG + (float(np.hypot(*(before - p0))) + 0.6) / speed
            offset = _u(rng, max(-5.0, walk_time - robot_door_time), 5.0)
            start_time = robot_door_time + offset - walk_time
            taken.extend([p0, p1])
            people.append(_walker(rng, pid, p0, [before, after, p1], speed, start_time=start_time))
            kinds.append({"kind": "walking", "direction": "with_robot" if direction > 0 else "towards_robot",
                          "speed": speed, "door_time_offset": offset, "start_time": _r(start_time)})
    params = {"room_depths": [depth_a, depth_b], "room_height": height, "door_width": door, "door_y": door_y,
              "robot_door_time": _r(robot_door_time), "people": count, "people_near_door": kinds}
    summary = ", ".join(k["kind"] for k in kinds) or "nobody"
    return _Draft(walls, start, goal,
                  f"two rooms {depth_a:.1f} m + {depth_b:.1f} m x {height:.1f} m, door {door:.2f} m wide; "
                  f"near the door: {summary}", params, people)


def _pillar(kind: str, size: float, yaw: float, centre: np.ndarray) -> dict:
    """Square (side ``size``) or round (12-gon of diameter ``size``) pillar as a wall polygon."""
    if kind == "square":
        corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * size / 2.0
    else:
        a = np.arange(12) * 2.0 * math.pi / 12
        corners = np.column_stack([np.cos(a), np.sin(a)]) * size / 2.0
    c, s_ = math.cos(yaw), math.sin(yaw)
    pts = corners @ np.array([[c, s_], [-s_, c]]) + centre
    return {"polygon": [_pt(p) for p in pts]}


def _crowd_hall(rng: np.random.Generator) -> _Draft:
    lx, ly = _u(rng, 12.0, 22.0), _u(rng, 8.0, 14.0)
    box = (-lx / 2.0, -ly / 2.0, lx / 2.0, ly / 2.0)
    s = np.array([box[0] + _u(rng, 0.8, 1.5), _u(rng, box[1] + 1.0, box[3] - 1.0)])
    g = np.array([box[2] - _u(rng, 0.8, 1.5), _u(rng, box[1] + 1.0, box[3] - 1.0)])
    start, goal = _route(s[0], s[1], g[0], g[1])
    pillars: List[Tuple[np.ndarray, float]] = []          # centre, circumradius
    pillar_params = []
    walls = [_box_polygon(*box)]

    def away_from_robot(p: np.ndarray, dist: float) -> bool:
        """``p`` is >= ``dist`` (m) from the robot's start and goal."""
        return bool(np.hypot(*(p - s)) >= dist and np.hypot(*(p - g)) >= dist)

    def clear_of_pillars(p: np.ndarray, margin: float) -> bool:
        """``p`` is >= ``margin`` (m) outside every pillar's circumcircle."""
        return all(np.hypot(*(p - q)) >= qr + margin for q, qr in pillars)

    def leg_away_from_start(a: np.ndarray, b: np.ndarray) -> bool:
        """The straight walk a -> b keeps >= 1 m from the robot's start (the start-point rule, for a path).

        A walker whose first leg crosses the start walks into the robot within a second or two, before it
        has moved: that start is not free (2 of session 9's 5 held-out crowd failures were this)."""
        return bool(point_segment_distances(s.reshape(1, 2), a.reshape(1, 2), b.reshape(1, 2))[0, 0] >= 1.0)

    def leg_clear(a: np.ndarray, b: np.ndarray) -> bool:
        """The straight walk a -> b keeps 0.35 m from every pillar's circumcircle."""
        if not pillars:
            return True
        cs = np.array([q for q, _ in pillars])
        d = point_segment_distances(cs, a.reshape(1, 2), b.reshape(1, 2))[:, 0]
        return bool(np.all(d >= np.array([qr for _, qr in pillars]) + 0.35))

    inner = (box[0] + 1.5, box[1] + 1.5, box[2] - 1.5, box[3] - 1.5)
    for _ in range(int(rng.integers(1, 5))):
        kind = "square" if rng.random() < 0.5 else "round"
        size = _u(rng, 0.3, 0.8)
        yaw = _u(rng, 0.0, math.pi / 2.0)
        rad = size / math.sqrt(2.0) if kind == "square" else size / 2.0
        c = _sample_point(rng, inner, lambda p: away_from_robot(p, rad + 1.0) and clear_of_pillars(p, rad + 1.2),
                          "a pillar")
        pillars.append((c, rad))
        walls.append(_pillar(kind, size, yaw, c))
        pillar_params.append({"shape": kind, "size": size, "yaw": yaw, "center": _pt(c)})
    n = int(rng.integers(5, 21))
    n_stand = int(rng.integers(math.ceil(0.1 * n), math.floor(0.25 * n) + 1))
    free = (box[0] + 0.8, box[1] + 0.8, box[2] - 0.8, box[3] - 0.8)
    people: List[dict] = []
    starts: List[np.ndarray] = []
    standers: List[np.ndarray] = []

    def start_ok(p: np.ndarray) -> bool:
        """A person's start: 1 m from the robot, 0.6 m from pillars, 0.7 m from other people."""
        return (away_from_robot(p, 1.0) and clear_of_pillars(p, 0.6)
                and all(np.hypot(*(p - q)) >= 0.7 for q in starts))

    # Standers (social force, no waypoints) keep 1.5 m from walls and pillars: closer, the wall force
    # would slowly push them away from where the reachability check saw them.
    stand_box = (box[0] + 1.5, box[1] + 1.5, box[2] - 1.5, box[3] - 1.5)
    for pid in range(1, n_stand + 1):
        p = _sample_point(rng, stand_box, lambda p: start_ok(p) and clear_of_pillars(p, 1.5), "a stander")
        starts.append(p)
        standers.append(p)
        people.append(_stander(pid, p, _u(rng, -math.pi, math.pi), behaviour="social_force"))
    speeds, waits = [], 0
    for pid in range(n_stand + 1, n + 1):
        p0 = _sample_point(rng, free, start_ok, "a walker's start")
        k = int(rng.integers(2, 5))
        for _ in range(100):
            wps: List[np.ndarray] = []
            prev = p0
            for _ in range(k):
                w = _sample_point(rng, free, lambda p, prev=prev: (
                    away_from_robot(p, 1.0) and clear_of_pillars(p, 0.6) and np.hypot(*(p - prev)) >= 2.0
                    and all(np.hypot(*(p - q)) >= 0.8 for q in standers) and leg_clear(prev, p)
                    and (prev is not p0 or leg_away_from_start(p0, p))), "a waypoint")
                wps.append(w)
                prev = w
            if leg_clear(wps[-1], wps[0]) and np.hypot(*(wps[-1] - wps[0])) >= 2.0:
                break
        else:
            raise _Reject("no closed waypoint loop clear of the pillars")
        items: List[Any] = []
        for w in wps:
            if rng.random() < 0.3:
                items.append({"point": _pt(w), "wait": _u(rng, 1.0, 5.0)})
                waits += 1
            else:
                items.append(w)
        speed = _u(rng, 0.6, 1.5)
        speeds.append(speed)
        starts.append(p0)
        people.append(_walker(rng, pid, p0, items, speed, loop=True))
    params = {"hall": [lx, ly], "pillars": pillar_params, "people": n, "standers": n_stand,
              "walkers": n - n_stand, "walker_speeds": speeds, "waits": waits,
              "route_length": _r(np.hypot(*(g - s)))}
    return _Draft(walls, start, goal,
                  f"hall {lx:.1f} m x {ly:.1f} m, {len(pillars)} pillars; {n - n_stand} looping walkers "
                  f"({waits} waits), {n_stand} standing", params, people)


def _blocked_goal(rng: np.random.Generator) -> _Draft:
    kind = "corridor" if rng.random() < 0.5 else "hall"
    length = _u(rng, 8.0, 14.0)
    block = _u(rng, 5.0, 20.0)
    away = _u(rng, 3.0, 5.0)
    speed = _u(rng, 0.6, 1.4)
    r_off, alpha = _u(rng, 0.0, 0.3), _u(rng, -math.pi, math.pi)
    goal_pt = np.array([length, 0.0])
    p0 = goal_pt + r_off * np.array([math.cos(alpha), math.sin(alpha)])
    params: Dict[str, Any] = {"kind": kind, "route_length": length, "block_duration": block,
                              "away_distance": away, "speed": speed, "blocker_offset": r_off}
    if kind == "hall":
        side = _side(rng)
        h_side, h_other = away + _u(rng, 0.8, 2.0), _u(rng, 2.5, 5.0)
        x1 = length + _u(rng, 2.0, 3.0)
        box = (-1.5, -h_side if side < 0 else -h_other, x1, h_side if side > 0 else h_other)
        p1 = goal_pt + np.array([0.0, side * away])
        params.update(side=side, hall=[_r(box[2] - box[0]), _r(box[3] - box[1])])
        where = f"{away:.1f} m to the {_side_word(side)}"
    else:
        width = _u(rng, 2.4, 4.0)
        box = (-1.5, -width / 2.0, length + away + _u(rng, 1.0, 2.0), width / 2.0)
        p1 = goal_pt + np.array([away, 0.0])
        params.update(corridor_width=width)
        where = f"{away:.1f} m further along the corridor"
    start, goal = _route(0.0, 0.0, length, 0.0)
    person = _walker(rng, 1, p0, [{"point": _pt(p0), "wait": block}, p1], speed)
    d = _Draft([_box_polygon(*box)], start, goal,
               f"{kind}, route {length:.1f} m; a person stands on the goal for {block:.1f} s, then walks "
               f"{where} at {speed:.2f} m/s", params, [person], extra_time=block)
    if kind == "hall":
        _add_clutter(rng, d, box)
    return d


_BUILDERS: Dict[str, Callable[[np.random.Generator], _Draft]] = {
    "standing_person": _standing_person, "standing_group": _standing_group, "crossing": _crossing,
    "head_on": _head_on, "overtaking": lambda rng: _same_way(rng, True),
    "overtaken": lambda rng: _same_way(rng, False), "doorway": _doorway, "crowd_hall": _crowd_hall,
    "blocked_goal": _blocked_goal}


# --- assembly and public API -----------------------------------------------------------------------
def _world_extent(walls: List[dict]) -> Tuple[float, float]:
    pts = np.array([p for w in walls for p in next(iter(w.values()))], dtype=float)
    return float(np.ptp(pts[:, 0])), float(np.ptp(pts[:, 1]))


def _assemble(category: str, seed: int, draft: _Draft) -> Tuple[dict, dict]:
    """The scenario mapping and the parameter dict of a finished draft."""
    distance = float(np.hypot(draft.goal[0] - draft.start[0], draft.goal[1] - draft.start[1]))
    time_limit = round(time_limit_for(distance) + draft.extra_time, 1)
    walkers = [p for p in draft.people if p.get("waypoints")]
    params = {"category": category, **draft.parameters, "distance": _r(distance), "time_limit": time_limit,
              "walkers_total": len(walkers),
              "inattentive_walkers": sum(1 for p in walkers if not p["react_to_robot"])}
    name = f"{category}_{seed}"
    world: Dict[str, Any] = {"name": name, "walls": draft.walls}
    if draft.clutter:
        world["clutter"] = draft.clutter
    scenario = {"name": name, "description": draft.description, "seed": int(seed), "time_limit": time_limit,
                "dt": 0.05, "world": world,
                "robot": {"start": [float(v) for v in draft.start], "goal": [float(v) for v in draft.goal]},
                # The sampled speed is each person's preferred speed (no per-person random spread).
                "pedestrian_params": {"speed_variation": 0.0},
                "pedestrians": draft.people}
    return scenario, _jsonable(params)


def _jsonable(value: Any) -> Any:
    """Plain Python floats / ints / str / lists / dicts (numpy scalars and tuples converted)."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value)
    return value


def attempt_rng(category: str, seed: int, attempt: int) -> np.random.Generator:
    """The generator of one attempt: ``default_rng(SeedSequence([seed, category index, attempt]))``."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), CATEGORIES.index(category), int(attempt)]))


def generate_scenario(category: str, seed: int) -> GeneratedScenario:
    """Generate the world of ``category`` for ``seed`` (deterministic, independent of other calls).

    Parameters
    ----------
    category : str
        One of :data:`CATEGORIES`.
    seed : int
        >= 0; also written as the scenario's ``seed``; the name is ``f"{category}_{seed}"``.

    Returns
    -------
    GeneratedScenario

    Raises
    ------
    ValueError
        Unknown category, negative seed, or all :data:`MAX_ATTEMPTS` attempts rejected (the message
        lists every reason).
    """
    if category not in CATEGORIES:
        raise ValueError(f"unknown scenario category {category!r}; expected one of {', '.join(CATEGORIES)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an int >= 0, got {seed!r}")
    seed = int(seed)
    rejections: List[str] = []
    for attempt in range(MAX_ATTEMPTS):
        rng = attempt_rng(category, seed, attempt)
        try:
            draft = _BUILDERS[category](rng)
        except _Reject as exc:
            rejections.append(f"attempt {attempt}: {exc}")
            continue
        scenario, params = _assemble(category, seed, draft)
        sx, sy = _world_extent(draft.walls)
        reason = None
        if sx > MAX_WORLD_SIZE[0] + 1e-9 or sy > MAX_WORLD_SIZE[1] + 1e-9:
            reason = f"world {sx:.1f} m x {sy:.1f} m exceeds {MAX_WORLD_SIZE[0]:.0f} m x {MAX_WORLD_SIZE[1]:.0f} m"
        reason = reason or validate_world(scenario)
        if reason:
            rejections.append(f"attempt {attempt}: {reason}")
            continue
        params["attempt"] = attempt
        return GeneratedScenario(category, seed, scenario, params, tuple(rejections))
    raise ValueError(f"{category} seed {seed}: all {MAX_ATTEMPTS} attempts were rejected:\n  "
                     + "\n  ".join(rejections))


def suite_seed(seed: int, index: int) -> int:
    """Seed of item ``index`` (0-based) of every category in :func:`generate_suite`: seed * 1000 + index."""
    return int(seed) * SUITE_SEED_STRIDE + int(index)


def generate_suite(categories: Sequence[str], count_per_category: int, seed: int) -> List[GeneratedScenario]:
    """``count_per_category`` worlds of each category; item k of category c is
    ``generate_scenario(c, seed * 1000 + k)`` (named ``f"{c}_{seed * 1000 + k}"``).

    Parameters
    ----------
    categories : sequence of str
        Subset of :data:`CATEGORIES`, in the order wanted in the result.
    count_per_category : int
        0-1000 worlds per category.
    seed : int
        Suite seed, >= 0.
    """
    if not 0 <= int(count_per_category) <= SUITE_SEED_STRIDE:
        raise ValueError(f"count_per_category must be in [0, {SUITE_SEED_STRIDE}], got {count_per_category}")
    unknown = [c for c in categories if c not in CATEGORIES]
    if unknown:
        raise ValueError(f"unknown scenario categories {unknown}; expected some of {', '.join(CATEGORIES)}")
    return [generate_scenario(c, suite_seed(seed, k)) for c in categories for k in range(int(count_per_category))]


def rerun_command(generated: GeneratedScenario) -> str:
    """Shell command that regenerates exactly this world."""
    return (f"rosrun social_sim generate_scenarios --categories {generated.category} "
            f"--world-seed {generated.seed} --out DIR")


def write_scenario(generated: GeneratedScenario, directory: Path) -> Path:
    """Write ``<directory>/<name>.yaml`` (directory created) with a header comment; returns the path.

    The header names the category, seed, every sampled parameter (JSON) and how to regenerate the file.
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{generated.name}.yaml"
    lines = [f"# Generated by social_sim.core.scenario_generator: category {generated.category}, "
             f"seed {generated.seed}.",
             f"# Rerun: {rerun_command(generated)}",
             f"#   (or in Python: generate_scenario({generated.category!r}, {generated.seed}))",
             f"# Rejected attempts before this one: {len(generated.rejections)}",
             "# Parameters:"]
    lines += [f"#   {k}: {json.dumps(v)}" for k, v in generated.parameters.items()]
    body = yaml.safe_dump(generated.scenario, sort_keys=False, default_flow_style=None, width=120)
    path.write_text("\n".join(lines) + "\n" + body, encoding="utf-8")
    return path
