#!/usr/bin/env python3
"""rostest of the calibrate_camera_lidar node (live form): synthetic marker images + camera_info +
scans in, the transform YAML and launch snippet out with the known offsets (within 1 cm), node exits.

The rendering of the marker and the scan is the one of test/unit/test_calibration.py.
"""
import subprocess
import sys
import tempfile
import threading
import time
import unittest
from pathlib import Path

import numpy as np
import roslib.packages
import rospy
import rostest
import yaml
from sensor_msgs.msg import CameraInfo, Image, LaserScan

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "unit"))
from test_calibration import (K, MARKER_HEIGHT, TRUE_OFFSET, facing_rotation, render_marker,  # noqa: E402
                              synthetic_scan, true_marker_in_camera)


class CalibrationNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("calibration_rostest")

    def test_node_writes_known_offsets_and_exits(self):
        tmp = tempfile.TemporaryDirectory(prefix="calibration_rostest_")
        out_yaml, out_launch = Path(tmp.name) / "c.yaml", Path(tmp.name) / "c.launch"
        node = roslib.packages.find_node("human_tracker", "calibrate_camera_lidar")[0]
        proc = subprocess.Popen([node, "__name:=calibrate_camera_lidar", "_frames:=5", "_marker_id:=7",
                                 f"_marker_height_above_lidar_m:={MARKER_HEIGHT}",
                                 f"_output_yaml:={out_yaml}", f"_output_launch:={out_launch}"])
        stop = threading.Event()
        threading.Thread(target=self.publish, args=(stop,), daemon=True).start()
        try:
            proc.wait(timeout=40)
        finally:
            stop.set()
            if proc.poll() is None:
                proc.kill()
        self.assertEqual(proc.returncode, 0)
        data = yaml.safe_load(out_yaml.read_text())
        np.testing.assert_allclose([data["translation_m"][k] for k in "xyz"], TRUE_OFFSET, atol=0.01)
        self.assertEqual(data["frames"], 5)
        self.assertIn('type="static_transform_publisher"', out_launch.read_text())
        tmp.cleanup()

    def test_node_refuses_an_existing_output_without_force_and_a_bad_frame(self):
        tmp = tempfile.TemporaryDirectory(prefix="calibration_rostest_")
        existing = Path(tmp.name) / "c.yaml"
        existing.write_text("old")
        node = roslib.packages.find_node("human_tracker", "calibrate_camera_lidar")[0]
        out = subprocess.run([node, "__name:=calibrate_refuse", f"_output_yaml:={existing}",
                              f"_output_launch:={Path(tmp.name) / 'c.launch'}"],
                             capture_output=True, text=True, timeout=30)
        self.assertEqual(out.returncode, 1)
        self.assertIn(str(existing), out.stdout + out.stderr)
        self.assertEqual(existing.read_text(), "old")
        out = subprocess.run([node, "__name:=calibrate_refuse", '_child_frame:=cam"x',
                              f"_output_yaml:={Path(tmp.name) / 'd.yaml'}"],
                             capture_output=True, text=True, timeout=30)
        self.assertEqual(out.returncode, 1)
        self.assertIn("child_frame", out.stdout + out.stderr)
        tmp.cleanup()

    @staticmethod
    def publish(stop):
        rng = np.random.default_rng(0)
        image_pub = rospy.Publisher("camera/color/image_raw", Image, queue_size=2)
        info_pub = rospy.Publisher("camera/color/camera_info", CameraInfo, queue_size=2)
        scan_pub = rospy.Publisher("scan", LaserScan, queue_size=2)
        info = CameraInfo(width=640, height=480, K=K.reshape(9).tolist(), D=[0.0] * 5, distortion_model="plumb_bob")
        while not stop.is_set() and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            pixels = render_marker(true_marker_in_camera(), facing_rotation(), rng)
            image = Image(height=480, width=640, encoding="mono8", step=640, data=pixels.tobytes())
            image.header.stamp = info.header.stamp = stamp
            ranges, angle_min, inc = synthetic_scan(rng)
            scan = LaserScan(angle_min=angle_min, angle_max=angle_min + inc * (len(ranges) - 1),
                             angle_increment=inc, range_min=0.05, range_max=30.0, ranges=ranges.tolist())
            scan.header.stamp = stamp
            info_pub.publish(info)
            image_pub.publish(image)
            scan_pub.publish(scan)
            time.sleep(0.1)


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "calibration_rostest", CalibrationNodeTest)
