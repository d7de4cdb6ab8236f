"""Thresholds of the social metrics (config/social_eval.yaml mirrors this dataclass key for key)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Union

from social_common.params import from_mapping, require
from social_common.yaml_files import read_yaml_mapping
from social_eval.core.loops import LoopParams


@dataclass(frozen=True)
class EvalParams:
    """How an episode is judged.

    Attributes
    ----------
    intrusion_cost_threshold : float
        Personal-space cost (0..254) at the robot centre from which a step counts as an intrusion.
        64 (a quarter of the amplitude) is reached 0.82 m from a standing person with the default
        sigma_static 0.5 m, i.e. 0.42 m between the robot's and the person's boundaries: the inner
        edge of Hall's personal zone (0.45 m).
    discomfort_distance : float
        m; a step whose robot-person boundary distance (centre distance - robot radius - person body
        radius) is below this counts for the discomfort frequency.
    goal_tolerance : float
        m; the robot's true position must end this close to the goal for a success.
    omega_deadband : float
        rad/s; commanded |omega| below this is "straight" and does not count as a sign.
    stop_on_collision : bool
        End the episode at the first contact (else it runs on to the goal or the time limit).
    time_limit : float
        s of simulated time; 0 takes the scenario's ``time_limit``.
    robot_collision_speed : float
        m/s; a contact is the robot's when it drove faster than this (or toward the person, or hit a
        wall); see social_eval.core.collisions.
    freeze_speed : float
        m/s; the robot counts as stopped below this speed (and below 0.1 rad/s) for the freezing time
        (stopped while a way to the goal is open); see social_eval.core.freezing.
    loop_angle : float
        rad; a loop is a heading span of at least this within ``loop_window`` while moving (270 deg);
        see social_eval.core.loops.
    loop_window : float
        s; the longest a loop may take.
    loop_speed : float
        m/s; the robot counts as moving for a loop above this speed.
    loop_moving_fraction : float
        fraction of a loop window's samples that must be moving, (0, 1].
    """

    intrusion_cost_threshold: float = 64.0
    discomfort_distance: float = 0.2
    goal_tolerance: float = 0.3
    omega_deadband: float = 0.05
    stop_on_collision: bool = True
    time_limit: float = 0.0
    robot_collision_speed: float = 0.05
    freeze_speed: float = 0.05
    loop_angle: float = LoopParams.angle      # the loop defaults live in core/loops.py
    loop_window: float = LoopParams.window
    loop_speed: float = LoopParams.speed
    loop_moving_fraction: float = LoopParams.moving_fraction

    def validate(self) -> None:
        """Raise ParameterError naming the key on a bad value."""
        require(1.0 <= self.intrusion_cost_threshold <= 254.0, "intrusion_cost_threshold",
                f"must be in [1, 254], got {self.intrusion_cost_threshold}")
        for name in ("discomfort_distance", "goal_tolerance"):
            value = getattr(self, name)
            require(math.isfinite(value) and value > 0.0, name, f"must be > 0 m, got {value}")
        require(math.isfinite(self.omega_deadband) and self.omega_deadband >= 0.0, "omega_deadband",
                f"must be >= 0 rad/s, got {self.omega_deadband}")
        require(math.isfinite(self.time_limit) and self.time_limit >= 0.0, "time_limit",
                f"must be >= 0 s, got {self.time_limit}")
        for name in ("robot_collision_speed", "freeze_speed"):
            value = getattr(self, name)
            require(math.isfinite(value) and value > 0.0, name, f"must be > 0 m/s, got {value}")
        require(math.isfinite(self.loop_angle) and math.pi <= self.loop_angle <= 4.0 * math.pi, "loop_angle",
                f"must be in [pi, 4 pi] rad (a U-turn is pi), got {self.loop_angle}")
        require(math.isfinite(self.loop_window) and self.loop_window > 0.0, "loop_window",
                f"must be > 0 s, got {self.loop_window}")
        require(math.isfinite(self.loop_speed) and self.loop_speed >= 0.0, "loop_speed",
                f"must be >= 0 m/s, got {self.loop_speed}")
        require(math.isfinite(self.loop_moving_fraction) and 0.0 < self.loop_moving_fraction <= 1.0,
                "loop_moving_fraction", f"must be in (0, 1], got {self.loop_moving_fraction}")

    def loop_params(self) -> LoopParams:
        """The loop thresholds as social_eval.core.loops wants them."""
        return LoopParams(angle=self.loop_angle, window=self.loop_window, speed=self.loop_speed,
                          moving_fraction=self.loop_moving_fraction)


def load_eval_params(path: Union[str, Path]) -> EvalParams:
    """Read config/social_eval.yaml; raises ParameterError naming the file or the key."""
    data = read_yaml_mapping(path, "evaluation parameters", empty_ok=True)
    return from_mapping(EvalParams, data, str(path))
