"""The ``simulator`` node: steps :class:`~social_sim.core.simulation.Simulation` and publishes it (REP-103/105).

Publishes ``/clock`` (the node is the time source: run everything with ``use_sim_time``), TF
``map -> odom -> base_link`` every step, static TF ``base_link -> laser`` and
``base_link -> camera_link -> camera_color_optical_frame``, ``/odom``, ``/scan``, latched ``/map``,
``/sim/people`` (ground truth), ``/camera_people``, ``/sim/markers``, latched ``/sim/robot_collisions``
(std_msgs/UInt32, number of contacts so far) and latched ``/sim/goal`` (when the scenario has one);
subscribes ``cmd_vel``. Pacing uses the wall clock: simulated time advances ``real_time_factor``
times as fast as wall time (0 = as fast as possible).

With ``~hold_people_until_goal`` the pedestrians stand at their start (clock, TF, map, sensors and the
robot run) until the first goal arrives on ``move_base/goal`` (move_base_msgs/MoveBaseActionGoal: the
action's goal topic, where the navigator also re-publishes ``move_base_simple/goal``) or on
``move_base_simple/goal`` (geometry_msgs/PoseStamped, rviz's "2D Nav Goal"); their script times count
from that goal (:meth:`Simulation.release_people`).
"""
from __future__ import annotations

import sys
import threading
import time
from pathlib import Path

import rospy
import tf2_ros
from geometry_msgs.msg import PoseStamped, Twist
from human_tracker.msg import Detections, People
from social_common.params import ParameterError, from_mapping
from move_base_msgs.msg import MoveBaseActionGoal
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import UInt32
from visualization_msgs.msg import MarkerArray

from social_sim.core.camera import OPTICAL_FRAME
from social_sim.core.node_params import SimulatorNodeParams
from social_sim.core.occupancy import rasterise
from social_sim.core.scenario import load_scenario
from social_sim.core.simulation import Simulation
from social_sim.core.yaml_fields import WorldFileError

from . import conversions as conv

DEFAULT_SCENARIO = Path(__file__).resolve().parents[3] / "worlds" / "corridor_standing_person.yaml"
#: Falling this far behind the requested real-time factor resets the pacing (and logs it), s.
MAX_LAG = 1.0


