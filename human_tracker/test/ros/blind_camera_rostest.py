#!/usr/bin/env python3
"""rostest (issue 12, D1): zero / NaN depth for 5 s with a LiDAR person in the camera's view -> the
person survives, as it does with depth everywhere but at the person the colour image shows (2 s);
then valid depth (half resolution: warned, used rescaled) with nobody in the colour image -> the
camera's false-positive
check removes the LiDAR-only person (so the check is live in this set-up, and the survival is due to
the blind frames being marked coverage PARTIAL).

Graph: the real pose_detector (MultiPose fixture model: a person is a bright dot) on synthetic
colour + depth + camera_info, fusion on its camera_people and on legs published here.
"""
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

import numpy as np
import rosgraph_msgs.msg
import roslib.packages
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Point, TransformStamped
from sensor_msgs.msg import CameraInfo, Image

from human_tracker.msg import Detection, Detections, People
from human_tracker.ros.conversions import numpy_to_image

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "unit"))
from movenet_fixtures import draw_dot, make_multipose_model  # noqa: E402

FX, CX, CY = 600.0, 320.0, 240.0
OPTICAL = "camera_color_optical_frame"
PERSON_X = 3.0          # odom; the laser and the camera sit at odom x = 1: the person is 2 m ahead
DEPTH_TOPIC = "/camera/aligned_depth_to_color/image_raw"


def static_transform(child, xyz, q):
    msg = TransformStamped()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id, msg.child_frame_id = "odom", child
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = xyz
    (msg.transform.rotation.x, msg.transform.rotation.y, msg.transform.rotation.z,
     msg.transform.rotation.w) = q
    return msg


class BlindCameraTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("blind_camera_rostest")
        cls.tmp = tempfile.TemporaryDirectory(prefix="blind_camera_rostest_")
        model = str(make_multipose_model(Path(cls.tmp.name) / "multipose.onnx"))
        node = roslib.packages.find_node("human_tracker", "pose_detector")[0]
        cls.proc = subprocess.Popen([node, "__name:=pose_detector", f"_model_path:={model}",
                                     "_max_rate_hz:=5.0"])
        cls.broadcaster = tf2_ros.StaticTransformBroadcaster()
        cls.broadcaster.sendTransform([
            static_transform("laser", (1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
            static_transform(OPTICAL, (1.0, 0.0, 0.5), (-0.5, 0.5, -0.5, 0.5))])
        cls.lock = threading.Lock()
        cls.people, cls.camera, cls.logs = [], [], []
        rospy.Subscriber("/people", People, lambda m: cls.store(cls.people, m), queue_size=50)
        rospy.Subscriber("/camera_people", Detections, lambda m: cls.store(cls.camera, m), queue_size=50)
        rospy.Subscriber("/rosout", rosgraph_msgs.msg.Log, lambda m: cls.store(cls.logs, m), queue_size=100)
        cls.mode = "zero_depth_person_in_colour"
        cls.stop = threading.Event()
        cls.threads = [threading.Thread(target=f, daemon=True) for f in (cls.publish_camera, cls.publish_legs)]
        for t in cls.threads:
            t.start()

    @classmethod
    def tearDownClass(cls):
        cls.stop.set()
        cls.proc.terminate()
        try:
            cls.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            cls.proc.kill()
        cls.tmp.cleanup()

    @classmethod
    def store(cls, bucket, msg):
        with cls.lock:
            bucket.append(msg)

    @classmethod
    def publish_legs(cls):
        pub = rospy.Publisher("/legs", Detections, queue_size=10)
        while not cls.stop.is_set() and not rospy.is_shutdown():
            msg = Detections()
            msg.header.stamp, msg.header.frame_id = rospy.Time.now(), "laser"
            msg.detections.append(Detection(position=Point(PERSON_X - 1.0, 0.0, 0.0),
                                            covariance=[0.01, 0.0, 0.0, 0.01], confidence=0.9,
                                            source=Detection.SOURCE_LIDAR))
            pub.publish(msg)
            time.sleep(0.1)

    @classmethod
    def publish_camera(cls):
        pubs = (rospy.Publisher("/camera/color/image_raw", Image, queue_size=2),
                rospy.Publisher(DEPTH_TOPIC, Image, queue_size=2),
                rospy.Publisher("/camera/color/camera_info", CameraInfo, queue_size=2))
        info = CameraInfo(width=640, height=480, K=[FX, 0, CX, 0, FX, CY, 0, 0, 1], D=[0.0] * 5,
                          distortion_model="plumb_bob")
        info.header.frame_id = OPTICAL
        with_person = np.zeros((480, 640, 3), np.uint8)
        draw_dot(with_person, 320, 300, 0, radius=6)     # the person 2 m ahead, as the camera sees it
        nobody = np.zeros((480, 640, 3), np.uint8)
        while not cls.stop.is_set() and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            mode = cls.mode
            if mode == "zero_depth_person_in_colour":
                colour, depth = with_person, numpy_to_image(np.zeros((480, 640), np.uint16), "16UC1",
                                                            OPTICAL, stamp)
            elif mode == "nan_depth":
                colour, depth = nobody, numpy_to_image(np.full((480, 640), np.nan, np.float32), "32FC1",
                                                       OPTICAL, stamp)
            elif mode == "depth_hole_at_person":
                holed = np.full((480, 640), 2000, np.uint16)
                holed[250:351, 270:371] = 0
                colour, depth = with_person, numpy_to_image(holed, "16UC1", OPTICAL, stamp)
            else:                # valid depth (half resolution, same aspect), nobody in the image
                colour, depth = nobody, numpy_to_image(np.full((240, 320), 2000, np.uint16), "16UC1",
                                                       OPTICAL, stamp)
            pubs[0].publish(numpy_to_image(colour, "rgb8", OPTICAL, stamp))
            pubs[1].publish(depth)
            info.header.stamp = stamp
            pubs[2].publish(info)
            time.sleep(0.1)

    def since(self, bucket, t):
        with self.lock:
            return [m for m in bucket if m.header.stamp >= t]

    def wait(self, predicate, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if predicate():
                return True
            time.sleep(0.1)
        return False

    def test_blind_camera_keeps_the_lidar_person_and_a_seeing_camera_removes_it(self):
        self.assertTrue(self.wait(lambda: len(self.camera) >= 3, 40.0), "pose_detector publishes nothing")
        self.assertTrue(self.wait(lambda: any(m.people for m in self.people), 10.0), "LiDAR person never confirmed")
        t0 = rospy.Time.now()
        rospy.sleep(2.5)
        type(self).mode = "nan_depth"
        rospy.sleep(2.5)
        type(self).mode = "depth_hole_at_person"   # depth everywhere but at the person seen in colour
        rospy.sleep(2.0)
        t1 = rospy.Time.now()
        blind_people = [m for m in self.since(self.people, t0) if m.header.stamp <= t1]
        self.assertGreater(len(blind_people), 20)
        self.assertTrue(all(len(m.people) == 1 for m in blind_people),
                        f"the person vanished while the camera was blind: {[len(m.people) for m in blind_people]}")
        self.assertEqual(len({m.people[0].id for m in blind_people}), 1)
        self.assertEqual(blind_people[-1].people[0].sources, Detection.SOURCE_LIDAR)
        cam = [m for m in self.since(self.camera, t0) if m.header.stamp <= t1]
        self.assertGreaterEqual(len(cam), 15, "too few camera frames during the blind phase")
        self.assertTrue(all(m.coverage == Detections.COVERAGE_PARTIAL and not m.detections for m in cam),
                        [(m.coverage, len(m.detections)) for m in cam])
        with self.lock:
            texts = [log.msg for log in self.logs]
        self.assertTrue(any("no usable depth on " + DEPTH_TOPIC in t and "depth pixels are valid" in t
                            for t in texts), "no warning naming the depth topic (blind depth image)")
        self.assertTrue(any("no usable depth on " + DEPTH_TOPIC in t and "seen without valid depth" in t
                            for t in texts), "no warning naming the depth topic (person seen, no depth there)")
        # Control: the camera sees (valid depth) and nobody is there -> the LiDAR-only track goes.
        type(self).mode = "seeing_nobody"
        t2 = rospy.Time.now()
        self.assertTrue(self.wait(lambda: any(not m.people for m in self.since(self.people, t2 + rospy.Duration(0.5))),
                                  8.0), "a seeing camera did not remove the LiDAR-only person")
        cam = self.since(self.camera, t2 + rospy.Duration(0.5))
        self.assertTrue(cam and all(m.coverage == Detections.COVERAGE_FULL for m in cam))
        with self.lock:
            texts = [log.msg for log in self.logs]
        self.assertTrue(any("depth image 320x240 on " + DEPTH_TOPIC in t and "colour image 640x480" in t
                            for t in texts), "no warning about the depth/colour size mismatch")


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "blind_camera_rostest", BlindCameraTest)
