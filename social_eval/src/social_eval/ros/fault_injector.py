"""Fault injection in a running graph: kill one node mid-episode, watch the robot, wait for the restart.

Used by ``rosrun social_eval faults`` (``make faults``) and by ``test/ros/fault_injection.test``.
The graph is ``launch/sim_demo.launch fault_injection:=true`` (the sensor topics pass through
killable relays; the relays, leg_detector and fusion respawn). :class:`Monitor` records, from this
node, ``/clock`` (simulated vs wall time), every ``cmd_vel``, the robot's actual velocity (the
simulator's own odometry, before the relay) and every message on the watched topics;
:class:`GoalDriver` keeps the robot driving between the scenario's start and goal through the
``move_base`` action and records each goal's end with the action's status text;
:func:`run_case` kills one node (SIGINT, SIGKILL or ``rosnode kill``) while the robot drives and
measures the stop (:func:`social_eval.core.faults.analyse_stop`), the restart, the goal's fate and
whether every other node survived. All decisions use simulated time (the navigator's clock).
"""
from __future__ import annotations

import math
import os
import signal
import threading
import time
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import actionlib
import rosnode
import rospy
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import LaserScan

from human_tracker.msg import Detections, People
from social_eval.core.faults import CaseRun, Clock, FaultTarget, analyse_stop, first_after, is_zero, max_command_gap
from social_eval.ros.graph import node_pid, node_pids, unconnected_subscribers

#: Message type of every topic the monitor can watch.
TOPIC_TYPES = {"/odom": Odometry, "/scan": LaserScan, "/people": People, "/legs": Detections,
               "/camera_people": Detections}
#: The simulator's own odometry (the robot's actual velocity) in the fault-injection graph.
TRUTH_TOPIC = "/sim/raw/odom"


class Monitor:
    """Records what the fault cases are judged on (times: simulated s, with the wall clock)."""

    def __init__(self, topics: Sequence[str] = tuple(TOPIC_TYPES), truth_topic: str = TRUTH_TOPIC) -> None:
        self.lock = threading.Lock()
        self.clock_sim: List[float] = []
        self.clock_wall: List[float] = []
        self.cmds: List[Tuple[float, float, float]] = []
        self.velocity: List[Tuple[float, float, float]] = []
        self.recv: Dict[str, List[float]] = {t: [] for t in topics}
        self.stamps: Dict[str, List[float]] = {t: [] for t in topics}
        self.counts: Dict[str, List[int]] = {t: [] for t in topics}
        self._subs = [rospy.Subscriber("/clock", ClockMsg, self._on_clock, queue_size=50),
                      rospy.Subscriber("/cmd_vel", Twist, self._on_cmd, queue_size=50),
                      rospy.Subscriber(truth_topic, Odometry, self._on_truth, queue_size=50)]
        for topic in topics:
            self._subs.append(rospy.Subscriber(topic, TOPIC_TYPES[topic], self._on_topic, topic, queue_size=50,
                                               buff_size=2 ** 20))

    def _on_clock(self, msg: ClockMsg) -> None:
        with self.lock:
            self.clock_sim.append(msg.clock.to_sec())
            self.clock_wall.append(time.monotonic())

    def _on_cmd(self, msg: Twist) -> None:
        t = rospy.get_time()
        with self.lock:
            self.cmds.append((t, msg.linear.x, msg.angular.z))

    def _on_truth(self, msg: Odometry) -> None:
        with self.lock:
            self.velocity.append((msg.header.stamp.to_sec(), msg.twist.twist.linear.x, msg.twist.twist.angular.z))

    def _on_topic(self, msg, topic: str) -> None:
        t = rospy.get_time()
        n = len(msg.people) if hasattr(msg, "people") else len(getattr(msg, "detections", ()))
        with self.lock:
            self.recv[topic].append(t)
            self.stamps[topic].append(msg.header.stamp.to_sec())
            self.counts[topic].append(n)

    def clock(self) -> Clock:
        with self.lock:
            return Clock(list(self.clock_sim), list(self.clock_wall))

    def last(self, topic: str) -> float:
        with self.lock:
            return self.recv[topic][-1] if self.recv[topic] else -math.inf

    def driving(self, min_speed: float, for_s: float) -> bool:
        """The robot was commanded and actually moved faster than ``min_speed`` for the last ``for_s`` s."""
        now = rospy.get_time()
        with self.lock:
            cmds = [c for c in self.cmds if c[0] >= now - for_s]
            vel = [v for v in self.velocity if v[0] >= now - for_s]
        return (len(cmds) >= 3 and all(c[1] >= min_speed for c in cmds) and len(vel) >= 3
                and all(v[1] >= min_speed for v in vel))