class SimulatorNode:
    """Owns the simulation, the publishers and the pacing loop."""

    def __init__(self, params: SimulatorNodeParams) -> None:
        self.params = params
        path = Path(params.scenario) if params.scenario else DEFAULT_SCENARIO
        self.scenario = load_scenario(path)
        self.sim = Simulation(self.scenario, params.seed if params.seed >= 0 else None,
                              hold_people=params.hold_people_until_goal)
        self._lock = threading.Lock()
        rospy.loginfo("social_sim: scenario %s (%s), seed %d, %d pedestrians, real_time_factor %.2f",
                      self.scenario.name, path, self.sim.seed, len(self.scenario.pedestrians),
                      params.real_time_factor)
        self.pub_clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.pub_scan = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.pub_odom = rospy.Publisher("odom", Odometry, queue_size=10)
        self.pub_people = rospy.Publisher("sim/people", People, queue_size=10)
        self.pub_camera = rospy.Publisher("camera_people", Detections, queue_size=10)
        self.pub_markers = rospy.Publisher("sim/markers", MarkerArray, queue_size=2)
        self.pub_collisions = rospy.Publisher("sim/robot_collisions", UInt32, queue_size=1, latch=True)
        self.pub_map = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.pub_goal = rospy.Publisher("sim/goal", PoseStamped, queue_size=1, latch=True)
        self.tf = tf2_ros.TransformBroadcaster()
        self.tf_static = tf2_ros.StaticTransformBroadcaster()
        self._next_marker = 0.0
        self._publish_once()
        self.sub_cmd = rospy.Subscriber("cmd_vel", Twist, self._on_cmd_vel, queue_size=10)
        self.sub_goals = []
        if params.hold_people_until_goal:
            rospy.loginfo("social_sim: the people wait at their start until a goal is given (rviz's 2D Nav Goal, "
                          "move_base/goal or move_base_simple/goal)")
            self.sub_goals = [
                rospy.Subscriber("move_base/goal", MoveBaseActionGoal, lambda _: self._on_goal("move_base/goal"),
                                 queue_size=1),
                rospy.Subscriber("move_base_simple/goal", PoseStamped,
                                 lambda _: self._on_goal("move_base_simple/goal"), queue_size=1)]

    def _publish_once(self) -> None:
        t = self.sim.time
        lidar, cam = self.scenario.lidar, self.scenario.camera
        self.tf_static.sendTransform([
            conv.transform(t, conv.BASE_FRAME, conv.LASER_FRAME, lidar.mount_x, lidar.mount_y, lidar.mount_z,
                           conv.yaw_quaternion(lidar.mount_yaw)),
            conv.transform(t, conv.BASE_FRAME, conv.CAMERA_FRAME, cam.mount_x, cam.mount_y, cam.mount_z,
                           conv.yaw_quaternion(cam.mount_yaw)),
            conv.transform(t, conv.CAMERA_FRAME, OPTICAL_FRAME, 0.0, 0.0, 0.0, conv.OPTICAL_ROTATION)])
        grid = rasterise(self.scenario.world, self.params.map_resolution, self.params.map_include_clutter,
                         self.params.map_margin)
        self.pub_map.publish(conv.occupancy_grid(t, grid))
        self.pub_collisions.publish(UInt32(0))
        if self.scenario.robot_goal is not None:
            goal = PoseStamped()
            goal.header.stamp = conv.stamp(t)
            goal.header.frame_id = conv.MAP_FRAME
            gx, gy, gyaw = self.scenario.robot_goal
            goal.pose.position.x, goal.pose.position.y = gx, gy
            goal.pose.orientation = conv.yaw_quaternion(gyaw)
            self.pub_goal.publish(goal)
        self._publish_clock()
        self._publish_state()

    def _on_cmd_vel(self, msg: Twist) -> None:
        with self._lock:
            result = self.sim.command(msg.linear.x, msg.angular.z)
        if not result.accepted:
            rospy.logwarn_throttle(2.0, f"social_sim: {result.reason}")

    def _on_goal(self, topic: str) -> None:
        with self._lock:
            released, t = self.sim.release_people(), self.sim.time
        if released:
            rospy.loginfo("social_sim: goal on %s at t=%.2f s: the people start now (their script times count "
                          "from here)", topic, t)
            for sub in self.sub_goals:
                sub.unregister()

    def _publish_clock(self) -> None:
        self.pub_clock.publish(Clock(clock=conv.stamp(self.sim.time)))

    def _publish_state(self) -> None:
        t, robot = self.sim.time, self.sim.robot
        self.tf.sendTransform([conv.planar_transform(t, conv.MAP_FRAME, conv.ODOM_FRAME, robot.map_to_odom()),
                               conv.planar_transform(t, conv.ODOM_FRAME, conv.BASE_FRAME, robot.odom_pose())])
        self.pub_odom.publish(conv.odometry(t, robot.odom_pose(), robot.state.v, robot.state.w))
        state = self.sim.people()
        self.pub_people.publish(conv.people(t, state))
        rate = self.params.marker_rate_hz
        if rate > 0.0 and t + 1e-9 >= self._next_marker:
            self._next_marker = t + 1.0 / rate
            self.pub_markers.publish(conv.markers(t, self.scenario.world, state))

    def step(self) -> None:
        """One simulation step and everything it produced."""
        with self._lock:
            out = self.sim.step()
        self._publish_clock()
        self._publish_state()
        for scan in out.scans:
            self.pub_scan.publish(conv.laser_scan(scan, self.scenario.lidar.rate_hz))
        for frame in out.camera_frames:
            self.pub_camera.publish(conv.detections(frame))
        for event in out.collisions:
            rospy.logwarn(f"social_sim: robot collision with {event.kind} {event.object_id} at t={event.time:.2f} s, "
                          f"robot at ({event.position[0]:.2f}, {event.position[1]:.2f})")
        if out.collisions:
            self.pub_collisions.publish(UInt32(len(self.sim.robot.collisions)))

    def spin(self) -> None:
        """Step until shutdown, paced to ``real_time_factor``."""
        rtf = self.params.real_time_factor
        wall0, sim0 = time.monotonic(), self.sim.time
        while not rospy.is_shutdown():
            if self.params.exit_at_time_limit and self.sim.done:
                rospy.loginfo("social_sim: time limit %.1f s reached, shutting down", self.scenario.time_limit)
                rospy.signal_shutdown("time limit reached")
                break
            self.step()
            if rtf <= 0.0:
                continue
            ahead = (self.sim.time - sim0) / rtf - (time.monotonic() - wall0)
            if ahead > 0.0:
                time.sleep(ahead)
            elif ahead < -MAX_LAG:
                rospy.logwarn_throttle(10.0, f"social_sim: cannot keep real_time_factor {rtf:g}; running as fast "
                                             "as possible")
                wall0, sim0 = time.monotonic(), self.sim.time


def main() -> None:
    rospy.init_node("simulator")
    try:
        raw = rospy.get_param("~")
    except KeyError:
        raw = {}
    try:
        params = from_mapping(SimulatorNodeParams, raw, rospy.get_name())
        node = SimulatorNode(params)
    except (ParameterError, WorldFileError) as exc:
        rospy.logfatal(f"social_sim: {exc}")
        sys.exit(2)
    node.spin()
