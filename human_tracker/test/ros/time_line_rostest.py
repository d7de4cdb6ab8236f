#!/usr/bin/env python3
"""rostest (issue 12, D2) of the fusion node's time line.

* One batch stamped +100 s, -100 s or 0 amid a walking person: not used, warned with its own stamp
  and topic; the person keeps its id; no People message is stamped outside the live time line.
* A real bag loop: a bag of legs Detections written here is played with ``rosbag play -l`` (no
  /clock: time jumps back at every loop, as on a robot replaying a bag): each loop resets the tracker
  after a few agreeing batches, tracking resumes on the bag's time line, and every People stamp lies
  on it (never 0, never wall time).
"""
import subprocess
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
from geometry_msgs.msg import Point, TransformStamped

from human_tracker.msg import Detection, Detections, People

BAG_T0, BAG_LEN = 1000.0, 3.0       # bag time line, s


def legs(stamp, x):
    msg = Detections()
    msg.header.stamp, msg.header.frame_id = stamp, "laser"
    msg.detections.append(Detection(position=Point(x, 0.0, 0.0), covariance=[0.01, 0.0, 0.0, 0.01],
                                    confidence=0.9, source=Detection.SOURCE_LIDAR))
    return msg


class TimeLineTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("time_line_rostest")
        tf = TransformStamped()
        tf.header.stamp, tf.header.frame_id, tf.child_frame_id = rospy.Time.now(), "odom", "laser"
        tf.transform.rotation.w = 1.0
        cls.broadcaster = tf2_ros.StaticTransformBroadcaster()
        cls.broadcaster.sendTransform(tf)
        cls.lock = threading.Lock()
        cls.people, cls.logs = [], []
        rospy.Subscriber("/people", People, lambda m: cls.store(cls.people, m), queue_size=100)
        rospy.Subscriber("/rosout", rosgraph_msgs.msg.Log, lambda m: cls.store(cls.logs, m), queue_size=100)
        cls.pub = rospy.Publisher("/legs", Detections, queue_size=10)
        deadline = time.monotonic() + 10
        while cls.pub.get_num_connections() == 0 and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(1.0)

    @classmethod
    def store(cls, bucket, msg):
        with cls.lock:
            bucket.append(msg)

    def received(self, bucket):
        with self.lock:
            return list(bucket)

    def log_texts(self):
        return [m.msg for m in self.received(self.logs)]

    def walk(self, seconds, bad=None):
        """Legs of a person walking at 0.3 m/s, 10 Hz, live stamps; ``bad`` = (k, stamp) injected."""
        start = time.monotonic()
        k = 0
        while time.monotonic() - start < seconds:
            self.pub.publish(legs(rospy.Time.now(), 2.0 + 0.3 * (time.monotonic() - start)))
            if bad is not None and k == bad[0]:
                self.pub.publish(legs(bad[1], 5.0))
            k += 1
            time.sleep(0.1)

    def test_1_single_badly_stamped_batches_change_nothing(self):
        t_start, first = rospy.Time.now(), len(self.received(self.people))
        self.walk(1.5)
        self.assertTrue(any(m.people for m in self.received(self.people)), "person not confirmed")
        for offset in (100.0, -100.0, None):
            bad = rospy.Time(0) if offset is None else rospy.Time.now() + rospy.Duration(offset)
            self.walk(1.5, bad=(5, bad))
            bad_text = "stamped 0" if offset is None else f"stamped {bad.to_sec():.3f}"
            deadline = time.monotonic() + 3
            while not any(bad_text in t and "/legs" in t for t in self.log_texts()) and time.monotonic() < deadline:
                time.sleep(0.1)
            self.assertTrue(any(bad_text in t and "/legs" in t for t in self.log_texts()),
                            f"no warning naming /legs and the bad batch's own stamp ({bad_text})")
        t_end = rospy.Time.now()
        msgs = [m for m in self.received(self.people)[first:] if m.people]
        self.assertEqual(len({p.id for m in msgs for p in m.people}), 1, "the person changed id")
        stamps = [m.header.stamp for m in self.received(self.people)[first:]]
        self.assertTrue(all(t_start - rospy.Duration(1.0) <= s <= t_end + rospy.Duration(0.5) for s in stamps),
                        "People stamped outside the live time line")
        self.assertFalse(any("tracker reset" in t for t in self.log_texts()), "a single batch reset the tracker")

    def test_3_implausible_detections_are_dropped_with_a_counted_warning(self):
        first = len(self.received(self.people))
        for _ in range(10):
            self.pub.publish(legs(rospy.Time.now(), 1e200))
            time.sleep(0.1)
        time.sleep(0.5)
        self.assertTrue(any("max_detection_range" in t and "/legs" in t for t in self.log_texts()),
                        "no warning about the implausible range")
        far = [p for m in self.received(self.people)[first:] for p in m.people if abs(p.position.x) > 100]
        self.assertEqual(far, [], "a person at 1e200 m was published")

    def test_4_an_empty_topic_name_is_refused_at_startup(self):
        import roslib.packages

        node = roslib.packages.find_node("human_tracker", "fusion")[0]
        out = subprocess.run([node, "__name:=fusion_bad_topic", "people:=/"], capture_output=True, text=True,
                             timeout=30)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("topic people", out.stdout + out.stderr)

    def test_2_bag_loop_resets_and_tracking_resumes_on_the_bag_time_line(self):
        tmp = tempfile.TemporaryDirectory(prefix="time_line_rostest_")
        path = Path(tmp.name) / "legs.bag"
        with rosbag.Bag(str(path), "w") as bag:
            for k in range(int(BAG_LEN * 10)):
                t = rospy.Time.from_sec(BAG_T0 + 0.1 * k)
                bag.write("/legs", legs(t, 2.0 + 0.03 * k), t)
        first = len(self.received(self.people))
        play = subprocess.Popen(["rosbag", "play", "-l", "-q", str(path)], stdout=subprocess.DEVNULL)
        try:
            time.sleep(3 * BAG_LEN + 1.0)          # three loops
        finally:
            play.terminate()
            play.wait(timeout=10)
        time.sleep(0.5)
        later = self.received(self.people)[first:]
        on_bag = [m for m in later if m.header.stamp.to_sec() < BAG_T0 + 100]
        self.assertGreater(len(on_bag), 40, "no People on the bag's time line")
        # Every People message while the bag runs is on its time line: never 0, never wall time.
        bag_phase = later[later.index(on_bag[0]):later.index(on_bag[-1]) + 1]
        bad = [m.header.stamp.to_sec() for m in bag_phase
               if not BAG_T0 <= m.header.stamp.to_sec() <= BAG_T0 + BAG_LEN + 0.5]
        self.assertEqual(bad, [], "People stamped off the bag's time line")
        # Tracking resumes after each loop: a person early in the bag after a person late in it.
        seen = [(m.header.stamp.to_sec() - BAG_T0, {p.id for p in m.people}) for m in bag_phase if m.people]
        loops, ids, late = 0, set(), False
        for t, people in seen:
            if t > BAG_LEN - 0.6:
                late = True
            elif late and t < 1.0:
                loops, late = loops + 1, False
            ids |= people
        self.assertGreaterEqual(loops, 2, f"tracking did not resume after the loops: {seen}")
        self.assertGreaterEqual(len(ids), 3, "a loop did not start new tracks (reset)")
        self.assertGreaterEqual(sum("tracker reset: clock jump" in t for t in self.log_texts()), 3)
        tmp.cleanup()


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "time_line_rostest", TimeLineTest)
