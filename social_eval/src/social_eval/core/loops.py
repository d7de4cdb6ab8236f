"""Full-speed loops: the robot circling instead of slowing down.

Session 14 found the social variant answering a costly way ahead by driving a circle through people's
personal space at speed, which the ablation never does (dwa_social README, "Session 14"). Time, path
and intrusion hide it among other causes, so the suite counts it on its own, from ground truth:

* a **loop** is a window of at most ``loop_window`` s in which the robot's true heading (unwrapped)
  spans at least ``loop_angle`` rad while |v| > ``loop_speed`` m/s in at least ``loop_moving_fraction``
  of the window's samples. Turning in place (|v| small), a slalom (the heading swings back and forth
  within a smaller span) and the turn of a U-shaped route (180 deg) are not loops;
* loops are counted without overlap: after one is found the search starts again at its last sample.

The defaults (270 deg within 12 s, 0.2 m/s for 70 %) are the session-14 script's, so the suite's
column continues the counts in the dwa_social README.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LoopParams:
    """What counts as a loop (units in the names' docs of the module)."""

    angle: float = 1.5 * math.pi     # rad of heading span
    window: float = 12.0             # s
    speed: float = 0.2               # m/s
    moving_fraction: float = 0.7     # of the window's samples


def count_loops(t: np.ndarray, yaw: np.ndarray, v: np.ndarray, params: LoopParams = LoopParams()) -> int:
    """Number of non-overlapping loops in a trajectory.

    Parameters
    ----------
    t : (N,) s, increasing.
    yaw : (N,) rad, the robot's heading (wrapped or not; it is unwrapped here).
    v : (N,) m/s, the robot's forward speed.
    params : LoopParams
    """
    t = np.asarray(t, dtype=float)
    yaw = np.asarray(yaw, dtype=float)
    v = np.asarray(v, dtype=float)
    ok = np.isfinite(t) & np.isfinite(yaw) & np.isfinite(v)
    t, yaw, v = t[ok], np.unwrap(yaw[ok]), v[ok]
    if len(t) < 2:
        return 0
    moving = np.abs(v) > params.speed
    loops = 0
    start = 0
    for end in range(len(t)):
        while t[end] - t[start] > params.window:
            start += 1
        if end - start < 1:
            continue
        span = yaw[start:end + 1]
        if span.max() - span.min() >= params.angle and moving[start:end + 1].mean() >= params.moving_fraction:
            loops += 1
            start = end
    return loops
