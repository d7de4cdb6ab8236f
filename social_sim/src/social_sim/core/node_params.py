"""Parameters of the ``simulator`` ROS node (ROS-free so they can be tested and documented without a master).

``social_sim/config/simulator.yaml`` mirrors these defaults key by key; everything about the world,
robot, pedestrians and sensors lives in the scenario YAML instead.
"""
from __future__ import annotations

from dataclasses import dataclass

from social_common.params import require


@dataclass(frozen=True)
class SimulatorNodeParams:
    """Private parameters of the ``simulator`` node."""

    scenario: str = ""                   # path of the scenario YAML; "" = worlds/corridor_standing_person.yaml
    seed: int = -1                       # overrides the scenario seed when >= 0
    real_time_factor: float = 1.0        # simulated seconds per wall second; 0 = as fast as possible
    map_resolution: float = 0.05         # m per cell of the /map occupancy grid
    map_include_clutter: bool = False    # also rasterise clutter (chairs, bins, boxes) into /map
    map_margin: float = 1.0              # m of free space around the world's bounding box in /map
    marker_rate_hz: float = 5.0          # rviz markers on /sim/markers per simulated second; 0 = off
    exit_at_time_limit: bool = False     # shut the node down when the scenario's time limit is reached
    hold_people_until_goal: bool = False  # people stand at their start until a goal (move_base) is seen

    def validate(self) -> None:
        require(isinstance(self.scenario, str), "scenario", f"must be a string path, got {self.scenario!r}")
        require(isinstance(self.seed, int), "seed", f"must be an integer, got {self.seed!r}")
        require(self.real_time_factor >= 0.0, "real_time_factor",
                f"must be >= 0 (0 = as fast as possible), got {self.real_time_factor}")
        require(0.0 < self.map_resolution <= 1.0, "map_resolution", f"must be in (0, 1] m, got {self.map_resolution}")
        require(self.map_margin >= 0.0, "map_margin", f"must be >= 0 m, got {self.map_margin}")
        require(self.marker_rate_hz >= 0.0, "marker_rate_hz", f"must be >= 0, got {self.marker_rate_hz}")
