"""What one episode recorded: ground-truth robot and people tracks, commands, collisions, the outcome.

All times are simulated seconds (ROS time under /use_sim_time); all positions are in ``map`` (m).
An :class:`EpisodeTrace` is saved as one ``.npz`` (arrays) with its metadata as a JSON string, so a
runner can compute metrics in another process than the recorder.
"""
from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

#: How an episode ended (``EpisodeInfo.end_reason``).
END_GOAL = "goal"              # the move_base action succeeded
END_ABORTED = "aborted"        # the navigator gave up (ABORTED / REJECTED)
END_COLLISION = "collision"    # /sim/robot_collisions went up (and stop_on_collision)
END_TIME_LIMIT = "time_limit"  # the time limit passed
END_SHUTDOWN = "shutdown"      # the graph went down before any of the above


@dataclass(frozen=True)
class EpisodeInfo:
    """Metadata of an episode.

    Attributes
    ----------
    scenario : str
        Scenario name (file stem).
    seed : int
    social : bool
        Whether the social layer was enabled in both costmaps.
    use_tracker : bool
        True: the social layer saw the fusion tracker's people; False: ground truth.
    goal : tuple of float
        (x, y, yaw) in map, m and rad.
    goal_sent_time : float
        s, when the goal was sent through the move_base action.
    end_time : float
        s, simulated time at the end.
    end_reason : str
        One of the END_* constants.
    action_state : str
        Final actionlib state name ("SUCCEEDED", "ABORTED", ... or "" when none arrived).
    time_limit : float
        s after goal_sent_time the episode was allowed.
    robot_radius, person_radius : float
        m, from the scenario (robot footprint, the simulator's person contact radius).
    collisions : int
        Contact onsets reported by the simulator during the episode.
    wall_duration : float
        s of wall-clock time from the goal to the end (for the real-time factor).
    """

    scenario: str
    seed: int
    social: bool
    use_tracker: bool
    goal: Tuple[float, float, float]
    goal_sent_time: float
    end_time: float
    end_reason: str
    action_state: str = ""
    time_limit: float = 60.0
    robot_radius: float = 0.2
    person_radius: float = 0.2
    collisions: int = 0
    wall_duration: float = float("nan")


