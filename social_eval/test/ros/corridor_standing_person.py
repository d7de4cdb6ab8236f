#!/usr/bin/env python3
"""Paper scenario 1: with the social layer the robot detours around the standing person's round zone,
reaches the goal, never enters the body radius and keeps farther away than without the layer."""
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np
import rospy
import rostest

from social_eval.core.eval_params import load_eval_params
from social_eval.core.metrics import OUTCOME_SUCCESS, compute_metrics
from social_eval.core.personal_space import load_personal_space_params
from social_eval.ros.launcher import EpisodeRequest, run_episode

ROOT = Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "social_sim" / "worlds" / "corridor_standing_person.yaml"
PERSON = np.array([8.0, 0.7])


def navigator_missing() -> str:
    """Why the navigator cannot run ("" when it can)."""
    found = subprocess.run(["catkin_find", "--libexec", "dwa_social", "navigator"], capture_output=True, text=True)
    return "" if found.returncode == 0 and found.stdout.strip() else "dwa_social has no navigator executable"


class CorridorStandingPerson(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("corridor_standing_person_test")
        reason = navigator_missing()
        if reason:
            raise unittest.SkipTest(reason)
        rtf = float(rospy.get_param("~real_time_factor", 2.0))
        tracker = bool(rospy.get_param("~use_tracker", True))
        out = Path(rospy.get_param("~output_dir", "/tmp/social_eval_rostest")) / "corridor"
        cls.space = load_personal_space_params(ROOT / "config" / "social_layer.yaml")
        cls.params = load_eval_params(ROOT / "config" / "social_eval.yaml")
        cls.runs = {}
        for social in (True, False):
            name = "social" if social else "ablation"
            request = EpisodeRequest(SCENARIO, -1, social, tracker, rtf, out / f"{name}.npz", out / f"{name}.log",
                                     timeout=60.0 / rtf + 40.0)
            run = run_episode(request)
            cls.runs[social] = run
            rospy.loginfo(f"corridor {name}: {run.error or 'recorded'} in {run.wall_time:.0f} s wall")

    def trace(self, social):
        run = self.runs[social]
        self.assertIsNotNone(run.trace, f"no episode recorded: {run.error} (log {run.request.log})")
        return run.trace

    def test_social_robot_reaches_the_goal_without_entering_the_body_radius(self):
        trace = self.trace(True)
        m = compute_metrics(trace, self.space, self.params)
        self.assertEqual(m.outcome, OUTCOME_SUCCESS, f"{m}")
        # the robot's footprint never overlaps the person's lethal body disc
        self.assertGreater(m.min_person_distance, self.space.body_radius + trace.info.robot_radius)

    def test_social_robot_detours_away_from_the_person(self):
        trace = self.trace(True)
        beside = np.abs(trace.robot_pose[:, 0] - PERSON[0]) < 0.5
        self.assertTrue(beside.any(), "the robot never came past the person")
        # the person stands at y = +0.7: the robot passes on the other side of the centre line
        self.assertLess(trace.robot_pose[beside, 1].max(), -0.3)

    def test_closest_approach_is_larger_than_without_the_social_layer(self):
        social = compute_metrics(self.trace(True), self.space, self.params)
        ablation = compute_metrics(self.trace(False), self.space, self.params)
        self.assertGreater(social.min_person_distance, ablation.min_person_distance + 0.2,
                           f"with {social.min_person_distance:.2f} m, without {ablation.min_person_distance:.2f} m")
        self.assertLess(social.intrusion_time, ablation.intrusion_time + 1e-9)


if __name__ == "__main__":
    rostest.rosrun("social_eval", "corridor_standing_person", CorridorStandingPerson, sys.argv)
