#!/usr/bin/env python3
"""rostest (issue 12, D2): `rosbag play -l --clock` with use_sim_time, so /clock itself goes back at
every loop (the other kind of evidence for a reset). Each loop resets the tracker, tracking resumes,
and every People message is stamped on the bag's time line (never 0, never off it)."""
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

import rosbag
import rosgraph_msgs.msg
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped

from human_tracker.msg import People

sys.path.insert(0, str(Path(__file__).resolve().parent))
from time_line_rostest import BAG_LEN, BAG_T0, legs  # noqa: E402


class SimTimeBagLoopTest(unittest.TestCase):
    def test_bag_loop_with_clock_resets_and_tracking_resumes(self):
        rospy.init_node("time_line_sim_rostest")
        tf = TransformStamped()
        tf.header.frame_id, tf.child_frame_id = "odom", "laser"
        tf.transform.rotation.w = 1.0
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        broadcaster.sendTransform(tf)
        lock, people, logs = threading.Lock(), [], []

        def store(bucket, msg):
            with lock:
                bucket.append(msg)

        rospy.Subscriber("/people", People, lambda m: store(people, m), queue_size=100)
        rospy.Subscriber("/rosout", rosgraph_msgs.msg.Log, lambda m: store(logs, m), queue_size=100)
        tmp = tempfile.TemporaryDirectory(prefix="time_line_sim_rostest_")
        path = Path(tmp.name) / "legs.bag"
        with rosbag.Bag(str(path), "w") as bag:
            for k in range(int(BAG_LEN * 10)):
                t = rospy.Time.from_sec(BAG_T0 + 0.1 * k)
                bag.write("/legs", legs(t, 2.0 + 0.03 * k), t)
        time.sleep(2.0)                              # subscriptions up
        play = subprocess.Popen(["rosbag", "play", "-l", "-q", "--clock", "--hz=100", str(path)],
                                stdout=subprocess.DEVNULL)
        try:
            time.sleep(3 * BAG_LEN + 2.0)
        finally:
            play.terminate()
            play.wait(timeout=10)
        with lock:
            got, texts = list(people), [m.msg for m in logs]
        stamps = [m.header.stamp.to_sec() for m in got]
        self.assertGreater(len(got), 40)
        # On /clock's time line: the minimum-rate timer stamps at ROS time minus the reorder window
        # (0.15 s), so an empty list right after a loop may precede the bag's first stamp by that.
        off = [s for s in stamps if not BAG_T0 - 0.2 <= s <= BAG_T0 + BAG_LEN + 0.5]
        self.assertEqual(off, [], "People stamped off the bag's time line (or at 0)")
        seen = [(m.header.stamp.to_sec() - BAG_T0, {p.id for p in m.people}) for m in got if m.people]
        loops, ids, late = 0, set(), False
        for t, who in seen:
            if t > BAG_LEN - 0.6:
                late = True
            elif late and t < 1.0:
                loops, late = loops + 1, False
            ids |= who
        self.assertGreaterEqual(loops, 2, f"tracking did not resume after the loops: {seen}")
        self.assertGreaterEqual(len(ids), 3, "a loop did not start new tracks (reset)")
        self.assertTrue(any("ROS time jumped back" in t or "tracker reset" in t for t in texts))
        tmp.cleanup()


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "time_line_sim_rostest", SimTimeBagLoopTest)
