#!/usr/bin/env python3
"""rostest: costmap_node takes the robot pose from a static (/tf_static, zero-stamp) transform, as
Costmap2DROS does, and still refuses a non-static one older than transform_tolerance."""
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PolygonStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid
from tf2_msgs.msg import TFMessage


def transform(parent: str, child: str, x: float, y: float, stamp: rospy.Time) -> TransformStamped:
    """Planar translation parent -> child (m) at ``stamp``."""
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x = x
    t.transform.translation.y = y
    t.transform.rotation.w = 1.0
    return t


class CostmapStaticTfTest(unittest.TestCase):
    def setUp(self) -> None:
        self.lock = threading.Lock()
        self.grids = {"costmap_static": 0, "costmap_old": 0}
        self.footprint = None
        rospy.Subscriber("/costmap_static/costmap", OccupancyGrid, self._on_grid, "costmap_static")
        rospy.Subscriber("/costmap_old/costmap", OccupancyGrid, self._on_grid, "costmap_old")
        rospy.Subscriber("/costmap_static/footprint", PolygonStamped, self._on_footprint)
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=10)

    def _on_grid(self, _msg: OccupancyGrid, name: str) -> None:
        with self.lock:
            self.grids[name] += 1

    def _on_footprint(self, msg: PolygonStamped) -> None:
        with self.lock:
            self.footprint = msg

    def test_static_pose_accepted_old_pose_refused(self) -> None:
        # Stamped now, but a static transform: tf2 returns it with stamp 0 (valid at all times).
        self.static_tf.sendTransform(transform("map", "base_link", 1.5, 1.0, rospy.Time.now()))
        end = time.time() + 8.0
        while time.time() < end:
            # The non-static transform keeps arriving, always 3 s old (> transform_tolerance 0.3 s).
            self.tf_pub.publish(TFMessage([transform("map", "old_base", 1.5, 1.0,
                                                     rospy.Time.now() - rospy.Duration(3.0))]))
            with self.lock:
                if self.grids["costmap_static"] > 0 and self.footprint is not None and time.time() > end - 4.0:
                    break
            time.sleep(0.1)
        with self.lock:
            static_grids, old_grids, fp = self.grids["costmap_static"], self.grids["costmap_old"], self.footprint
        self.assertGreater(static_grids, 0, "costmap_node never updated with a static map -> base_link transform")
        self.assertIsNotNone(fp)
        xs = [p.x for p in fp.polygon.points]
        ys = [p.y for p in fp.polygon.points]
        self.assertAlmostEqual((min(xs) + max(xs)) / 2, 1.5, delta=0.02, msg="footprint not at the static pose")
        self.assertAlmostEqual((min(ys) + max(ys)) / 2, 1.0, delta=0.02, msg="footprint not at the static pose")
        self.assertEqual(old_grids, 0, "a 3 s old non-static robot transform was accepted (transform_tolerance 0.3 s)")


if __name__ == "__main__":
    rospy.init_node("costmap_static_tf_rostest")
    rostest.rosrun("social_layer", "costmap_static_tf", CostmapStaticTfTest)
