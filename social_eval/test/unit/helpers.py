"""Synthetic episode traces for the unit tests."""
import numpy as np

from social_eval.core.episode import END_GOAL, EpisodeInfo, EpisodeTrace


def straight_pass(lateral: float, speed: float = 0.5, dt: float = 0.05, x0: float = -5.0, x1: float = 5.0,
                  person_velocity=(0.0, 0.0), **info):
    """Robot along y = 0 from x0 to x1 at ``speed``; one person at (0, lateral) (moving if asked)."""
    t = np.arange(0.0, (x1 - x0) / speed + 1e-9, dt)
    x = x0 + speed * t
    pose = np.stack([x, np.zeros_like(x), np.zeros_like(x)], axis=1)
    twist = np.stack([np.full_like(x, speed), np.zeros_like(x)], axis=1)
    v = np.array(person_velocity, dtype=float)
    people_xy = (np.array([0.0, lateral]) + t[:, None] * v)[:, None, :]
    people_v = np.broadcast_to(v, (len(t), 1, 2)).copy()
    defaults = dict(scenario="synthetic", seed=0, social=True, use_tracker=False, goal=(x1, 0.0, 0.0),
                    goal_sent_time=0.0, end_time=float(t[-1]), end_reason=END_GOAL, action_state="SUCCEEDED",
                    time_limit=60.0, robot_radius=0.2, person_radius=0.2, collisions=0, wall_duration=float(t[-1]) / 2)
    defaults.update(info)
    return EpisodeTrace(info=EpisodeInfo(**defaults), t=t, robot_pose=pose, robot_twist=twist,
                        person_ids=np.array([1]), people_xy=people_xy, people_v=people_v,
                        cmd_t=t.copy(), cmd=twist.copy())
