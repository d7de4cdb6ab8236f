#!/usr/bin/env python3
"""rostest: the navigator's pose lookups accept a static (zero-stamp) robot transform, and a goal with
an empty frame_id is taken in the global costmap frame with a warning naming that frame."""
import math
import sys
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from rosgraph_msgs.msg import Log


def goal_at(x: float, y: float, yaw: float, frame: str) -> MoveBaseGoal:
    """MoveBaseGoal at (x, y, yaw) (m, m, rad) in ``frame`` ("" = no frame)."""
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = frame
    goal.target_pose.header.stamp = rospy.Time.now()
    goal.target_pose.pose.position.x = x
    goal.target_pose.pose.position.y = y
    goal.target_pose.pose.orientation.z = math.sin(yaw / 2.0)
    goal.target_pose.pose.orientation.w = math.cos(yaw / 2.0)
    return goal


class NavigatorStaticTfTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("test_navigator_static_tf")
        cls.lock = threading.Lock()
        cls.logs = []
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        if not cls.client.wait_for_server(rospy.Duration(20.0)):
            raise RuntimeError("move_base action server did not come up")
        # The navigator's own /rosout publisher (it is up once the action server is).
        sub = rospy.Subscriber("/rosout", Log, cls.on_log, queue_size=100)
        end = time.time() + 10.0
        while sub.get_num_connections() < 2 and time.time() < end:  # fake_robot, navigator (and rosout)
            time.sleep(0.1)

    @classmethod
    def on_log(cls, msg: Log) -> None:
        if msg.name == "/navigator":
            with cls.lock:
                cls.logs.append(msg.msg)

    def run_goal(self, goal: MoveBaseGoal) -> None:
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(25.0)), "no result within 25 s")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())

    def test_a_goal_at_the_static_pose_succeeds(self) -> None:
        # The robot stands at (1, 1, 0) in map, known only from /tf_static: both costmaps must accept
        # that pose (before the fix: "transform ... is 1.8e9 s old", no plan, aborted).
        self.run_goal(goal_at(1.0, 1.0, 0.0, "map"))

    def test_b_goal_with_empty_frame_is_taken_in_the_global_frame(self) -> None:
        self.run_goal(goal_at(1.0, 1.0, 0.0, ""))
        rospy.sleep(1.0)  # rosout_agg delivery
        with self.lock:
            logs = list(self.logs)
        self.assertTrue(any("empty frame_id" in m and "'map'" in m for m in logs),
                        f"no warning about the empty goal frame in the navigator's log: {logs[-10:]}")


if __name__ == "__main__":
    rostest.rosrun("dwa_social", "test_navigator_static_tf", NavigatorStaticTfTest, sys.argv)