class GoalDriver(threading.Thread):
    """Keeps a move_base goal active, alternating the scenario's start and goal; records every end."""

    def __init__(self, points: Sequence[Tuple[float, float, float]], goal_timeout: float = 300.0) -> None:
        super().__init__(daemon=True)
        self.points = list(points)
        self.goal_timeout = goal_timeout
        self.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.lock = threading.Lock()
        #: (simulated s, state name, status text) of every goal that ended
        self.ends: List[Tuple[float, str, str]] = []
        self.goals_sent = 0
        self._stop = threading.Event()

    def stop(self) -> None:
        self._stop.set()

    def run(self) -> None:
        while not rospy.is_shutdown() and not self.client.wait_for_server(rospy.Duration(1.0)):
            if self._stop.is_set():
                return
        k = 1
        while not rospy.is_shutdown() and not self._stop.is_set():
            x, y, yaw = self.points[k % len(self.points)]
            goal = MoveBaseGoal()
            goal.target_pose.header.frame_id = "map"
            goal.target_pose.header.stamp = rospy.Time.now()
            goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
            goal.target_pose.pose.orientation.z = math.sin(yaw / 2)
            goal.target_pose.pose.orientation.w = math.cos(yaw / 2)
            self.client.send_goal(goal)
            self.goals_sent += 1
            finished = False
            start = rospy.get_time()
            while not rospy.is_shutdown() and not self._stop.is_set():
                if self.client.wait_for_result(rospy.Duration(0.2)):
                    finished = True
                    break
                if rospy.get_time() - start > self.goal_timeout:
                    break
            if not finished:
                self.client.cancel_all_goals()
                if self._stop.is_set() or rospy.is_shutdown():
                    return
            state = self.client.get_state()
            name = {GoalStatus.SUCCEEDED: "succeeded", GoalStatus.ABORTED: "aborted",
                    GoalStatus.PREEMPTED: "preempted"}.get(state, f"state {state}") if finished else "timeout"
            with self.lock:
                self.ends.append((rospy.get_time(), name, self.client.get_goal_status_text()))
            k += 1

    def ends_between(self, t0: float, t1: float) -> List[Tuple[float, str, str]]:
        with self.lock:
            return [e for e in self.ends if t0 <= e[0] <= t1]


def kill(node: str, pid: int, method: str) -> None:
    """SIGINT / SIGKILL the process, or ask the node to shut down (``rosnode kill``)."""
    if method == "sigint":
        os.kill(pid, signal.SIGINT)
    elif method == "sigkill":
        os.kill(pid, signal.SIGKILL)
    elif method == "rosnode":
        rosnode.kill_nodes([node])
    else:
        raise ValueError(f"unknown kill method {method!r}")


def wait_for(predicate: Callable[[], bool], wall_timeout: float, period: float = 0.05) -> bool:
    """Poll until ``predicate()`` or the wall timeout; False on timeout or shutdown."""
    end = time.monotonic() + wall_timeout
    while time.monotonic() < end and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(period)
    return False


def sim_sleep(seconds: float, wall_timeout: float = 60.0) -> None:
    """Sleep ``seconds`` of simulated time (bounded in wall time)."""
    end = rospy.get_time() + seconds
    wait_for(lambda: rospy.get_time() >= end, wall_timeout)


