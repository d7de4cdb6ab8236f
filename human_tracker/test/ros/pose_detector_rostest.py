#!/usr/bin/env python3
"""rostest of the pose_detector node wiring, with ONNX models generated at test time.

The test writes a MultiPose and a SinglePose model (test/unit/movenet_fixtures.py: a person is a bright
dot of one colour channel) to a temporary directory, starts pose_detector instances in their own
namespaces and publishes synthetic colour + 16UC1 depth + camera_info frames:

* /multi: MultiPose, two people -> two detections at the deprojected dots, debug image published;
* /single: SinglePose with `legs` candidates in the `laser` frame (static TF to the optical frame) ->
  crops find both people (the full frame alone finds one);
* /single_notf: SinglePose with `legs` in a frame without TF -> full frame only, one person, warning;
* /noinfo: no camera_info -> no output and a warning naming camera_info;
* /badenc: colour in yuv422 -> no output and a warning naming the encoding;
* /backwards: stamps jump 10 s back once (a bag loop) -> warning, detections continue;
* a missing model file -> the node exits non-zero naming the file and the expected contract.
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

from human_tracker.msg import Detection, Detections
from human_tracker.ros.conversions import numpy_to_image

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "unit"))
from movenet_fixtures import draw_dot, make_multipose_model, make_singlepose_model  # noqa: E402

FX, CX, CY = 600.0, 320.0, 240.0
OPTICAL = "camera_color_optical_frame"
# (u, v, depth m, colour channel) of the two synthetic people
PEOPLE = [(160, 300, 2.0, 0), (480, 280, 3.5, 1)]
DOT_RADIUS = 6
BACKWARDS_JUMP_S = 10.0


def expected_point(u, v, z):
    return np.array([(u - CX) * z / FX, (v - CY) * z / FX, z])


def build_frame(single_pose: bool):
    """Colour (rgb8) and depth (16UC1) images of the two people; SinglePose reads red only."""
    colour = np.zeros((480, 640, 3), np.uint8)
    depth = np.zeros((480, 640), np.uint16)
    for u, v, z, channel in PEOPLE:
        draw_dot(colour, u, v, 0 if single_pose else channel, radius=DOT_RADIUS)
    depth[:, :320] = 2000
    depth[:, 320:] = 3500
    return colour, depth


class PoseDetectorTest(unittest.TestCase):
    procs = []
    tmp = None

    @classmethod
    def setUpClass(cls):
        rospy.init_node("pose_detector_rostest")
        cls.tmp = tempfile.TemporaryDirectory(prefix="pose_detector_rostest_")
        tmp = Path(cls.tmp.name)
        multi = str(make_multipose_model(tmp / "multipose.onnx"))
        single = str(make_singlepose_model(tmp / "singlepose.onnx"))
        cls.node = roslib.packages.find_node("human_tracker", "pose_detector")[0]
        for ns, model, extra in [("multi", multi, ["_publish_debug_image:=true"]), ("single", single, []),
                                 ("single_notf", single, []), ("noinfo", multi, []), ("badenc", multi, []),
                                 ("backwards", multi, [])]:
            cls.procs.append(subprocess.Popen([cls.node, f"__ns:=/{ns}", "__name:=pose_detector",
                                               f"_model_path:={model}", "_max_rate_hz:=5.0"] + extra))
        cls.logs = []
        rospy.Subscriber("/rosout", rosgraph_msgs.msg.Log, lambda m: cls.logs.append(m), queue_size=100)
        cls.received = {ns: [] for ns in ("multi", "single", "single_notf", "noinfo", "badenc", "backwards")}
        for ns, store in cls.received.items():
            rospy.Subscriber(f"/{ns}/camera_people", Detections, store.append, queue_size=10)
        cls.debug = []
        rospy.Subscriber("/multi/pose_detector/debug_image", Image, cls.debug.append, queue_size=2)
        cls.broadcaster = tf2_ros.StaticTransformBroadcaster()
        tf = TransformStamped()
        tf.header.frame_id, tf.child_frame_id = "laser", OPTICAL
        # optical axes in the laser frame: yaw -90 deg then roll -90 deg; same origin
        tf.transform.rotation.x, tf.transform.rotation.y, tf.transform.rotation.z, tf.transform.rotation.w = (
            -0.5, 0.5, -0.5, 0.5)
        tf.header.stamp = rospy.Time.now()
        cls.broadcaster.sendTransform(tf)
        cls.stop = threading.Event()
        cls.publisher = threading.Thread(target=cls.publish_frames, daemon=True)
        cls.publisher.start()

    @classmethod
    def tearDownClass(cls):
        cls.stop.set()
        for proc in cls.procs:
            proc.terminate()
        for proc in cls.procs:
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
        cls.tmp.cleanup()

    @classmethod
    def publish_frames(cls):
        frames = {single: build_frame(single) for single in (False, True)}
        pubs = {}
        for ns in cls.received:
            pubs[ns] = (rospy.Publisher(f"/{ns}/camera/color/image_raw", Image, queue_size=2),
                        rospy.Publisher(f"/{ns}/camera/aligned_depth_to_color/image_raw", Image, queue_size=2),
                        rospy.Publisher(f"/{ns}/camera/color/camera_info", CameraInfo, queue_size=2),
                        rospy.Publisher(f"/{ns}/legs", Detections, queue_size=2))
        info = CameraInfo(width=640, height=480, K=[FX, 0, CX, 0, FX, CY, 0, 0, 1], D=[0.0] * 5,
                          distortion_model="plumb_bob")
        info.header.frame_id = OPTICAL
        jumped = False
        while not cls.stop.is_set() and not rospy.is_shutdown():
            now = rospy.Time.now()
            # jump once the detector has answered a few frames, then stay 10 s behind
            jumped = jumped or len(cls.received["backwards"]) >= 3
            for ns, (img_pub, depth_pub, info_pub, legs_pub) in pubs.items():
                stamp = now - rospy.Duration(BACKWARDS_JUMP_S) if ns == "backwards" and jumped else now
                colour, depth = frames[ns.startswith("single")]
                img = numpy_to_image(colour, "rgb8", OPTICAL, stamp)
                if ns == "badenc":
                    img.encoding = "yuv422"
                img_pub.publish(img)
                depth_pub.publish(numpy_to_image(depth, "16UC1", OPTICAL, stamp))
                if ns != "noinfo":
                    info.header.stamp = stamp
                    info_pub.publish(info)
                legs = Detections()
                legs.header.stamp = stamp
                legs.header.frame_id = "laser" if ns == "single" else "frame_without_tf"
                for u, v, z, _ in PEOPLE:
                    x, y, zz = expected_point(u, v, z)
                    legs.detections.append(Detection(position=Point(zz, -x, -y), confidence=0.9,
                                                     source=Detection.SOURCE_LIDAR))
                legs_pub.publish(legs)
            time.sleep(0.2)

    def wait_for(self, ns, count, timeout=25.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            msgs = [m for m in self.received[ns] if len(m.detections) == count]
            if len(msgs) >= 2:
                return msgs[-1]
            time.sleep(0.1)
        self.fail(f"/{ns}/camera_people: no message with {count} detections in {timeout} s; got "
                  f"{[len(m.detections) for m in self.received[ns]][-10:]}")

    def log_contains(self, text, timeout=10.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if any(text in log.msg for log in list(self.logs)):
                return True
            time.sleep(0.1)
        return False

    def check_people(self, msg, people):
        self.assertEqual(msg.header.frame_id, OPTICAL)
        found = sorted(msg.detections, key=lambda d: d.position.x)
        for det, (u, v, z, _) in zip(found, people):
            self.assertEqual(det.source, Detection.SOURCE_CAMERA)
            got = np.array([det.position.x, det.position.y, det.position.z])
            # the fixture finds the first saturated pixel of the 13 px dot: within its radius + one
            # input pixel (2.5 px for MultiPose on 640x480)
            np.testing.assert_allclose(got, expected_point(u, v, z), atol=(DOT_RADIUS + 2.5) * z / FX)
            sigma_z = max(z * z * 0.08 / (FX * 0.05), 0.03)
            self.assertAlmostEqual(det.covariance[3], sigma_z ** 2, places=6)

    def test_multipose_two_people_at_deprojected_dots_and_debug_image(self):
        self.check_people(self.wait_for("multi", 2), PEOPLE)
        deadline = time.monotonic() + 10
        while not self.debug and time.monotonic() < deadline:
            time.sleep(0.1)
        self.assertTrue(self.debug, "no ~debug_image")
        self.assertEqual((self.debug[-1].encoding, self.debug[-1].width), ("rgb8", 640))

    def test_singlepose_crops_around_legs_find_both_people(self):
        self.check_people(self.wait_for("single", 2), PEOPLE)

    def test_singlepose_without_tf_falls_back_to_full_frame(self):
        msg = self.wait_for("single_notf", 1)
        self.assertEqual(len(msg.detections), 1)
        self.assertFalse(any(len(m.detections) == 2 for m in self.received["single_notf"]))
        self.assertTrue(self.log_contains("no TF frame_without_tf"), "no warning about the missing TF")

    def test_missing_camera_info_gives_no_output_and_a_warning(self):
        self.assertTrue(self.log_contains("/noinfo/camera/color/camera_info", timeout=15.0),
                        "no warning naming the camera_info topic")
        self.assertEqual(self.received["noinfo"], [])

    def test_wrong_encoding_gives_no_output_and_a_warning(self):
        self.assertTrue(self.log_contains("yuv422", timeout=15.0), "no warning naming the encoding")
        self.assertEqual(self.received["badenc"], [])

    def test_time_going_backwards_is_logged_and_detection_continues(self):
        self.assertTrue(self.log_contains("went backwards", timeout=20.0), "no warning about time going backwards")
        first = self.received["backwards"][0].header.stamp
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            later = [m for m in self.received["backwards"] if m.header.stamp < first and len(m.detections) == 2]
            if later:
                break
            time.sleep(0.1)
        self.assertTrue(later, "no detections after the time jump")

    def test_missing_model_fails_at_startup_naming_file_and_contract(self):
        missing = str(Path(self.tmp.name) / "no_such_movenet.onnx")
        out = subprocess.run([self.node, "__ns:=/badmodel", "__name:=pose_detector", f"_model_path:={missing}"],
                             capture_output=True, text=True, timeout=30)
        self.assertNotEqual(out.returncode, 0)
        text = out.stdout + out.stderr
        self.assertIn(missing, text)
        self.assertIn("MultiPose Lightning", text)


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "pose_detector_rostest", PoseDetectorTest)
