#!/usr/bin/env python3
"""Fake differential-drive robot for the navigator rostests.

Integrates ``cmd_vel`` (geometry_msgs/Twist) into a unicycle pose and publishes ``odom``
(nav_msgs/Odometry, frame ``odom``), TF ``odom -> base_link``, a static identity ``map -> odom``, a
latched ``/map`` (nav_msgs/OccupancyGrid: walls around an 8 x 6 m room and one box) and an empty
``scan`` (sensor_msgs/LaserScan, every beam +inf). Publishing ``True`` on ``~stop_odom``
(std_msgs/Bool) stops the odom topic only (TF and scan go on), to exercise the navigator's watchdog.
With ``--static-tf`` the start pose is published once as a static ``odom -> base_link`` on /tf_static
(zero stamp in every lookup) and never moves in TF: a robot pose from static transforms only.
"""
import argparse
import math
import threading
from typing import List

import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Bool


def room_map(width_m: float = 8.0, height_m: float = 6.0, resolution: float = 0.05) -> OccupancyGrid:
    """Occupancy grid of a walled room with a box.

    Parameters
    ----------
    width_m, height_m : float
        Room size in metres (map frame, origin at the lower-left corner).
    resolution : float
        Cell size in metres.

    Returns
    -------
    OccupancyGrid
        0 = free, 100 = wall/box, frame ``map``.
    """
    nx, ny = int(round(width_m / resolution)), int(round(height_m / resolution))
    data: List[int] = [0] * (nx * ny)
    for j in range(ny):
        for i in range(nx):
            x, y = (i + 0.5) * resolution, (j + 0.5) * resolution
            wall = i < 2 or j < 2 or i >= nx - 2 or j >= ny - 2
            box = 2.6 <= x <= 3.2 and 1.4 <= y <= 2.6
            if wall or box:
                data[j * nx + i] = 100
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.resolution = resolution
    grid.info.width = nx
    grid.info.height = ny
    grid.info.origin.orientation.w = 1.0
    grid.data = data
    return grid


class FakeRobot:
    """Unicycle integrated from cmd_vel at ``rate`` Hz.

    Parameters
    ----------
    x, y, yaw : float
        Start pose in ``odom`` (m, m, rad).
    rate : float
        Integration and odom rate in Hz.
    """

    def __init__(self, x: float, y: float, yaw: float, rate: float, static_tf: bool = False) -> None:
        self.x, self.y, self.yaw = x, y, yaw
        self.static_pose = static_tf
        self.v = 0.0
        self.w = 0.0
        self.rate = rate
        self.odom_enabled = True
        self.lock = threading.Lock()
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=10)
        self.map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd, queue_size=10)
        rospy.Subscriber("~stop_odom", Bool, self.on_stop_odom, queue_size=1)

    def on_cmd(self, msg: Twist) -> None:
        """Store the commanded velocity (m/s, rad/s); non-finite commands stop the robot."""
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            rospy.logwarn("fake_robot: non-finite cmd_vel ignored, stopping")
            v, w = 0.0, 0.0
        with self.lock:
            self.v, self.w = v, w

    def on_stop_odom(self, msg: Bool) -> None:
        """Stop (True) or resume (False) publishing odom."""
        self.odom_enabled = not msg.data
        rospy.loginfo("fake_robot: odom %s", "stopped" if msg.data else "resumed")

    def publish_static(self) -> None:
        """Latched map and the identity map -> odom transform."""
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "map"
        t.child_frame_id = "odom"
        t.transform.rotation.w = 1.0
        transforms = [t]
        if self.static_pose:
            b = TransformStamped()
            b.header.stamp = rospy.Time.now()
            b.header.frame_id = "odom"
            b.child_frame_id = "base_link"
            b.transform.translation.x = self.x
            b.transform.translation.y = self.y
            b.transform.rotation.z = math.sin(self.yaw / 2.0)
            b.transform.rotation.w = math.cos(self.yaw / 2.0)
            transforms.append(b)
        self.static_tf.sendTransform(transforms)
        grid = room_map()
        grid.header.stamp = rospy.Time.now()
        self.map_pub.publish(grid)

    def step(self, dt: float, tick: int) -> None:
        """Integrate for dt seconds and publish odom/TF (every tick) and the scan (every 5th tick)."""
        with self.lock:
            v, w = self.v, self.w
        self.x += v * dt * math.cos(self.yaw)
        self.y += v * dt * math.sin(self.yaw)
        self.yaw += w * dt
        now = rospy.Time.now()
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id = "odom"
        t.child_frame_id = "base_link"
        t.transform.translation.x = self.x
        t.transform.translation.y = self.y
        t.transform.rotation.z = math.sin(self.yaw / 2.0)
        t.transform.rotation.w = math.cos(self.yaw / 2.0)
        if not self.static_pose:
            self.tf.sendTransform(t)
        if self.odom_enabled:
            odom = Odometry()
            odom.header.stamp = now
            odom.header.frame_id = "odom"
            odom.child_frame_id = "base_link"
            odom.pose.pose.position.x = self.x
            odom.pose.pose.position.y = self.y
            odom.pose.pose.orientation = t.transform.rotation
            odom.twist.twist.linear.x = v
            odom.twist.twist.angular.z = w
            self.odom_pub.publish(odom)
        if tick % 5 == 0:
            scan = LaserScan()
            scan.header.stamp = now
            scan.header.frame_id = "base_link"
            scan.angle_min, scan.angle_max = -math.pi / 2, math.pi / 2
            scan.angle_increment = math.pi / 90
            scan.range_min, scan.range_max = 0.05, 10.0
            scan.ranges = [float("inf")] * 91
            self.scan_pub.publish(scan)

    def spin(self) -> None:
        """Run until shutdown."""
        self.publish_static()
        rate = rospy.Rate(self.rate)
        tick = 0
        while not rospy.is_shutdown():
            self.step(1.0 / self.rate, tick)
            tick += 1
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break


def main() -> None:
    """Entry point (argparse for --help; ROS remapping arguments are passed through)."""
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--x", type=float, default=1.0, help="start x in odom (m)")
    parser.add_argument("--y", type=float, default=1.0, help="start y in odom (m)")
    parser.add_argument("--yaw", type=float, default=0.0, help="start yaw (rad)")
    parser.add_argument("--rate", type=float, default=50.0, help="integration rate (Hz)")
    parser.add_argument("--static-tf", action="store_true",
                        help="odom -> base_link once on /tf_static (the start pose), never on /tf")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("fake_robot")
    FakeRobot(args.x, args.y, args.yaw, args.rate, args.static_tf).spin()


if __name__ == "__main__":
    main()
