"""Whose collision was it: every contact the simulator reported, and those the robot caused.

A contact counts as the **robot's** when, at the last ground-truth sample at or before the contact,

* the robot drove faster than ``robot_collision_speed`` (0.05 m/s), or
* it was moving toward the person it touched (its velocity component along the direction to that
  person > ``robot_collision_approach_speed``, i.e. a slow creep into someone still counts), or
* the contact was not with a person (a wall or clutter: nobody else moves the robot).

A pedestrian who walks into a robot standing still (an inattentive walker) is a contact but not the
robot's collision. ``EpisodeMetrics.collisions`` keeps every contact; ``robot_collisions`` these.

Each person contact also says how long the tracker had been reporting that person before it
(``tracked_for``): the run of consecutive tracker messages up to the contact with a track within
``TRACK_MATCH_RADIUS`` of the person's true position. A contact tracked for 0.3 s is perception's
(the navigator had no time to react); one tracked for 4 s is the planner's. NaN when the episode did
not record the tracker (ground-truth-fed) or for a wall contact.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List

import numpy as np

from social_eval.core.episode import EpisodeTrace

#: m, a contact whose nearest person boundary is farther than this was with a wall or clutter.
PERSON_CONTACT_SLACK = 0.1
#: m, a track this close to a person's true position is that person's.
TRACK_MATCH_RADIUS = 0.5


@dataclass(frozen=True)
class ContactJudgement:
    """One contact and the verdict.

    Attributes
    ----------
    time : float
        s, when the simulator counted it.
    with_person : bool
        The nearest person's boundary was within ``PERSON_CONTACT_SLACK`` of the robot's.
    robot_speed : float
        m/s, |v| of the robot at contact.
    approach_speed : float
        m/s, the robot's velocity component toward the person (0 for a wall contact).
    robot_caused : bool
    tracked_for : float
        s, how long the touched person had been tracked before the contact (0: not tracked at it; NaN: no
        tracker recording, or not a person).
    """

    time: float
    with_person: bool
    robot_speed: float
    approach_speed: float
    robot_caused: bool
    tracked_for: float = math.nan


def tracked_for(trace: EpisodeTrace, person: int, time: float, radius: float = TRACK_MATCH_RADIUS) -> float:
    """s for which the tracker messages up to ``time`` reported a track within ``radius`` of ground-truth
    person column ``person`` (each message against the truth sample at or before its stamp), counted
    back from the last message at or before ``time`` until the first message without one; NaN without a
    tracker recording."""
    tt = np.asarray(trace.tracked_t, dtype=float)
    if len(tt) == 0 or len(trace.t) == 0:
        return math.nan
    last = int(np.searchsorted(tt, time + 1e-9, side="right")) - 1
    start = None
    for m in range(last, -1, -1):
        k = int(np.searchsorted(trace.t, tt[m] + 1e-9, side="right")) - 1
        truth = trace.people_xy[max(k, 0), person]
        tracks = trace.tracked_xy[m] if trace.tracked_xy.size else np.zeros((0, 2))
        if not np.all(np.isfinite(truth)) or len(tracks) == 0:
            break
        d = np.hypot(tracks[:, 0] - truth[0], tracks[:, 1] - truth[1])
        if not np.any(d <= radius):
            break
        start = tt[m]
    return 0.0 if start is None else float(time - start)


def judge_contacts(trace: EpisodeTrace, speed_threshold: float = 0.05,
                   approach_threshold: float = 0.01) -> List[ContactJudgement]:
    """One :class:`ContactJudgement` per entry of ``trace.collision_times`` (see the module docstring)."""
    out: List[ContactJudgement] = []
    t = np.asarray(trace.t, dtype=float)
    radii = trace.info.robot_radius + trace.info.person_radius
    for tc in np.asarray(trace.collision_times, dtype=float):
        if len(t) == 0:
            out.append(ContactJudgement(float(tc), False, math.nan, math.nan, True))
            continue
        k = int(np.searchsorted(t, tc + 1e-9, side="right") - 1)
        k = min(max(k, 0), len(t) - 1)
        x, y, yaw = trace.robot_pose[k]
        v = float(trace.robot_twist[k, 0]) if len(trace.robot_twist) > k else 0.0
        people = trace.people_xy[k] if trace.people_xy.size else np.zeros((0, 2))
        present = np.all(np.isfinite(people), axis=1) if len(people) else np.zeros(0, dtype=bool)
        with_person = False
        approach = 0.0
        seen = math.nan
        if np.any(present):
            d = np.hypot(people[present, 0] - x, people[present, 1] - y)
            j = int(np.argmin(d))
            if d[j] - radii <= PERSON_CONTACT_SLACK:
                with_person = True
                direction = (people[present][j] - np.array([x, y])) / max(d[j], 1e-9)
                approach = float(v * (math.cos(yaw) * direction[0] + math.sin(yaw) * direction[1]))
                seen = tracked_for(trace, int(np.flatnonzero(present)[j]), float(tc))
        caused = (not with_person) or abs(v) > speed_threshold or approach > approach_threshold
        out.append(ContactJudgement(float(tc), with_person, abs(v), approach, bool(caused), seen))
    return out
