"""Robot-side helper nodes (Debian has neither map_server nor a YAML-driven static transform):

* ``calibration_tf``: publishes the camera-LiDAR calibration (``~calibration``, the YAML written by
  human_tracker's calibrate_camera_lidar) as a static transform on /tf_static.
* ``map_publisher``: publishes a map_server map (``~map``, the map YAML) latched on ``map``
  (nav_msgs/OccupancyGrid, frame ``~frame_id``, default map).

A missing or malformed file stops the node with a FATAL line naming the file and key (exit 2).
"""
from __future__ import annotations

from typing import Callable, TypeVar

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid

from social_common.params import ParameterError
from social_common.rotation import quaternion_from_yaw, quaternion_from_yaw_pitch_roll
from social_eval.core.robot_files import calibration_transform, load_map

T = TypeVar("T")


def _load_file_param(node: str, key: str, what: str, load: Callable[[str], T]) -> T:
    """``load`` of the file named by private parameter ``~key``; FATAL and exit 2 when it is
    missing (``what`` says what it should be) or the file is refused (the error names file and key)."""
    try:
        path = rospy.get_param(f"~{key}")
    except KeyError:
        rospy.logfatal(f"{node}: missing private parameter ~{key} ({what})")
        raise SystemExit(2)
    try:
        return load(path)
    except ParameterError as exc:
        rospy.logfatal(f"{node}: {exc}")
        raise SystemExit(2)


def calibration_tf_main() -> None:
    """Entry point of ``calibration_tf``."""
    rospy.init_node("calibration_tf")
    tf = _load_file_param("calibration_tf", "calibration", "the calibration YAML", calibration_transform)
    msg = TransformStamped()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = tf.parent_frame
    msg.child_frame_id = tf.child_frame
    msg.transform.translation.x, msg.transform.translation.y, msg.transform.translation.z = tf.translation
    q = msg.transform.rotation
    q.x, q.y, q.z, q.w = quaternion_from_yaw_pitch_roll(tf.yaw, tf.pitch, tf.roll)
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    broadcaster.sendTransform(msg)
    rospy.loginfo(f"calibration_tf: {tf.parent_frame} -> {tf.child_frame} at {tf.translation} m, "
                  f"yaw/pitch/roll {tf.yaw:.3f}/{tf.pitch:.3f}/{tf.roll:.3f} rad")
    rospy.spin()


def map_publisher_main() -> None:
    """Entry point of ``map_publisher``."""
    rospy.init_node("map_publisher")
    grid = _load_file_param("map_publisher", "map", "a map_server map YAML", load_map)
    msg = OccupancyGrid()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = str(rospy.get_param("~frame_id", "map"))
    msg.info.map_load_time = msg.header.stamp
    msg.info.resolution = grid.resolution
    msg.info.height, msg.info.width = grid.data.shape
    msg.info.origin.position.x, msg.info.origin.position.y = grid.origin[0], grid.origin[1]
    o = msg.info.origin.orientation
    o.x, o.y, o.z, o.w = quaternion_from_yaw(grid.origin[2])
    msg.data = grid.data.reshape(-1).tolist()
    pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
    pub.publish(msg)
    rospy.loginfo(f"map_publisher: {msg.info.width} x {msg.info.height} cells at {grid.resolution} m")
    rospy.spin()
