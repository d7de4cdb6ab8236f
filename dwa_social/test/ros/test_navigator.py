#!/usr/bin/env python3
"""rostest: the navigator drives the fake robot to a goal through the move_base action (publishing
~cmd_latency, scan stamp -> cmd_vel, for its commands), its watchdog stops the robot when odom stops, and
a person standing on the goal makes it wait (not abort after planner_patience) until the person leaves;
when the people stop coming (the tracker fell silent) it stops, and drives on when they come back."""
import argparse
import math
import sys
import threading
import time
import unittest
from typing import List, Tuple

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, Float64

from human_tracker.msg import People, Person


def make_goal(x: float, y: float, yaw: float) -> MoveBaseGoal:
    """MoveBaseGoal at (x, y, yaw) in ``map`` (m, m, rad)."""
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = "map"
    goal.target_pose.header.stamp = rospy.Time.now()
    goal.target_pose.pose.position.x = x
    goal.target_pose.pose.position.y = y
    goal.target_pose.pose.orientation.z = math.sin(yaw / 2.0)
    goal.target_pose.pose.orientation.w = math.cos(yaw / 2.0)
    return goal


class NavigatorTest(unittest.TestCase):
    """The tests share one navigator and fake robot (run in name order)."""

    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("test_navigator")
        cls.lock = threading.Lock()
        cls.pose: Tuple[float, float, float] = (math.nan, math.nan, math.nan)
        cls.cmds: List[Tuple[float, float, float]] = []  # (wall time s, v, w)
        cls.latencies: List[float] = []  # s, ~cmd_latency
        rospy.Subscriber("odom", Odometry, cls.on_odom, queue_size=10)
        rospy.Subscriber("navigator/cmd_latency", Float64, cls.on_latency, queue_size=50)
        rospy.Subscriber("cmd_vel", Twist, cls.on_cmd, queue_size=50)
        cls.stop_odom = rospy.Publisher("fake_robot/stop_odom", Bool, queue_size=1, latch=True)
        cls.people_pub = rospy.Publisher("people", People, queue_size=5)
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        if not cls.client.wait_for_server(rospy.Duration(20.0)):
            raise RuntimeError("move_base action server did not come up")

    @classmethod
    def on_odom(cls, msg: Odometry) -> None:
        """Robot pose from odom (odom = map here)."""
        q = msg.pose.pose.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        with cls.lock:
            cls.pose = (msg.pose.pose.position.x, msg.pose.pose.position.y, yaw)

    @classmethod
    def on_cmd(cls, msg: Twist) -> None:
        """Record every command with its wall-clock arrival time."""
        with cls.lock:
            cls.cmds.append((time.time(), msg.linear.x, msg.angular.z))

    @classmethod
    def on_latency(cls, msg: Float64) -> None:
        """Record every ~cmd_latency value (s)."""
        with cls.lock:
            cls.latencies.append(msg.data)

    def test_a_reaches_goal_around_the_box_through_the_action(self) -> None:
        goal = make_goal(4.5, 2.0, math.pi / 2)
        with self.lock:
            self.latencies.clear()
        started = time.time()
        self.client.send_goal(goal)
        finished = self.client.wait_for_result(rospy.Duration(45.0))
        ended = time.time()
        self.assertTrue(finished, "no result within 45 s")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        # ~cmd_latency: one value per planned command, from the scan stamp in the local costmap to the
        # publication (the fake robot scans at 10 Hz, the local costmap updates at 5 Hz)
        with self.lock:
            latencies = list(self.latencies)
        self.assertGreater(len(latencies), 10, "~cmd_latency not published while the goal ran")
        self.assertTrue(all(math.isfinite(d) and d >= 0.0 for d in latencies), f"bad latencies: {latencies[:10]}")
        self.assertLess(max(latencies), 2.0, "scan -> cmd_vel latency beyond any costmap/scan period")
        # cmd_vel comes at smoothing_frequency (20 Hz in navigator.test), twice the 10 Hz control rate: the ramp
        with self.lock:
            rate = sum(1 for (t, _, _) in self.cmds if started <= t <= ended) / max(ended - started, 1e-3)
        self.assertGreater(rate, 15.0, f"cmd_vel at {rate:.1f} Hz, not at smoothing_frequency (20 Hz)")
        with self.lock:
            x, y, yaw = self.pose
        self.assertLess(math.hypot(x - 4.5, y - 2.0), 0.25, f"ended at ({x:.2f}, {y:.2f})")
        self.assertLess(abs(math.remainder(yaw - math.pi / 2, 2 * math.pi)), 0.3)

    def test_b_watchdog_stops_the_robot_when_odom_stops(self) -> None:
        self.client.send_goal(make_goal(1.0, 4.5, 0.0))
        deadline = time.time() + 15.0
        moving = False
        while time.time() < deadline and not moving:
            time.sleep(0.1)
            with self.lock:
                moving = any(abs(v) > 0.05 for (_, v, _) in self.cmds[-5:])
        self.assertTrue(moving, "the robot never started towards the second goal")
        self.stop_odom.publish(Bool(data=True))
        stopped_at = time.time()
        time.sleep(0.5 + 1.5)  # odom_timeout (0.5 s) + margin
        with self.lock:
            late = [(t, v, w) for (t, v, w) in self.cmds if t > stopped_at + 1.0]
        self.assertGreater(len(late), 3, "navigator stopped publishing cmd_vel instead of commanding zero")
        self.assertTrue(all(v == 0.0 and w == 0.0 for (_, v, w) in late), f"still driving on stale odom: {late[:5]}")
        self.stop_odom.publish(Bool(data=False))
        self.client.cancel_all_goals()
        self.client.wait_for_result(rospy.Duration(5.0))

    def publish_people(self, positions: List[Tuple[float, float]], seconds: float) -> None:
        """Standing people at ``positions`` (map = odom here) at 10 Hz for ``seconds`` (wall)."""
        end = time.time() + seconds
        while time.time() < end:
            msg = People()
            msg.header.frame_id = "map"
            msg.header.stamp = rospy.Time.now()
            for k, (x, y) in enumerate(positions):
                p = Person(id=k + 1, confidence=1.0, is_static=True)
                p.position.x, p.position.y = x, y
                msg.people.append(p)
            self.people_pub.publish(msg)
            time.sleep(0.1)

    def test_c_person_on_the_goal_means_waiting_then_the_goal(self) -> None:
        # A person stands on the goal: the global planner cannot plan onto their body. The navigator must
        # neither abort after planner_patience (5 s) nor drive at the person; once they leave it goes.
        goal = (2.5, 4.0)
        self.publish_people([goal], 1.0)
        with self.lock:
            self.cmds.clear()
        self.client.send_goal(make_goal(goal[0], goal[1], 0.0))
        self.publish_people([goal], 8.0)
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE,
                         f"not waiting: {self.client.get_goal_status_text()}")
        with self.lock:
            x, y, _ = self.pose
        self.assertGreater(math.hypot(x - goal[0], y - goal[1]), 0.25 + 0.2, "drove into the person on the goal")
        # the person has left; the tracker goes on publishing (nobody) as the fusion node does at >= 5 Hz
        deadline = time.time() + 40.0
        finished = False
        while not finished and time.time() < deadline:
            self.publish_people([], 0.5)
            finished = self.client.get_state() not in (GoalStatus.ACTIVE, GoalStatus.PENDING)
        self.assertTrue(finished, "no result within 40 s after the person left")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())


    def test_d_people_watchdog_stops_the_robot_when_the_tracker_falls_silent(self) -> None:
        # People (nobody) flow at 10 Hz while the robot drives; then they stop: within
        # people_watchdog_timeout (0.5 s) + a control period the commands are zero; when they resume the
        # robot drives on to the goal.
        self.client.send_goal(make_goal(1.0, 4.5, 0.0))
        deadline = time.time() + 15.0
        moving = False
        while time.time() < deadline and not moving:
            self.publish_people([], 0.2)
            with self.lock:
                moving = any(abs(v) > 0.05 for (_, v, _) in self.cmds[-5:])
        self.assertTrue(moving, "the robot never started towards the goal")
        silent_from = time.time()
        time.sleep(1.5)
        with self.lock:
            late = [(t, v, w) for (t, v, w) in self.cmds if t > silent_from + 0.5 + 0.3]
        self.assertGreater(len(late), 3, "navigator stopped publishing cmd_vel instead of commanding zero")
        self.assertTrue(all(v == 0.0 and w == 0.0 for (_, v, w) in late), f"driving blind to people: {late[:5]}")
        deadline = time.time() + 40.0
        finished = False
        while not finished and time.time() < deadline:
            self.publish_people([], 0.5)
            finished = self.client.get_state() not in (GoalStatus.ACTIVE, GoalStatus.PENDING)
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())


if __name__ == "__main__":
    argparse.ArgumentParser(description=__doc__).parse_known_args(rospy.myargv()[1:])
    rostest.rosrun("dwa_social", "test_navigator", NavigatorTest, sys.argv)
