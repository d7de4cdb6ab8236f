"""Core results -> ROS messages (no logic beyond unit/frame bookkeeping)."""
from __future__ import annotations

from typing import List, Tuple

import numpy as np
import rospy
from geometry_msgs.msg import Point, Quaternion, TransformStamped, Vector3
from human_tracker.msg import Detection, Detections, People, Person
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from social_common.rotation import quaternion_from_yaw
from social_sim.core.camera import OPTICAL_FRAME, CameraFrame
from social_sim.core.occupancy import OccupancyGrid as CoreGrid
from social_sim.core.pedestrians import PeopleState
from social_sim.core.raycast import Scan
from social_sim.core.world import World

MAP_FRAME, ODOM_FRAME, BASE_FRAME = "map", "odom", "base_link"
LASER_FRAME, CAMERA_FRAME = "laser", "camera_link"
#: camera_link (x fwd, y left, z up) -> optical (z fwd, x right, y down): roll -90 deg, yaw -90 deg.
OPTICAL_ROTATION = Quaternion(-0.5, 0.5, -0.5, 0.5)
#: Persons slower than this are flagged is_static in the ground truth, m/s.
STATIC_SPEED = 0.1


def stamp(t: float) -> rospy.Time:
    """Simulated seconds -> rospy.Time."""
    return rospy.Time.from_sec(max(0.0, t))


def yaw_quaternion(yaw: float) -> Quaternion:
    """``geometry_msgs/Quaternion`` of a rotation about z by ``yaw`` (rad)."""
    return Quaternion(*quaternion_from_yaw(yaw))


def transform(t: float, parent: str, child: str, x: float, y: float, z: float, rotation: Quaternion) -> TransformStamped:
    msg = TransformStamped()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = parent
    msg.child_frame_id = child
    msg.transform.translation = Vector3(x, y, z)
    msg.transform.rotation = rotation
    return msg


def planar_transform(t: float, parent: str, child: str, pose: Tuple[float, float, float]) -> TransformStamped:
    return transform(t, parent, child, pose[0], pose[1], 0.0, yaw_quaternion(pose[2]))


def laser_scan(scan: Scan, rate_hz: float) -> LaserScan:
    msg = LaserScan()
    msg.header.stamp = stamp(scan.stamp)
    msg.header.frame_id = LASER_FRAME
    msg.angle_min = scan.angle_min
    msg.angle_increment = scan.angle_increment
    msg.angle_max = scan.angle_min + scan.angle_increment * (len(scan.ranges) - 1)
    msg.time_increment = 0.0            # snapshot scan: all beams at the stamp
    msg.scan_time = 1.0 / rate_hz
    msg.range_min, msg.range_max = scan.range_min, scan.range_max
    msg.ranges = scan.ranges.tolist()
    return msg


def odometry(t: float, pose: Tuple[float, float, float], v: float, w: float) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    msg.pose.pose.position = Point(pose[0], pose[1], 0.0)
    msg.pose.pose.orientation = yaw_quaternion(pose[2])
    msg.twist.twist.linear.x = v
    msg.twist.twist.angular.z = w
    cov = np.diag([1e-4, 1e-4, 1e6, 1e6, 1e6, 1e-3]).ravel().tolist()   # planar: z/roll/pitch unknown
    msg.pose.covariance = cov
    msg.twist.covariance = cov
    return msg


def people(t: float, state: PeopleState) -> People:
    msg = People()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = MAP_FRAME
    for pid, pos, vel in zip(state.ids, state.positions, state.velocities):
        p = Person()
        p.id = int(pid)
        p.position = Point(float(pos[0]), float(pos[1]), 0.0)
        p.velocity = Vector3(float(vel[0]), float(vel[1]), 0.0)
        p.covariance = [0.0] * 16       # ground truth
        p.confidence = 1.0
        p.sources = 0
        p.is_static = bool(np.hypot(*vel) < STATIC_SPEED)
        msg.people.append(p)
    return msg


