#!/usr/bin/env python3
"""rostest of the fusion node's wiring: TF, both inputs, People output, empty output, missing TF, and
no output while the leg detector is silent (legs_timeout)."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Point, TransformStamped

from visualization_msgs.msg import Marker, MarkerArray

from human_tracker.msg import Detection, Detections, People

LIDAR, CAMERA = 1, 2
SPEED = 0.5            # m/s along odom +x
START_X = 3.0          # m in odom at t = 0


def static_transform(child, xyz, quaternion_xyzw):
    msg = TransformStamped()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = "odom"
    msg.child_frame_id = child
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = xyz
    (msg.transform.rotation.x, msg.transform.rotation.y, msg.transform.rotation.z,
     msg.transform.rotation.w) = quaternion_xyzw
    return msg


class FusionNodeTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node("fusion_rostest")
        # laser at odom (1, 0, 0), unrotated; camera optical frame at odom (1, 0, 0.5) looking
        # along odom +x (z_opt = +x, x_opt = -y, y_opt = -z).
        cls.tf_broadcaster = tf2_ros.StaticTransformBroadcaster()
        cls.tf_broadcaster.sendTransform([
            static_transform("laser", (1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
            static_transform("camera_color_optical_frame", (1.0, 0.0, 0.5), (-0.5, 0.5, -0.5, 0.5))])
        cls.pub_legs = rospy.Publisher("legs", Detections, queue_size=10)
        cls.pub_cam = rospy.Publisher("camera_people", Detections, queue_size=10)
        cls.lock = threading.Lock()
        cls.received = []
        cls.markers = []
        rospy.Subscriber("people", People, cls.on_people, queue_size=50)
        rospy.Subscriber("fusion/markers", MarkerArray, cls.markers.append, queue_size=50)
        deadline = rospy.Time.now() + rospy.Duration(10.0)
        while (cls.pub_legs.get_num_connections() == 0 or cls.pub_cam.get_num_connections() == 0) \
                and rospy.Time.now() < deadline:
            rospy.sleep(0.1)
        rospy.sleep(1.0)       # let the static TF publishers fill the node's buffer

    @classmethod
    def on_people(cls, msg):
        with cls.lock:
            cls.received.append(msg)

    def messages_since(self, t):
        with self.lock:
            return [m for m in self.received if m.header.stamp >= t]

    @staticmethod
    def detections(stamp, frame, source, points):
        msg = Detections()
        msg.header.stamp, msg.header.frame_id = stamp, frame
        for p in points:
            d = Detection()
            d.position = Point(*p)
            d.covariance = [0.01, 0.0, 0.0, 0.01]
            d.confidence = 0.9
            d.source = source
            msg.detections.append(d)
        return msg

    def walk(self, duration, laser_frame="laser", camera=True):
        """Publish a person walking along odom x: legs at 10 Hz, camera at 5 Hz (if ``camera``)."""
        t0 = rospy.Time.now()
        rate = rospy.Rate(10)
        k = 0
        while (rospy.Time.now() - t0).to_sec() < duration:
            now = rospy.Time.now()
            x = START_X + SPEED * (now - t0).to_sec()
            # laser sits at odom (1, 0, 0) with no rotation
            self.pub_legs.publish(self.detections(now, laser_frame, LIDAR, [(x - 1.0, 0.0, 0.0)]))
            if camera and k % 2 == 0:
                # optical frame at odom (1, 0, 0.5): x_opt = -y, y_opt = -(z - 0.5), z_opt = x - 1
                self.pub_cam.publish(self.detections(now, "camera_color_optical_frame", CAMERA,
                                                     [(0.0, 0.5 - 0.9, x - 1.0)]))
            k += 1
            rate.sleep()
        return t0

    def test_1_walking_person_is_confirmed_in_odom_with_velocity(self):
        t0 = self.walk(3.0)
        rospy.sleep(0.5)
        msgs = [m for m in self.messages_since(t0) if m.people]
        self.assertTrue(msgs, "no People message with a person")
        last = msgs[-1]
        self.assertEqual(last.header.frame_id, "odom")
        self.assertEqual(len(last.people), 1)
        person = last.people[0]
        expected_x = START_X + SPEED * (last.header.stamp - t0).to_sec()
        self.assertAlmostEqual(person.position.x, expected_x, delta=0.25)
        self.assertAlmostEqual(person.position.y, 0.0, delta=0.15)
        self.assertAlmostEqual(person.velocity.x, SPEED, delta=0.2)
        self.assertEqual(person.sources, LIDAR | CAMERA)
        self.assertFalse(person.is_static)
        ids = {p.id for m in msgs for p in m.people}
        self.assertEqual(len(ids), 1, f"the person changed id: {ids}")
        with_person = [m for m in self.markers if len(m.markers) > 1]
        self.assertTrue(with_person, "no markers for the tracked person")
        kinds = {(mk.ns, mk.type) for mk in with_person[-1].markers[1:]}
        self.assertEqual(with_person[-1].markers[0].action, Marker.DELETEALL)
        self.assertEqual(kinds, {("position", Marker.CYLINDER), ("velocity", Marker.ARROW),
                                 ("id", Marker.TEXT_VIEW_FACING),
                                 ("covariance", Marker.CYLINDER)})

    def empty_legs(self, duration):
        """A live leg detector that sees nobody: empty legs batches at 10 Hz."""
        t0 = rospy.Time.now()
        rate = rospy.Rate(10)
        while (rospy.Time.now() - t0).to_sec() < duration:
            self.pub_legs.publish(self.detections(rospy.Time.now(), "laser", LIDAR, []))
            rate.sleep()
        return t0

    def test_2_empty_people_is_published_when_nobody_is_left(self):
        # (before legs_timeout this test sent nothing at all; a live leg detector publishes every scan)
        t0 = self.empty_legs(2.0)  # > max_age (1 s) without detections
        msgs = self.messages_since(t0)
        self.assertGreaterEqual(len(msgs), 5, "the minimum-rate publisher did not publish")
        self.assertEqual(msgs[-1].people, [])

    def test_3_missing_tf_drops_batches_and_the_node_survives(self):
        t0 = self.walk(1.0, laser_frame="no_such_frame", camera=False)
        msgs = self.messages_since(t0)
        self.assertTrue(msgs, "the node stopped publishing")
        self.assertTrue(all(m.people == [] for m in msgs), "a batch without TF was used")
        t1 = self.walk(2.0)
        rospy.sleep(0.3)
        self.assertTrue(any(m.people for m in self.messages_since(t1)),
                        "tracking did not resume once TF was available")

    def test_4_a_silent_leg_detector_stops_the_people_output_until_it_is_back(self):
        self.walk(1.0)
        t_silent = rospy.Time.now()
        rate = rospy.Rate(5)
        while (rospy.Time.now() - t_silent).to_sec() < 2.0:  # camera frames only: the leg detector died
            x = START_X + SPEED * (rospy.Time.now() - t_silent).to_sec()
            self.pub_cam.publish(self.detections(rospy.Time.now(), "camera_color_optical_frame", CAMERA,
                                                 [(0.0, 0.5 - 0.9, x - 1.0)]))
            rate.sleep()
        late = self.messages_since(t_silent + rospy.Duration(0.5 + 0.3))  # legs_timeout 0.5 s + margin
        self.assertEqual(late, [], f"{len(late)} People published while no legs arrived for > legs_timeout")
        t_back = self.empty_legs(1.0)
        self.assertGreaterEqual(len(self.messages_since(t_back)), 5, "people output did not resume with the legs")


if __name__ == "__main__":
    rostest.rosrun("human_tracker", "fusion_rostest", FusionNodeTest)
