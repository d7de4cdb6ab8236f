#!/usr/bin/env python3
"""rostest of the leg_detector node: a person is found where the synthetic scan puts one, a scan of
NaNs and a scan whose beam count contradicts its angles give empty Detections and the node carries on,
and a bad parameter stops a second instance with a non-zero exit naming the key."""
import subprocess
import unittest

import numpy as np
import roslib.packages
import rospy
import rostest
from sensor_msgs.msg import LaserScan

from human_tracker.core.synthetic_scan import render_synthetic_scan
from human_tracker.msg import Detection, Detections

FRAME = "base_laser"
PERSON = (2.0, 0.5)


def scan_msg(scan):
    msg = LaserScan()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = FRAME
    msg.angle_min, msg.angle_max, msg.angle_increment = scan.angle_min, scan.angle_max, scan.angle_increment
    msg.range_min, msg.range_max = scan.range_min, scan.range_max
    msg.ranges = scan.ranges.astype(np.float32).tolist()
    return msg


def person_scan():
    x, y = PERSON
    return render_synthetic_scan(circles=[(x, y + 0.12, 0.06), (x, y - 0.12, 0.06)],
                                 segments=[(4.5, -3.0, 4.5, 3.0)], noise_std=0.005,
                                 rng=np.random.default_rng(2))


class LegDetectorNodeTest(unittest.TestCase):
    def setUp(self):
        self.received = []
        self.sub = rospy.Subscriber("legs", Detections, self.received.append, queue_size=20)
        self.pub = rospy.Publisher("scan", LaserScan, queue_size=5)
        deadline = rospy.Time.now() + rospy.Duration(20)
        while (self.pub.get_num_connections() == 0 or self.sub.get_num_connections() == 0) \
                and rospy.Time.now() < deadline:
            rospy.sleep(0.1)

    def tearDown(self):
        self.sub.unregister()
        self.pub.unregister()

    def exchange(self, msg, timeout=10.0):
        """Publish ``msg`` until the Detections answering it (same stamp) arrive; return them."""
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline:
            self.pub.publish(msg)
            rospy.sleep(0.2)
            for out in self.received:
                if out.header.stamp == msg.header.stamp:
                    return out
        self.fail(f"no Detections answered the scan stamped {msg.header.stamp.to_sec()}")

    def test_person_scan_gives_one_person_near_the_legs_in_the_scan_frame(self):
        out = self.exchange(scan_msg(person_scan()))
        self.assertEqual(out.header.frame_id, FRAME)
        self.assertEqual(len(out.detections), 1)
        det = out.detections[0]
        self.assertEqual(det.source, Detection.SOURCE_LIDAR)
        # Leg centres, not the visible arcs' centroids (~5 cm nearer the laser).
        self.assertLess(np.hypot(det.position.x - PERSON[0], det.position.y - PERSON[1]), 0.03)
        self.assertGreater(det.confidence, 0.9)
        self.assertEqual(len(det.covariance), 4)

    def test_nan_scan_gives_empty_detections_and_the_node_survives(self):
        scan = person_scan()
        nan = scan_msg(scan)
        nan.ranges = [float("nan")] * len(nan.ranges)
        self.assertEqual(len(self.exchange(nan).detections), 0)
        self.assertEqual(len(self.exchange(scan_msg(scan)).detections), 1)

    def test_scan_with_ranges_not_matching_its_angles_gives_empty_detections(self):
        scan = person_scan()
        bad = scan_msg(scan)
        bad.ranges = bad.ranges[:500]
        self.assertEqual(len(self.exchange(bad).detections), 0)
        empty = scan_msg(scan)
        empty.ranges = []
        self.assertEqual(len(self.exchange(empty).detections), 0)
        self.assertEqual(len(self.exchange(scan_msg(scan)).detections), 1)

    def test_bad_parameter_stops_the_node_naming_it(self):
        # The first hit is the devel-space relay (rosrun would prompt when several workspaces overlay).
        node = roslib.packages.find_node("human_tracker", "leg_detector")[0]
        proc = subprocess.run([node, "__name:=bad_leg_detector", "_cluster_distance:=-1.0"],
                              capture_output=True, text=True, timeout=30)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("cluster_distance", proc.stdout + proc.stderr)


if __name__ == "__main__":
    rospy.init_node("leg_detector_rostest")
    rostest.rosrun("human_tracker", "leg_detector_rostest", LegDetectorNodeTest)
