#!/usr/bin/env python3
"""rostest: the simulator publishes clock/scan/odom/tf/camera/map at the configured rates and drives on cmd_vel."""
import math
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from human_tracker.msg import Detections, People
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

WINDOW = 4.0           # s of simulated time to record
REAL_TIME_FACTOR = 4.0  # as set in simulator_rates.test


class Recorder:
    """Collects header stamps (simulated seconds) per topic."""

    def __init__(self):
        self.lock = threading.Lock()
        self.stamps = {k: [] for k in ("clock", "scan", "odom", "tf", "people", "camera")}
        self.last = {}
        rospy.Subscriber("/clock", Clock, lambda m: self.add("clock", m.clock.to_sec(), m))
        rospy.Subscriber("/scan", LaserScan, lambda m: self.add("scan", m.header.stamp.to_sec(), m))
        rospy.Subscriber("/odom", Odometry, lambda m: self.add("odom", m.header.stamp.to_sec(), m))
        rospy.Subscriber("/sim/people", People, lambda m: self.add("people", m.header.stamp.to_sec(), m))
        rospy.Subscriber("/camera_people", Detections, lambda m: self.add("camera", m.header.stamp.to_sec(), m))
        rospy.Subscriber("/tf", TFMessage, self.on_tf)

    def add(self, key, t, msg):
        with self.lock:
            self.stamps[key].append(t)
            self.last[key] = msg

    def on_tf(self, msg):
        for tr in msg.transforms:
            if tr.child_frame_id == "base_link":
                self.add("tf", tr.header.stamp.to_sec(), tr)

    def rate(self, key, t0, t1):
        with self.lock:
            s = np.array(self.stamps[key])
        s = s[(s >= t0) & (s < t1)]
        return len(s) / (t1 - t0)


class TestSimulator(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("simulator_rates_test")
        cls.rec = Recorder()
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=10)
        deadline = time.monotonic() + 20.0
        while not cls.rec.stamps["clock"] and time.monotonic() < deadline:
            time.sleep(0.05)

    def wait_sim(self, t_target, wall_timeout=30.0):
        deadline = time.monotonic() + wall_timeout
        while rospy.Time.now().to_sec() < t_target:
            self.assertLess(time.monotonic(), deadline, "simulated time did not advance")
            time.sleep(0.01)

    def test_1_topics_at_configured_rates_and_real_time_factor(self):
        self.assertTrue(self.rec.stamps["clock"], "no /clock")
        t0 = rospy.Time.now().to_sec() + 0.5
        self.wait_sim(t0)
        wall0 = time.monotonic()
        self.wait_sim(t0 + WINDOW)
        wall = time.monotonic() - wall0
        self.assertAlmostEqual(self.rec.rate("scan", t0, t0 + WINDOW), 10.0, delta=0.6)
        self.assertAlmostEqual(self.rec.rate("odom", t0, t0 + WINDOW), 20.0, delta=1.0)
        self.assertAlmostEqual(self.rec.rate("tf", t0, t0 + WINDOW), 20.0, delta=1.0)
        self.assertAlmostEqual(self.rec.rate("clock", t0, t0 + WINDOW), 20.0, delta=1.0)
        self.assertAlmostEqual(self.rec.rate("people", t0, t0 + WINDOW), 20.0, delta=1.0)
        self.assertAlmostEqual(self.rec.rate("camera", t0, t0 + WINDOW), 10.0, delta=0.6)
        self.assertGreater(WINDOW / wall, REAL_TIME_FACTOR * 0.6, "slower than the real-time factor")
        self.assertLess(WINDOW / wall, REAL_TIME_FACTOR * 1.5, "real-time factor not respected")
        scan = self.rec.last["scan"]
        self.assertEqual(scan.header.frame_id, "laser")
        self.assertEqual(len(scan.ranges), 450)
        self.assertEqual(self.rec.last["camera"].header.frame_id, "camera_color_optical_frame")
        self.assertEqual([p.id for p in self.rec.last["people"].people], [1])

    def test_2_static_tf_and_latched_map(self):
        for parent, child in (("base_link", "laser"), ("base_link", "camera_color_optical_frame"),
                              ("map", "base_link")):
            tr = self.tf_buffer.lookup_transform(parent, child, rospy.Time(0), rospy.Duration(5.0))
            self.assertTrue(math.isfinite(tr.transform.translation.x))
        grid = rospy.wait_for_message("/map", OccupancyGrid, timeout=10.0)
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
        self.assertGreater(sum(1 for v in grid.data if v == 100), 100)

    def test_3_robot_drives_when_commanded_and_ignores_nan(self):
        start = self.rec.last["odom"].pose.pose.position.x
        t0 = rospy.Time.now().to_sec()
        twist = Twist()
        twist.linear.x = 0.4
        nan = Twist()
        nan.linear.x = float("nan")
        deadline = time.monotonic() + 20.0
        k = 0
        while rospy.Time.now().to_sec() < t0 + 3.0 and time.monotonic() < deadline:
            self.cmd.publish(nan if k % 5 == 4 else twist)
            k += 1
            time.sleep(0.02)
        odom = self.rec.last["odom"]
        moved = odom.pose.pose.position.x - start
        self.assertTrue(math.isfinite(moved))
        self.assertGreater(moved, 0.8)           # ~0.4 m/s for 3 s minus the acceleration ramp
        self.assertLess(moved, 1.4)
        self.assertAlmostEqual(odom.twist.twist.linear.x, 0.4, delta=0.05)


if __name__ == "__main__":
    rostest.rosrun("social_sim", "simulator_rates", TestSimulator)
