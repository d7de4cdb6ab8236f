#!/usr/bin/env python3
"""rostest of costmap_node: static map + social layer wiring, expiry, clearing and bad parameters."""
import math
import subprocess
import time
import unittest

import rospy
import rostest
from human_tracker.msg import People, Person
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Log

AMPLITUDE, CUTOFF, SIGMA_STATIC = 252.0, 10.0, 0.5


def occupancy_of(cost):
    """costmap_2d's cost -> OccupancyGrid translation."""
    if cost == 0:
        return 0
    if cost == 253:
        return 99
    if cost == 254:
        return 100
    return 1 + (97 * (cost - 1)) // 251


class CostmapNodeTest(unittest.TestCase):
    def setUp(self):
        self.grid = None
        self.updates = 0
        self.logs = []
        rospy.Subscriber("/rosout", Log, self._on_log)
        rospy.Subscriber("/costmap/costmap", OccupancyGrid, self._on_grid)
        rospy.Subscriber("/costmap/costmap_updates", OccupancyGridUpdate, self._on_update)
        self.people_pub = rospy.Publisher("/people", People, queue_size=1)
        self.map_pub = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        m = OccupancyGrid()
        m.header.frame_id = "map"
        m.info.resolution = 0.05
        m.info.width, m.info.height = 120, 80  # 6 x 4 m
        m.info.origin.orientation.w = 1.0
        data = [0] * (120 * 80)
        for i in range(120):  # walls along the bottom and top edges
            data[i] = 100
            data[79 * 120 + i] = 100
        data[40 * 120 + 110] = -1  # one unknown cell
        m.data = data
        self.map_pub.publish(m)

    def _on_log(self, msg):
        if msg.name == "/costmap":
            self.logs.append((time.time(), msg.msg))

    def _on_grid(self, msg):
        msg.data = list(msg.data)
        self.grid = msg

    def _on_update(self, u):
        """Patch the full grid with an incremental update, as rviz does."""
        if self.grid is None:
            return
        w = self.grid.info.width
        for row in range(u.height):
            start = (u.y + row) * w + u.x
            self.grid.data[start:start + u.width] = u.data[row * u.width:(row + 1) * u.width]
        self.updates += 1

    def value_at(self, x, y):
        g = self.grid
        i = int((x - g.info.origin.position.x) / g.info.resolution)
        j = int((y - g.info.origin.position.y) / g.info.resolution)
        return g.data[j * g.info.width + i]

    def publish_people(self, people, stamp=None):
        msg = People()
        msg.header.frame_id = "map"
        msg.header.stamp = stamp or rospy.Time.now()
        for k, (x, y, vx, vy) in enumerate(people):
            p = Person()
            p.id = k
            p.position.x, p.position.y = x, y
            p.velocity.x, p.velocity.y = vx, vy
            msg.people.append(p)
        self.people_pub.publish(msg)

    def wait_for(self, predicate, people=None, timeout=15.0):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if people is not None:
                self.publish_people(people)
            if self.grid is not None and predicate():
                return True
            time.sleep(0.1)
        return False

    def test_standing_and_walking_people_then_empty_then_stale(self):
        standing = (1.025, 2.025, 0.0, 0.0)
        walking = (4.025, 2.025, 1.0, 0.0)  # 1 m/s along +x: sigma_h 2.0, sigma_r 1.0
        people = [standing, walking]
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 100, people),
                        "standing person's body never became lethal")
        # Static map walls are lethal and the unknown cell is unknown.
        self.assertEqual(self.value_at(3.0, 0.01), 100)
        # Round Gaussian of the standing person at 0.5 m.
        d = 0.5
        cost = math.floor(AMPLITUDE * math.exp(-d * d / (2 * SIGMA_STATIC ** 2)) + 0.5)
        self.assertEqual(self.value_at(1.025 + d, 2.025), occupancy_of(cost))
        self.assertEqual(self.value_at(1.025, 2.025 - d), occupancy_of(cost))
        # Egg of the walking person: 1 m in front costs more than 1 m behind.
        front, rear = self.value_at(5.025, 2.025), self.value_at(3.025, 2.025)
        expected_front = math.floor(AMPLITUDE * math.exp(-1.0 / (2 * 2.0 ** 2)) + 0.5)
        expected_rear = math.floor(AMPLITUDE * math.exp(-1.0 / (2 * 1.0 ** 2)) + 0.5)
        self.assertEqual(front, occupancy_of(expected_front))
        self.assertEqual(rear, occupancy_of(expected_rear))
        self.assertGreater(front, rear)
        self.assertGreater(self.updates, 0, "no incremental ~costmap_updates were received")

        # An empty People clears the layer.
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 0 and self.value_at(5.025, 2.025) == 0,
                                      []), "empty People did not clear the layer")

        # People stamped 5 s ago are older than keep_time (1 s): nothing is drawn.
        self.publish_people([standing], stamp=rospy.Time.now() - rospy.Duration(5.0))
        time.sleep(1.0)
        self.assertEqual(self.value_at(1.025, 2.025), 0, "stale people were drawn")

        # People who stop being published expire after keep_time.
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 100, [standing]))
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 0, None, timeout=5.0),
                        "people did not expire after keep_time")

    def test_bad_parameter_refuses_to_start_naming_it(self):
        rospy.set_param("/bad_costmap/plugins", [{"name": "social", "type": "social_layer::SocialLayer"}])
        rospy.set_param("/bad_costmap/social/amplitude", 300.0)
        rospy.set_param("/bad_costmap/global_frame", "map")
        proc = subprocess.run(["rosrun", "social_layer", "costmap_node", "__name:=bad_costmap"],
                              capture_output=True, text=True, timeout=30)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("amplitude", proc.stdout + proc.stderr)
        rospy.set_param("/bad_costmap/social/amplitude", 200.0)
        rospy.set_param("/bad_costmap/resolution", 0.0)
        proc = subprocess.run(["rosrun", "social_layer", "costmap_node", "__name:=bad_costmap"],
                              capture_output=True, text=True, timeout=30)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("resolution", proc.stdout + proc.stderr)
        rospy.set_param("/bad_costmap/resolution", 0.05)
        # An empty topic would resolve to the layer's namespace and subscribe to nothing useful.
        rospy.set_param("/bad_costmap/social/people_topic", "")
        self.assert_refused_naming("/bad_costmap/social/people_topic")
        rospy.set_param("/bad_costmap/social/people_topic", "/people")
        # Two layers of one name would share a parameter namespace.
        rospy.set_param("/bad_costmap/plugins", [{"name": "social", "type": "social_layer::SocialLayer"},
                                                 {"name": "social", "type": "social_layer::InflationLayer"}])
        self.assert_refused_naming("/bad_costmap/plugins", "'social' twice")

    def assert_refused_naming(self, *texts):
        """costmap_node __name:=bad_costmap exits non-zero within 20 s and its output contains ``texts``."""
        try:
            proc = subprocess.run(["rosrun", "social_layer", "costmap_node", "__name:=bad_costmap"],
                                  capture_output=True, text=True, timeout=20)
        except subprocess.TimeoutExpired:
            self.fail(f"costmap_node started (did not refuse) with {texts}")
        self.assertNotEqual(proc.returncode, 0)
        for t in texts:
            self.assertIn(t, proc.stdout + proc.stderr)

    def test_implausible_people_are_not_drawn_and_warned_per_kind(self):
        standing = (1.025, 2.025, 0.0, 0.0)
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 100, [standing]),
                        "standing person's body never became lethal")
        self.logs.clear()
        # 1e6 m/s: its egg (sigma_h 2e6 m) painted the whole grid; 1e200 m: the update box spanned it all.
        fast, far = (3.0, 2.0, 1e6, 0.0), (1e200, 0.0, 0.0, 0.0)
        end = time.time() + 3.0
        while time.time() < end:
            self.publish_people([standing, fast, far])
            time.sleep(0.1)
        self.assertEqual(self.value_at(1.025, 2.025), 100, "the plausible person was lost")
        self.assertEqual(self.value_at(3.0, 3.0), 0, "the 1e6 m/s person painted the costmap")
        self.assertEqual(self.value_at(5.5, 1.0), 0, "the 1e6 m/s person painted the costmap")
        fast_warn = [t for t, m in self.logs if "faster than max_person_speed" in m]
        far_warn = [t for t, m in self.logs if "farther than max_person_range" in m]
        self.assertTrue(fast_warn, f"no warning for the too-fast person: {self.logs[-5:]}")
        self.assertTrue(far_warn, f"no warning for the too-far person (hidden by the other?): {self.logs[-5:]}")
        self.assertLessEqual(len(fast_warn), 1, "the per-kind warning is not throttled")
        self.assertTrue(self.wait_for(lambda: self.value_at(1.025, 2.025) == 0, []))


if __name__ == "__main__":
    rospy.init_node("costmap_node_rostest")
    rostest.rosrun("social_layer", "costmap_node", CostmapNodeTest)