def run_case(target: FaultTarget, method: str, monitor: Monitor, goals: GoalDriver, caller: str,
             bound: float = 0.2, drive_wait: float = 90.0, restart_wait: float = 30.0,
             resume_wait: float = 8.0, log: Callable[[str], None] = rospy.loginfo) -> CaseRun:
    """Kill ``target.node`` with ``method`` while the robot drives; see the module docstring.

    ``drive_wait``: wall s to wait for the robot to drive (the kill happens anyway after it);
    ``restart_wait``: wall s for the respawned node and its output; ``resume_wait``: simulated s after
    the output is back for the robot to drive again (or the goal to end).
    """
    if not wait_for(lambda: monitor.driving(0.15, 1.0) and monitor.last(target.node_topic) > rospy.get_time() - 1.0,
                    drive_wait):
        log(f"faults: {target.case}: the robot is not driving after {drive_wait:.0f} s; killing anyway")
    before = node_pids(caller, exclude=(caller,))
    pid = before.get(target.node)
    if pid is None:
        raise RuntimeError(f"{target.node} is not running (nodes: {sorted(before)})")
    timeout = float(rospy.get_param(f"/navigator/{target.watchdog_param}", 0.5)) if target.watchdog_param else 0.5
    tracker_case = "/people" in (target.input_topic, target.node_topic)  # the tracker restarts or loses input
    with monitor.lock:
        tracks_before = monitor.counts["/people"][-1] if tracker_case and monitor.counts.get("/people") else 0
    t_kill, w_kill = rospy.get_time(), time.monotonic()
    kill(target.node, pid, method)
    log(f"faults: {target.case}: {method} {target.node} (pid {pid}) at t={t_kill:.2f} s")
    new_pid: List[Optional[int]] = [None]

    def restarted() -> bool:
        p = node_pid(target.node, caller)
        if p is not None and p != pid:
            new_pid[0] = p
            return True
        return False
    ok = wait_for(restarted, restart_wait, period=0.1)
    restart_wall = time.monotonic() - w_kill if ok else math.nan
    restart_sim = rospy.get_time() - t_kill if ok else math.nan
    # the node's output back: a message received after the restart
    t_restart = rospy.get_time()
    wait_for(lambda: monitor.last(target.node_topic) >= t_restart, restart_wait)
    with monitor.lock:
        back = first_after(monitor.recv[target.node_topic], t_restart)
    # the goal: drives again (the input back, a moving command after it), or ended meanwhile
    input_topic = target.input_topic or target.node_topic
    t_input_back = [math.nan]

    def settled() -> bool:
        with monitor.lock:
            t_in = first_after(monitor.recv[input_topic], t_restart)
            moving = math.isfinite(t_in) and any(c[0] > t_in and not is_zero(c[1], c[2]) for c in monitor.cmds[-40:])
        t_input_back[0] = t_in
        return moving or bool(goals.ends_between(t_kill, rospy.get_time()))
    end_sim = (back if math.isfinite(back) else rospy.get_time()) + resume_wait
    wait_for(lambda: settled() or rospy.get_time() > end_sim, restart_wait + 3.0 * resume_wait)
    ends = goals.ends_between(t_kill, rospy.get_time())
    if ends:
        _, state, text = ends[0]
        goal = f"aborted: {text}" if state == "aborted" else state
    elif settled():
        goal = "resumed"
    else:
        goal = "active"
    sim_sleep(0.5)
    with monitor.lock:
        recv = list(monitor.recv[input_topic])
        stamps = list(monitor.stamps[input_topic])
        cmds = list(monitor.cmds)
        velocity = list(monitor.velocity)
    stop = analyse_stop(t_kill, recv, stamps, target.stamp_based, timeout, cmds, velocity, monitor.clock(), bound,
                        end_sim=rospy.get_time())
    tracks_back = math.nan
    if tracks_before > 0:  # the tracker's recovery
        def tracked() -> bool:
            with monitor.lock:
                return any(t > t_restart and n > 0 for t, n in zip(monitor.recv["/people"], monitor.counts["/people"]))
        t_wait = rospy.get_time() + resume_wait
        wait_for(lambda: tracked() or rospy.get_time() > t_wait, 3.0 * resume_wait)
        with monitor.lock:
            after = [t for t, n in zip(monitor.recv["/people"], monitor.counts["/people"]) if t > t_restart and n > 0]
        tracks_back = after[0] if after else math.nan
    # every subscriber of the restarted node's output connected to it again (a subscriber that silently
    # stays without the new publisher would starve for good)
    unconnected: List[str] = []

    def all_connected() -> bool:
        unconnected[:] = unconnected_subscribers(target.node_topic, target.node, caller)
        return not unconnected
    wait_for(all_connected, 5.0, period=0.5)
    after_pids = node_pids(caller, exclude=(caller,))
    dead = sorted(n for n, p in before.items() if n != target.node and (after_pids.get(n) is None or after_pids[n] != p))
    w0, w1 = t_kill - 0.5, (stop.stop_sim if math.isfinite(stop.stop_sim) else t_kill + 2.0) + 0.5
    window = {"cmd_vel": [c for c in cmds if w0 <= c[0] <= w1],
              "input": [(t, st) for t, st in zip(recv, stamps) if w0 <= t <= w1]}
    run = CaseRun(target.case, target.node, method, stop, restart_wall, restart_sim, back, goal, not dead, dead,
                  tracks_before, tracks_back, target.expect_stop, window, unconnected,
                  max_command_gap(cmds, stop.stale_sim - bound, stop.stale_sim + 2 * bound))
    log(f"faults: {target.case} {method}: stale={stop.stale} stop latency {stop.stop_latency_sim:.3f} s sim / "
        f"{stop.stop_latency_wall:.3f} s wall (loss -> stop {stop.loss_to_stop_sim:.3f} s), moving after deadline "
        f"{stop.moving_after_deadline}, restart {restart_wall:.2f} s wall, goal {goal}, dead {dead or 'none'}, "
        f"not reconnected to it: {unconnected or 'none'}")
    return run