@dataclass
class EpisodeTrace:
    """Time series of an episode.

    Attributes
    ----------
    info : EpisodeInfo
    t : np.ndarray, shape (T,)
        s, stamps of the ground-truth samples (one per /sim/people message).
    robot_pose : np.ndarray, shape (T, 3)
        x, y (m), yaw (rad) of base_link in map at ``t``.
    robot_twist : np.ndarray, shape (T, 2)
        v (m/s), omega (rad/s) from /odom nearest before ``t``.
    person_ids : np.ndarray, shape (P,)
        Ground-truth ids, column order of the people arrays.
    people_xy, people_v : np.ndarray, shape (T, P, 2)
        Position (m) and velocity (m/s) in map; NaN where a person was absent.
    cmd_t : np.ndarray, shape (C,)
        s, receive times of the cmd_vel messages.
    cmd : np.ndarray, shape (C, 2)
        Commanded v (m/s), omega (rad/s).
    cycle_times : np.ndarray, shape (K,)
        s, controller cycle durations if the navigator reports them (else empty).
    collision_times : np.ndarray, shape (N,)
        s, when the simulator's contact count went up.
    cmd_latencies : np.ndarray, shape (L,)
        s, scan -> cmd_vel latency of each planned command (the navigator's ``~cmd_latency``: stamp of
        the newest scan in the local costmap to the publication of the command computed from it);
        empty when the navigator does not report it (older traces load with it empty).
    tracked_t : np.ndarray, shape (M,)
        s, stamps of the tracker's People messages (what the navigator was told), when recorded.
    tracked_xy : np.ndarray, shape (M, K, 2)
        Their people in map (m), NaN-padded to the largest count K; empty when the tracker was not
        recorded (ground-truth-fed episodes, older traces).
    """

    info: EpisodeInfo
    t: np.ndarray
    robot_pose: np.ndarray
    robot_twist: np.ndarray
    person_ids: np.ndarray
    people_xy: np.ndarray
    people_v: np.ndarray
    cmd_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    cmd: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    cycle_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    collision_times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    cmd_latencies: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tracked_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    tracked_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 2)))

    def save(self, path: Union[str, Path]) -> Path:
        """Write one .npz (the metadata as JSON inside); returns the path written."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "wb") as stream:
            np.savez_compressed(stream, info=np.array(json.dumps(asdict(self.info))), t=self.t,
                                robot_pose=self.robot_pose, robot_twist=self.robot_twist,
                                person_ids=self.person_ids, people_xy=self.people_xy,
                                people_v=self.people_v, cmd_t=self.cmd_t, cmd=self.cmd,
                                cycle_times=self.cycle_times, collision_times=self.collision_times,
                                cmd_latencies=self.cmd_latencies, tracked_t=self.tracked_t,
                                tracked_xy=self.tracked_xy)
        return path

    @classmethod
    def load(cls, path: Union[str, Path]) -> "EpisodeTrace":
        """Read a trace written by :meth:`save`; raises ValueError naming the file when malformed."""
        try:
            with np.load(Path(path), allow_pickle=False) as data:
                raw: Dict[str, Any] = json.loads(str(data["info"]))
                raw["goal"] = tuple(raw["goal"])
                info = EpisodeInfo(**raw)
                arrays = {k: data[k] for k in ("t", "robot_pose", "robot_twist", "person_ids", "people_xy",
                                               "people_v", "cmd_t", "cmd", "cycle_times", "collision_times")}
                arrays["cmd_latencies"] = data["cmd_latencies"] if "cmd_latencies" in data.files else np.zeros(0)
                arrays["tracked_t"] = data["tracked_t"] if "tracked_t" in data.files else np.zeros(0)
                arrays["tracked_xy"] = data["tracked_xy"] if "tracked_xy" in data.files else np.zeros((0, 0, 2))
        except (OSError, KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"{path}: not an episode trace: {exc}") from None
        return cls(info=info, **arrays)


class PeopleTable:
    """Collects people snapshots with changing membership into (T, P, 2) arrays keyed by id."""

    def __init__(self) -> None:
        self._rows: List[Dict[int, Tuple[float, float, float, float]]] = []

    def append(self, ids: Sequence[int], xy: np.ndarray, v: np.ndarray) -> None:
        """One snapshot: ids (P,), positions (P, 2) m, velocities (P, 2) m/s."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        v = np.asarray(v, dtype=float).reshape(-1, 2)
        self._rows.append({int(i): (p[0], p[1], u[0], u[1]) for i, p, u in zip(ids, xy, v)})

    def __len__(self) -> int:
        return len(self._rows)

    def arrays(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(ids (P,), people_xy (T, P, 2), people_v (T, P, 2)); NaN where someone was absent."""
        ids = sorted({i for row in self._rows for i in row})
        column = {i: k for k, i in enumerate(ids)}
        data = np.full((len(self._rows), len(ids), 4), np.nan)
        for r, row in enumerate(self._rows):
            for i, values in row.items():
                data[r, column[i]] = values
        return np.array(ids, dtype=int), data[..., :2], data[..., 2:]


def padded_people(rows: Sequence[np.ndarray]) -> np.ndarray:
    """(M, K, 2) from M arrays of (k_i, 2) positions, NaN-padded to K = max k_i."""
    k = max((len(r) for r in rows), default=0)
    out = np.full((len(rows), k, 2), np.nan)
    for i, r in enumerate(rows):
        r = np.asarray(r, dtype=float).reshape(-1, 2)
        out[i, :len(r)] = r
    return out


def empty_people(t_count: int) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Arrays for an episode without people."""
    return np.zeros(0, dtype=int), np.zeros((t_count, 0, 2)), np.zeros((t_count, 0, 2))


def goal_distance(trace: EpisodeTrace) -> Optional[float]:
    """Distance (m) of the last robot position from the goal, None without samples."""
    if len(trace.t) == 0:
        return None
    gx, gy = trace.info.goal[:2]
    x, y = trace.robot_pose[-1, :2]
    return float(np.hypot(x - gx, y - gy))
