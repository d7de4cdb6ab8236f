#!/usr/bin/env python3
"""Paper scenario 2: the walking person's egg-shaped zone is in the navigator's costmap (more cost
1.5 m ahead of the person than 1.5 m behind) and the robot passes behind the person or yields."""
import math
import sys
import threading
import unittest
from pathlib import Path

import numpy as np
import rospy
import rostest
import tf2_ros
from nav_msgs.msg import OccupancyGrid

from human_tracker.msg import People
from social_eval.core.eval_params import load_eval_params
from social_eval.core.metrics import OUTCOME_SUCCESS, compute_metrics
from social_eval.core.personal_space import load_personal_space_params
from social_eval.ros.recorder import record_episode

ROOT = Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "social_sim" / "worlds" / "crossing_person.yaml"
#: Distance ahead of / behind the walking person where the costmap is compared, m.
PROBE = 1.5
#: The person counts as walking above this speed, m/s.
WALKING = 0.5


class CostmapProbe:
    """Costmap value PROBE m ahead of and behind the walking person, for every published grid.

    The person is taken as the social layer saw it: the fused track on ``people_topic`` (the tracker's
    position lags the truth by its latency, which would shift the probes), or the ground truth when
    the layer is fed ``/sim/people``.
    """

    def __init__(self, topic: str, people_topic: str) -> None:
        self.samples = []  # (t, ahead occupancy, behind occupancy)
        self._people = None
        self._lock = threading.Lock()
        self._tf = tf2_ros.Buffer()
        self._listener = tf2_ros.TransformListener(self._tf)
        rospy.Subscriber(people_topic, People, self._on_people, queue_size=5)
        rospy.Subscriber(topic, OccupancyGrid, self._on_grid, queue_size=2, buff_size=2 ** 22)

    def _on_people(self, msg):
        with self._lock:
            self._people = msg

    def _on_grid(self, grid):
        with self._lock:
            people = self._people
        if people is None or not people.people:
            return
        walking = [q for q in people.people if math.hypot(q.velocity.x, q.velocity.y) >= WALKING]
        if not walking:
            return
        person = walking[0]
        v = np.array([person.velocity.x, person.velocity.y])
        speed = float(np.hypot(*v))
        try:
            tf = self._tf.lookup_transform(grid.header.frame_id, people.header.frame_id, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            return
        q = tf.transform.rotation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
        shift = np.array([tf.transform.translation.x, tf.transform.translation.y])
        p = rot @ np.array([person.position.x, person.position.y]) + shift
        u = rot @ (v / speed)
        values = []
        info = grid.info
        data = np.array(grid.data, dtype=np.int16).reshape(info.height, info.width)
        for point in (p + PROBE * u, p - PROBE * u):
            i = int((point[0] - info.origin.position.x) / info.resolution)
            j = int((point[1] - info.origin.position.y) / info.resolution)
            if not (0 <= i < info.width and 0 <= j < info.height):
                return
            values.append(int(data[j, i]))
        if max(values) >= 99:
            # Inscribed or lethal: a wall, the person's own legs in the obstacle layer or their
            # inflation decide that cell, not the personal-space shape.
            return
        self.samples.append((grid.header.stamp.to_sec(), values[0], values[1]))


class CrossingPerson(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("crossing_person_test")
        cls.space = load_personal_space_params(ROOT / "config" / "social_layer.yaml")
        cls.params = load_eval_params(ROOT / "config" / "social_eval.yaml")
        use_tracker = bool(rospy.get_param("~use_tracker", True))
        cls.probe = CostmapProbe("/navigator/local_costmap/costmap", "/people" if use_tracker else "/sim/people")
        cls.trace = record_episode(str(SCENARIO), -1, True, use_tracker, cls.params, server_timeout=60.0)

    def setUp(self):
        self.assertIsNotNone(self.trace, "the graph never got ready (no move_base server or no clock)")

    def test_egg_is_visible_in_the_costmap_ahead_of_the_walking_person(self):
        samples = self.probe.samples
        self.assertGreaterEqual(len(samples), 3, f"only {len(samples)} costmaps while the person walked nearby")
        ahead = np.array([s[1] for s in samples])
        behind = np.array([s[2] for s in samples])
        # occupancy 1 + 97 (c - 1) / 251: the formula gives c = 190 (73) ahead and 82 (32) behind at
        # 1 m/s. Other costs (inflation of walls, the robot's own scan) can lift a single probe, so the
        # egg must show in most grids and clearly in the median.
        summary = f"ahead {ahead.tolist()} behind {behind.tolist()}"
        self.assertGreaterEqual(float(np.mean(ahead > behind)), 0.8, summary)
        self.assertGreaterEqual(float(np.median(ahead - behind)), 15, summary)
        self.assertGreater(float(np.median(ahead)), 40, summary)

    def test_robot_reaches_the_goal_without_touching_the_person(self):
        m = compute_metrics(self.trace, self.space, self.params)
        self.assertEqual(m.outcome, OUTCOME_SUCCESS, f"{m}")
        self.assertGreater(m.min_person_distance, self.space.body_radius + self.trace.info.robot_radius)

    def test_robot_passes_behind_the_person_or_yields(self):
        t, robot = self.trace.t, self.trace.robot_pose
        person = self.trace.people_xy[:, 0]
        # the moment the person crosses the robot's lane (its y passes the robot's y)
        crossed = np.flatnonzero(np.isfinite(person[:, 1]) & (person[:, 1] >= robot[:, 1]))
        self.assertGreater(len(crossed), 0, "the person never crossed the robot's lane")
        k = crossed[0]
        passes_behind = robot[k, 0] < person[k, 0]
        near_ahead = (np.hypot(*(person - robot[:, :2]).T) < 2.0) & (person[:, 0] > robot[:, 0])
        yielded = bool(np.any(np.abs(self.trace.robot_twist[near_ahead, 0]) < 0.05))
        self.assertTrue(passes_behind or yielded,
                        f"at t = {t[k]:.1f} s the robot was at x = {robot[k, 0]:.2f} m, the person at "
                        f"x = {person[k, 0]:.2f} m, and the robot never stopped for it")


if __name__ == "__main__":
    rostest.rosrun("social_eval", "crossing_person", CrossingPerson, sys.argv)
