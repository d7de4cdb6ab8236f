"""Scenario files: a world plus the robot, the pedestrians, sensor parameters, seed and time limit.

Schema (every key except ``world``/``world_file`` and ``robot.start`` is optional)::

    name: crossing_person
    description: free text
    seed: 1                       # int, seeds every random draw of a run
    time_limit: 40.0              # s of simulated time a scenario runner should allow
    dt: 0.05                      # s, fixed simulation step
    world: {...}                  # world mapping (see social_sim.core.world), or instead:
    world_file: corridor.yaml     # a world YAML, relative to this file
    clutter: [...]                # extra clutter items added to the world (same schema as world.clutter)
    robot:
      start: [x, y, yaw]          # m, m, rad in map
      goal: [x, y, yaw]           # optional, for navigation runs
      params: {...}               # RobotParams fields
    lidar: {...}                  # LidarParams fields
    camera: {...}                 # CameraParams fields
    gait: {...}                   # GaitParams fields (defaults for every person)
    pedestrian_params: {...}      # PedestrianParams fields (social force, variation)
    pedestrians:
      - id: 1                     # int, unique
        start: [x, y]
        heading: 0.0              # rad
        behaviour: social_force   # or scripted
        speed: 1.2                # m/s
        waypoints: [[x, y], {point: [x, y], wait: 2.0}]
        loop: false
        start_time: 0.0           # s
        react_to_robot: true
        gait: {...}               # per-person GaitParams override
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping, Optional, Tuple, Type, TypeVar

from social_common.params import ParameterError, from_mapping

from .camera import CameraParams
from .gait import GaitParams
from .pedestrians import BEHAVIOURS, PedestrianParams, PedestrianSpec, Waypoint
from .raycast import LidarParams
from .robot import RobotParams
from .world import World, clutter_from_items, load_world, world_from_mapping
from .yaml_fields import Fields, WorldFileError, check_vector, read_yaml_file

T = TypeVar("T")


@dataclass(frozen=True)
class Scenario:
    """Everything a :class:`~social_sim.core.simulation.Simulation` needs; see the module docstring."""

    world: World
    robot_start: Tuple[float, float, float]
    robot_goal: Optional[Tuple[float, float, float]] = None
    robot: RobotParams = RobotParams()
    lidar: LidarParams = LidarParams()
    camera: CameraParams = CameraParams()
    gait: GaitParams = GaitParams()
    pedestrian_params: PedestrianParams = PedestrianParams()
    pedestrians: Tuple[PedestrianSpec, ...] = ()
    seed: int = 0
    time_limit: float = 60.0
    dt: float = 0.05
    name: str = "scenario"
    description: str = ""
    source: str = "<memory>"


def _params(cls: Type[T], f: Fields, name: str) -> T:
    """Dataclass ``cls`` from section ``name`` (defaults when absent), errors as WorldFileError."""
    if not f.has(name) or f.raw(name) is None:
        f.raw(name, None)
        return cls()
    section = f.sub(name)
    data = dict(section.data)
    for fld in dataclasses.fields(cls):
        if isinstance(fld.default, tuple) and isinstance(data.get(fld.name), list):
            data[fld.name] = tuple(tuple(v) if isinstance(v, list) else v for v in data[fld.name])
    try:
        return from_mapping(cls, data)
    except (ParameterError, TypeError) as exc:
        raise WorldFileError(f.file, section.key, str(exc)) from None


def _waypoints(f: Fields) -> Tuple[Waypoint, ...]:
    out = []
    for i, item in enumerate(f.items("waypoints")):
        key = f"{f.path('waypoints')}[{i}]"
        if isinstance(item, Mapping):
            w = Fields(item, f.file, key)
            out.append(Waypoint(tuple(w.point("point")), w.number("wait", 0.0, minimum=0.0)))
            w.refuse_unknown()
        else:
            out.append(Waypoint(tuple(check_vector(item, 2, f.file, key))))
    return tuple(out)


def _pedestrian(f: Fields) -> PedestrianSpec:
    gait = _params(GaitParams, f, "gait") if f.has("gait") else None
    spec = PedestrianSpec(
        id=f.integer("id", minimum=0), start=tuple(f.point("start")), heading=f.number("heading", 0.0),
        behaviour=f.string("behaviour", "social_force", choices=BEHAVIOURS),
        speed=f.number("speed", 1.2, positive=True), waypoints=_waypoints(f), loop=f.boolean("loop", False),
        start_time=f.number("start_time", 0.0, minimum=0.0),
        react_to_robot=f.boolean("react_to_robot", True), gait=gait)
    f.refuse_unknown()
    return spec


def scenario_from_mapping(data: Mapping[str, Any], file: str = "<memory>", base_dir: Path | None = None) -> Scenario:
    """Build a :class:`Scenario` from a parsed YAML mapping; errors name file, key and reason."""
    f = Fields(data, file)
    base_dir = base_dir or Path(file).parent
    if f.has("world") == f.has("world_file"):
        raise f.error("world", "give exactly one of 'world' (inline) or 'world_file'")
    if f.has("world"):
        world = world_from_mapping(f.raw("world"), file, "world", base_dir)
    else:
        world_path = base_dir / f.string("world_file")
        if not world_path.is_file():
            raise f.error("world_file", f"file not found: {world_path}")
        world = load_world(world_path)
    clutter = f.items("clutter")
    if clutter:
        world = world.merged(clutter_from_items(clutter, file))
    robot = f.sub("robot")
    start = robot.vector("start", 3)
    goal = robot.vector("goal", 3) if robot.has("goal") else None
    robot_params = _params(RobotParams, robot, "params")
    robot.refuse_unknown()
    people = tuple(_pedestrian(Fields(item, file, f"pedestrians[{i}]"))
                   for i, item in enumerate(f.items("pedestrians")))
    ids = [p.id for p in people]
    if len(set(ids)) != len(ids):
        dup = next(i for i in ids if ids.count(i) > 1)
        raise f.error("pedestrians", f"pedestrian id {dup} is used more than once")
    scenario = Scenario(
        world=world, robot_start=tuple(float(v) for v in start),
        robot_goal=None if goal is None else tuple(float(v) for v in goal), robot=robot_params,
        lidar=_params(LidarParams, f, "lidar"), camera=_params(CameraParams, f, "camera"),
        gait=_params(GaitParams, f, "gait"), pedestrian_params=_params(PedestrianParams, f, "pedestrian_params"),
        pedestrians=people, seed=f.integer("seed", 0, minimum=0),
        time_limit=f.number("time_limit", 60.0, positive=True), dt=f.number("dt", 0.05, positive=True, maximum=0.5),
        name=f.string("name", Path(file).stem), description=f.string("description", ""), source=file)
    f.refuse_unknown()
    return scenario


def load_scenario(path: str | Path) -> Scenario:
    """Load a scenario YAML file (schema in the module docstring)."""
    path = Path(path)
    return scenario_from_mapping(read_yaml_file(path), str(path), path.parent)

