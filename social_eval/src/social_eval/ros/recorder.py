"""Episode recorder: sends the scenario's goal through the move_base action and records ground truth.

Subscribes ``/sim/people`` (human_tracker/People in map, every simulation step), ``odom``
(nav_msgs/Odometry), ``cmd_vel`` (geometry_msgs/Twist), ``/sim/robot_collisions`` (std_msgs/UInt32,
latched) and optionally a controller cycle-time topic (std_msgs/Float64, s); the robot's true pose is
TF ``map -> base_link`` at each people stamp (the simulator publishes both at the same step). The
episode ends when the action finishes, at the first contact (``stop_on_collision``), at the time limit
(simulated time after the goal) or at shutdown; the result is an
:class:`~social_eval.core.episode.EpisodeTrace`.

Node ``episode_recorder`` (private parameters): ``scenario`` (YAML path), ``seed``, ``social``,
``use_tracker``, ``output`` (.npz path), ``eval_config`` (config/social_eval.yaml), ``cycle_time_topic``
("" = none), ``tracked_topic`` (the tracker's human_tracker/People, any frame, transformed into map at
each stamp: which people the navigator was told about, for judging contacts; "" = none), ``latency_topic`` (std_msgs/Float64 scan -> cmd_vel latency, s; "" = none), ``server_timeout`` (wall s to wait for the action server). It exits when done, so as a
``required`` node it ends the launch.
"""
from __future__ import annotations

import math
import threading
import time
from pathlib import Path
from typing import List, Optional, Tuple

import actionlib
import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Float64, UInt32

from human_tracker.msg import People
from social_common.params import ParameterError
from social_common.rotation import quaternion_from_yaw, transform_points_2d, yaw_from_quaternion
from social_eval.core.episode import (END_ABORTED, END_COLLISION, END_GOAL, END_SHUTDOWN, END_TIME_LIMIT,
                                      EpisodeInfo, EpisodeTrace, PeopleTable, padded_people)
from social_eval.core.eval_params import EvalParams, load_eval_params

#: actionlib terminal state names.
STATE_NAMES = {getattr(GoalStatus, n): n for n in ("PENDING", "ACTIVE", "PREEMPTED", "SUCCEEDED", "ABORTED",
                                                      "REJECTED", "PREEMPTING", "RECALLING", "RECALLED", "LOST")}
#: Wall seconds between checks of the end conditions.
POLL_PERIOD = 0.02


