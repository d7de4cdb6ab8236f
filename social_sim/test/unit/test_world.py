"""World and scenario YAML: the shipped files load; malformed files fail naming file, key and reason."""
import textwrap

import numpy as np
import pytest

from social_sim.core.scenario import load_scenario
from social_sim.core.simulation import Simulation
from social_sim.core.world import load_world, world_from_mapping
from social_sim.core.yaml_fields import WorldFileError

SHIPPED = ["corridor_standing_person", "crossing_person", "head_on_corridor", "overtaking", "standing_group",
           "crowd_hall", "leg_training_clutter"]


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_scenario_loads_and_runs(worlds_dir, name):
    scenario = load_scenario(worlds_dir / f"{name}.yaml")
    assert scenario.name == name and scenario.pedestrians
    sim = Simulation(scenario)
    scans = [s for out in sim.run(1.0) for s in out.scans]
    assert len(scans) == 10
    assert np.isfinite(scans[-1].ranges).mean() > 0.5      # the walls are in range


def test_crowd_hall_has_ten_people_and_standing_group_three(worlds_dir):
    assert len(load_scenario(worlds_dir / "crowd_hall.yaml").pedestrians) == 10
    assert len(load_scenario(worlds_dir / "standing_group.yaml").pedestrians) == 3


def test_shapes_become_segments_and_circles():
    world = world_from_mapping({
        "walls": [{"segment": [[0, 0], [1, 0]]}, {"polyline": [[0, 1], [1, 1], [1, 2]]},
                  {"polygon": [[5, 5], [6, 5], [6, 6]]}, {"rectangle": {"center": [0, 0], "size": [4, 2]}}],
        "clutter": [{"chair": {"center": [2, 2]}}, {"table": {"center": [3, 3], "size": [1.2, 0.7]}},
                    {"bin": {"center": [4, 4]}}, {"circle": {"center": [1, 1], "radius": 0.03}},
                    {"box": {"center": [0, 3], "size": [0.5, 0.5], "height": 0.4}}]})
    assert len(world.seg_a) == 1 + 2 + 3 + 4 + 4
    assert world.seg_is_wall.sum() == 10 and np.all(world.seg_height[~world.seg_is_wall] == 0.4)
    assert len(world.circles) == 4 + 4 + 1 + 1
    table_legs = world.circles[4:8]
    assert np.ptp(table_legs[:, 0]) == pytest.approx(1.2 - 2 * 0.03)


def test_occupancy_image_outline_becomes_walls(tmp_path):
    import cv2
    image = np.full((20, 30), 255, np.uint8)     # white = free
    image[5:10, 10:20] = 0                       # one black 10 x 5 px block
    cv2.imwrite(str(tmp_path / "map.png"), image)
    (tmp_path / "w.yaml").write_text(textwrap.dedent("""
        occupancy_image: {file: map.png, resolution: 0.1, origin: [-1.0, -1.0]}
    """))
    world = load_world(tmp_path / "w.yaml")
    assert len(world.seg_a) == 4                 # merged into the block's 4 sides
    pts = np.vstack([world.seg_a, world.seg_b])
    # Rows 5..9 from the top of a 20-row image = y pixels 10..15 from the bottom.
    assert pts[:, 0].min() == pytest.approx(0.0) and pts[:, 0].max() == pytest.approx(1.0)
    assert pts[:, 1].min() == pytest.approx(0.0) and pts[:, 1].max() == pytest.approx(0.5)


def write(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(textwrap.dedent(text))
    return path


BASE = """
world:
  walls:
    - segment: [[0, 0], [1, 0]]
robot:
  start: [0, 0, 0]
"""


@pytest.mark.parametrize("text,key,reason", [
    ("world:\n  walls:\n    - segment: [[0, 0]]\nrobot: {start: [0, 0, 0]}\n", "world.walls[0].segment",
     "at least 2 points"),
    ("world:\n  walls:\n    - polygon: [[0, 0], [1, 0]]\nrobot: {start: [0, 0, 0]}\n", "world.walls[0].polygon",
     "at least 3 points"),
    ("world:\n  walls:\n    - wall: [[0, 0], [1, 0]]\nrobot: {start: [0, 0, 0]}\n", "world.walls[0]",
     "unknown type 'wall'"),
    ("world:\n  walls:\n    - segment: [[0, 0], [1, x]]\nrobot: {start: [0, 0, 0]}\n",
     "world.walls[0].segment[1][1]", "finite number"),
    (BASE + "  goal: [1, 2]\n", "robot.goal", "list of 3 numbers"),
    (BASE.replace("robot:\n  start: [0, 0, 0]\n", "robot: {}\n"), "robot.start", "required key is missing"),
    (BASE + "lidar: {num_beams: 1}\n", "lidar", "num_beams must be >= 2"),
    (BASE + "lidar: {beams: 100}\n", "lidar", "unknown parameter"),
    (BASE + "seeed: 3\n", "seeed", "unknown key"),
    (BASE + "pedestrians:\n  - {id: 1, start: [1, 1], behaviour: dance}\n", "pedestrians[0].behaviour",
     "must be one of"),
    (BASE + "pedestrians:\n  - {id: 1, start: [1, 1]}\n  - {id: 1, start: [2, 2]}\n", "pedestrians",
     "id 1 is used more than once"),
    (BASE + "clutter:\n  - circle: {center: [1, 1]}\n", "clutter[0].circle.radius", "required key is missing"),
    (BASE + "world_file: other.yaml\n", "world", "exactly one of"),
    ("world: {walls: []}\nrobot: {start: [0, 0, 0]}\n", "world", "no walls"),
])
def test_malformed_scenario_names_file_key_and_reason(tmp_path, text, key, reason):
    path = write(tmp_path, text)
    with pytest.raises(WorldFileError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message and key in message and reason in message, message


def test_yaml_syntax_error_names_file_and_line(tmp_path):
    path = write(tmp_path, "world:\n  walls: [\nrobot: {start: [0, 0, 0]}\n")
    with pytest.raises(WorldFileError, match=r"bad\.yaml.*invalid YAML at line"):
        load_scenario(path)


def test_missing_files_are_reported(tmp_path):
    with pytest.raises(WorldFileError, match="cannot read file"):
        load_scenario(tmp_path / "nope.yaml")
    path = write(tmp_path, "world_file: missing_world.yaml\nrobot: {start: [0, 0, 0]}\n")
    with pytest.raises(WorldFileError, match="world_file: file not found"):
        load_scenario(path)
    img = write(tmp_path, "world:\n  occupancy_image: {file: none.png, resolution: 0.05}\nrobot: {start: [0, 0, 0]}\n")
    with pytest.raises(WorldFileError, match=r"world\.occupancy_image\.file: cannot read image"):
        load_scenario(img)


def test_world_file_reference_is_resolved_relative_to_the_scenario(tmp_path):
    (tmp_path / "room.yaml").write_text("walls:\n  - rectangle: {center: [0, 0], size: [4, 4]}\n")
    path = write(tmp_path, "world_file: room.yaml\nrobot: {start: [0, 0, 0]}\n"
                           "clutter:\n  - bin: {center: [1, 1]}\n")
    scenario = load_scenario(path)
    assert len(scenario.world.seg_a) == 4 and len(scenario.world.circles) == 1