def detections(frame: CameraFrame) -> Detections:
    msg = Detections()
    msg.header.stamp = stamp(frame.stamp)
    msg.header.frame_id = OPTICAL_FRAME
    for d in frame.detections:
        det = Detection()
        det.position = Point(*(float(v) for v in d.position))
        det.covariance = [float(v) for v in d.covariance.ravel()]   # over optical (x, z), m^2
        det.confidence = d.confidence
        det.source = Detection.SOURCE_CAMERA
        msg.detections.append(det)
    return msg


def occupancy_grid(t: float, grid: CoreGrid) -> OccupancyGrid:
    msg = OccupancyGrid()
    msg.header.stamp = stamp(t)
    msg.header.frame_id = MAP_FRAME
    msg.info.map_load_time = stamp(t)
    msg.info.resolution = grid.resolution
    msg.info.height, msg.info.width = grid.data.shape
    msg.info.origin.position = Point(grid.origin[0], grid.origin[1], 0.0)
    msg.info.origin.orientation.w = 1.0
    msg.data = grid.data.ravel().tolist()
    return msg


def _marker(t: float, ns: str, mid: int, mtype: int, rgba: Tuple[float, float, float, float]) -> Marker:
    m = Marker()
    m.header.stamp = stamp(t)
    m.header.frame_id = MAP_FRAME
    m.ns, m.id, m.type, m.action = ns, mid, mtype, Marker.ADD
    m.pose.orientation.w = 1.0
    m.color = ColorRGBA(*rgba)
    return m


def markers(t: float, world: World, state: PeopleState, person_height: float = 1.7) -> MarkerArray:
    """Walls and box outlines as line lists, clutter and legs as cylinders, people as bodies + id labels."""
    out: List[Marker] = []
    for ns, keep, rgba in (("walls", world.seg_is_wall, (0.3, 0.3, 0.3, 1.0)),
                           ("boxes", ~world.seg_is_wall, (0.6, 0.4, 0.2, 1.0))):
        m = _marker(t, ns, 0, Marker.LINE_LIST, rgba)
        m.scale.x = 0.05
        for a, b in zip(world.seg_a[keep], world.seg_b[keep]):
            m.points += [Point(float(a[0]), float(a[1]), 0.0), Point(float(b[0]), float(b[1]), 0.0)]
        if m.points:
            out.append(m)
    for k, (cx, cy, r) in enumerate(world.circles):
        m = _marker(t, "clutter", k, Marker.CYLINDER, (0.6, 0.4, 0.2, 1.0))
        h = float(min(world.circle_height[k], 2.5))
        m.pose.position = Point(float(cx), float(cy), h / 2.0)
        m.scale = Vector3(2.0 * r, 2.0 * r, h)
        out.append(m)
    for k, (pid, pos) in enumerate(zip(state.ids, state.positions)):
        body = _marker(t, "people", int(pid), Marker.CYLINDER, (0.1, 0.5, 0.9, 0.4))
        body.pose.position = Point(float(pos[0]), float(pos[1]), person_height / 2.0 + 0.4)
        body.scale = Vector3(0.4, 0.4, person_height - 0.8)
        label = _marker(t, "people_ids", int(pid), Marker.TEXT_VIEW_FACING, (1.0, 1.0, 1.0, 1.0))
        label.pose.position = Point(float(pos[0]), float(pos[1]), person_height + 0.2)
        label.scale.z = 0.3
        label.text = str(int(pid))
        out += [body, label]
        for leg in range(2):
            m = _marker(t, "legs", 2 * int(pid) + leg, Marker.CYLINDER, (0.1, 0.3, 0.8, 1.0))
            lx, ly = state.legs[k, leg]
            m.pose.position = Point(float(lx), float(ly), 0.4)
            d = 2.0 * float(state.leg_radius[k])
            m.scale = Vector3(d, d, 0.8)
            out.append(m)
    return MarkerArray(markers=out)