class EpisodeRecorder:
    """Records one episode; construct after ``rospy.init_node``.

    Parameters
    ----------
    goal : tuple of float
        (x, y, yaw) in map.
    time_limit : float
        Simulated s allowed after the goal is sent.
    params : EvalParams
    cycle_time_topic : str
        std_msgs/Float64 topic of controller cycle durations (s), "" for none.
    latency_topic : str
        std_msgs/Float64 topic of scan -> cmd_vel latencies (s), "" for none.
    tracked_topic : str
        human_tracker/People topic of the tracker's output, "" for none.
    """

    def __init__(self, goal: Tuple[float, float, float], time_limit: float, params: EvalParams,
                 cycle_time_topic: str = "", latency_topic: str = "", tracked_topic: str = "") -> None:
        self.goal = tuple(float(g) for g in goal)
        self.time_limit = float(time_limit)
        self.params = params
        self._lock = threading.Lock()
        self._tf = tf2_ros.Buffer(rospy.Duration(30.0))
        self._tf_listener = tf2_ros.TransformListener(self._tf)
        self._t: List[float] = []
        self._pose: List[Tuple[float, float, float]] = []
        self._twist: List[Tuple[float, float]] = []
        self._people = PeopleTable()
        self._cmd_t: List[float] = []
        self._cmd: List[Tuple[float, float]] = []
        self._cycles: List[float] = []
        self._latencies: List[float] = []
        self._collision_times: List[float] = []
        self._tracked_t: List[float] = []
        self._tracked_xy: List[np.ndarray] = []
        self._collisions_at_start: Optional[int] = None
        self._collisions = 0
        self._last_twist = (0.0, 0.0)
        self._last_stamp = -math.inf
        self._subs = [
            rospy.Subscriber("/sim/people", People, self._on_people, queue_size=50),
            rospy.Subscriber("odom", Odometry, self._on_odom, queue_size=50),
            rospy.Subscriber("cmd_vel", Twist, self._on_cmd, queue_size=50),
            rospy.Subscriber("/sim/robot_collisions", UInt32, self._on_collisions, queue_size=10),
        ]
        if cycle_time_topic:
            self._subs.append(rospy.Subscriber(cycle_time_topic, Float64, self._on_cycle, queue_size=50))
        if latency_topic:
            self._subs.append(rospy.Subscriber(latency_topic, Float64, self._on_latency, queue_size=50))
        if tracked_topic:
            self._subs.append(rospy.Subscriber(tracked_topic, People, self._on_tracked, queue_size=50))
        self._client = actionlib.SimpleActionClient("move_base", MoveBaseAction)

    # --- callbacks ------------------------------------------------------------------------------
    def _on_odom(self, msg: Odometry) -> None:
        v, w = msg.twist.twist.linear.x, msg.twist.twist.angular.z
        if math.isfinite(v) and math.isfinite(w):
            self._last_twist = (v, w)

    def _on_cmd(self, msg: Twist) -> None:
        with self._lock:
            self._cmd_t.append(rospy.get_time())
            self._cmd.append((msg.linear.x, msg.angular.z))

    def _on_cycle(self, msg: Float64) -> None:
        with self._lock:
            self._cycles.append(float(msg.data))

    def _on_latency(self, msg: Float64) -> None:
        if math.isfinite(msg.data):
            with self._lock:
                self._latencies.append(float(msg.data))

    def _on_collisions(self, msg: UInt32) -> None:
        with self._lock:
            if self._collisions_at_start is None:
                self._collisions_at_start = int(msg.data)
            new = int(msg.data) - self._collisions_at_start
            if new > self._collisions:
                self._collision_times.extend([rospy.get_time()] * (new - self._collisions))
                self._collisions = new

    def _on_people(self, msg: People) -> None:
        stamp = msg.header.stamp.to_sec()
        if stamp < self._last_stamp:
            rospy.logwarn("episode_recorder: time went backwards (%.3f -> %.3f s); clearing the recording",
                          self._last_stamp, stamp)
            self._reset_samples()
        self._last_stamp = stamp
        try:
            tf = self._tf.lookup_transform("map", "base_link", msg.header.stamp, rospy.Duration(0.2))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as exc:
            rospy.logwarn_throttle(5.0, f"episode_recorder: no map -> base_link at {stamp:.2f} s, sample "
                                        f"skipped: {exc}")
            return
        if msg.header.frame_id not in ("map", "/map"):
            rospy.logwarn_throttle(5.0, f"episode_recorder: /sim/people in '{msg.header.frame_id}', expected "
                                        "map; sample skipped")
            return
        tr = tf.transform
        ids = [p.id for p in msg.people]
        xy = np.array([[p.position.x, p.position.y] for p in msg.people], dtype=float).reshape(-1, 2)
        v = np.array([[p.velocity.x, p.velocity.y] for p in msg.people], dtype=float).reshape(-1, 2)
        with self._lock:
            self._t.append(stamp)
            self._pose.append((tr.translation.x, tr.translation.y, yaw_from_quaternion(tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w)))
            self._twist.append(self._last_twist)
            self._people.append(ids, xy, v)

    def _on_tracked(self, msg: People) -> None:
        stamp = msg.header.stamp.to_sec()
        frame = msg.header.frame_id.lstrip("/")
        xy = np.array([[p.position.x, p.position.y] for p in msg.people], dtype=float).reshape(-1, 2)
        if frame != "map" and len(xy):
            try:
                tf = self._tf.lookup_transform("map", frame, msg.header.stamp, rospy.Duration(0.2))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as exc:
                rospy.logwarn_throttle(5.0, f"episode_recorder: no map -> '{frame}' at {stamp:.2f} s, tracked "
                                            f"people not recorded: {exc}")
                return
            tr = tf.transform
            xy = transform_points_2d(xy, tr.translation.x, tr.translation.y,
                                     yaw_from_quaternion(tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w))
        with self._lock:
            self._tracked_t.append(stamp)
            self._tracked_xy.append(xy)

    def _reset_samples(self) -> None:
        with self._lock:
            self._t.clear()
            self._pose.clear()
            self._twist.clear()
            self._people = PeopleTable()
            self._tracked_t.clear()
            self._tracked_xy.clear()

    # --- episode ----------------------------------------------------------------------------------
    def wait_ready(self, timeout: float) -> bool:
        """Wait (wall s) for the action server and a running clock; False on timeout or shutdown."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if rospy.get_time() > 0.0 and self._client.wait_for_server(rospy.Duration(0.1)):
                return True
            time.sleep(0.05)
        return False

    def run(self) -> Tuple[float, float, str, str, float]:
        """Send the goal and wait for the end; returns (goal time, end time, end reason, action state,
        wall duration)."""
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = self.goal[0], self.goal[1]
        q = quaternion_from_yaw(self.goal[2])
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        start = rospy.get_time()
        wall0 = time.monotonic()
        self._client.send_goal(goal)
        reason = END_SHUTDOWN
        while not rospy.is_shutdown():
            state = self._client.get_state()
            if state == GoalStatus.SUCCEEDED:
                reason = END_GOAL
                break
            if state in (GoalStatus.ABORTED, GoalStatus.REJECTED, GoalStatus.LOST, GoalStatus.PREEMPTED,
                         GoalStatus.RECALLED):
                reason = END_ABORTED
                break
            with self._lock:
                collided = self._collisions > 0
            if collided and self.params.stop_on_collision:
                reason = END_COLLISION
                break
            if rospy.get_time() - start > self.time_limit:
                reason = END_TIME_LIMIT
                break
            time.sleep(POLL_PERIOD)
        end = rospy.get_time()
        wall = time.monotonic() - wall0
        state = STATE_NAMES.get(self._client.get_state(), "")
        if reason != END_GOAL and reason != END_ABORTED and not rospy.is_shutdown():
            self._client.cancel_all_goals()
        # The last people sample of the end time may still be in flight.
        time.sleep(0.1)
        return start, end, reason, state, wall

    def trace(self, info: EpisodeInfo) -> EpisodeTrace:
        """Everything recorded so far as a trace with ``info`` (collisions filled in)."""
        with self._lock:
            ids, people_xy, people_v = self._people.arrays()
            collisions = self._collisions
            return EpisodeTrace(
                info=EpisodeInfo(**{**info.__dict__, "collisions": collisions}),
                t=np.array(self._t, dtype=float), robot_pose=np.array(self._pose, dtype=float).reshape(-1, 3),
                robot_twist=np.array(self._twist, dtype=float).reshape(-1, 2), person_ids=ids,
                people_xy=people_xy, people_v=people_v, cmd_t=np.array(self._cmd_t, dtype=float),
                cmd=np.array(self._cmd, dtype=float).reshape(-1, 2),
                cycle_times=np.array(self._cycles, dtype=float),
                collision_times=np.array(self._collision_times, dtype=float),
                cmd_latencies=np.array(self._latencies, dtype=float),
                tracked_t=np.array(self._tracked_t, dtype=float), tracked_xy=padded_people(self._tracked_xy))


def record_episode(scenario_path: str, seed: int, social: bool, use_tracker: bool, params: EvalParams,
                   cycle_time_topic: str = "", server_timeout: float = 60.0,
                   latency_topic: str = "", tracked_topic: str = "") -> Optional[EpisodeTrace]:
    """Record one episode of the scenario in the running graph; None when the graph never got ready."""
    from social_sim.core.scenario import load_scenario  # ROS-free; imported here to keep the node light

    scenario = load_scenario(scenario_path)
    if scenario.robot_goal is None:
        raise ParameterError(f"{scenario_path}: robot.goal: the scenario has no goal to drive to")
    time_limit = params.time_limit if params.time_limit > 0.0 else scenario.time_limit
    recorder = EpisodeRecorder(scenario.robot_goal, time_limit, params, cycle_time_topic, latency_topic,
                               tracked_topic)
    if not recorder.wait_ready(server_timeout):
        rospy.logerr(f"episode_recorder: no move_base action server or no /clock within {server_timeout:.0f} s")
        return None
    start, end, reason, state, wall = recorder.run()
    info = EpisodeInfo(scenario=scenario.name, seed=int(seed if seed >= 0 else scenario.seed), social=social,
                       use_tracker=use_tracker, goal=tuple(scenario.robot_goal), goal_sent_time=start,
                       end_time=end, end_reason=reason, action_state=state, time_limit=time_limit,
                       robot_radius=scenario.robot.footprint_radius,
                       person_radius=scenario.robot.person_contact_radius, wall_duration=wall)
    return recorder.trace(info)


def main() -> None:
    """Entry point of the ``episode_recorder`` node."""
    rospy.init_node("episode_recorder")
    try:
        scenario = str(rospy.get_param("~scenario"))
        output = str(rospy.get_param("~output"))
        eval_config = str(rospy.get_param("~eval_config", ""))
        params = load_eval_params(eval_config) if eval_config else EvalParams()
        trace = record_episode(scenario, int(rospy.get_param("~seed", -1)), bool(rospy.get_param("~social", True)),
                               bool(rospy.get_param("~use_tracker", True)), params,
                               str(rospy.get_param("~cycle_time_topic", "")),
                               float(rospy.get_param("~server_timeout", 60.0)),
                               str(rospy.get_param("~latency_topic", "")),
                               str(rospy.get_param("~tracked_topic", "")))
    except KeyError as exc:
        rospy.logfatal(f"episode_recorder: missing private parameter {exc}")
        raise SystemExit(2)
    except (ParameterError, OSError, ValueError) as exc:
        rospy.logfatal(f"episode_recorder: {exc}")
        raise SystemExit(2)
    if trace is None:
        raise SystemExit(3)
    path = trace.save(Path(output))
    rospy.loginfo(f"episode_recorder: {trace.info.end_reason} after {trace.info.end_time - trace.info.goal_sent_time:.1f} s "
                  f"simulated ({len(trace.t)} samples), written to {path}")
    rospy.signal_shutdown("episode recorded")
