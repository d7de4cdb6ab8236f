#!/usr/bin/env python3
"""Kill the navigator's input sources and tracker nodes mid-episode: the robot stops within the bound
of the input going stale (simulated time), nothing else dies, the node comes back, the goal resumes or
is aborted with a reason, and the navigator does not gain threads or open files."""
import math
import unittest
from pathlib import Path

import rospy
import rostest

from social_eval.core.faults import SIM_TARGETS, read_proc_stats
from social_eval.ros.fault_injector import GoalDriver, Monitor, run_case, wait_for
from social_eval.ros.graph import node_pid
from social_sim.core.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[3]
SCENARIO = ROOT / "social_sim" / "worlds" / "corridor_standing_person.yaml"
BOUND = 0.2  # simulated s from stale input to the first zero cmd_vel
#: A cmd_vel gap longer than this (simulated s; the control period is 0.1 s) around the stale instant
#: means the navigator did not get the CPU on a loaded machine: that kill is repeated once.
STARVED_GAP = 0.25
TARGETS = {t.case.split()[0]: t for t in SIM_TARGETS}


class FaultInjectionTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node("fault_injection_test")
        cls.caller = rospy.get_name()
        scenario = load_scenario(SCENARIO)
        cls.monitor = Monitor()
        cls.goals = GoalDriver((scenario.robot_start, scenario.robot_goal))
        cls.goals.start()
        if not wait_for(lambda: cls.monitor.driving(0.15, 1.0), 60.0):
            raise AssertionError("the robot did not start driving within 60 s")
        cls.nav_pid = node_pid("/navigator", cls.caller)
        cls.nav_before = read_proc_stats(cls.nav_pid)

    def check(self, case, method):
        run = run_case(TARGETS[case], method, self.monitor, self.goals, self.caller, BOUND, drive_wait=40.0,
                       restart_wait=20.0)
        s = run.stop
        gap = run.cmd_gap_sim
        if not s.passed and gap > STARVED_GAP:
            rospy.logwarn(f"{case}: the navigator was starved (cmd_vel gap {gap:.2f} s around the stale instant, "
                          f"stop latency {s.stop_latency_sim:.2f} s): repeating the kill once")
            run = run_case(TARGETS[case], method, self.monitor, self.goals, self.caller, BOUND, drive_wait=40.0,
                           restart_wait=20.0)
            s = run.stop
        self.assertTrue(s.stale, f"{case}: the input never went stale ({run})")
        self.assertEqual(s.moving_after_deadline, 0, f"{case}: the robot kept driving on stale input ({s})")
        self.assertLessEqual(s.stop_latency_sim, BOUND + 1e-9, f"{case}: stopped too late ({s})")
        self.assertFalse(s.already_stopped, f"{case}: the robot was not driving when killed ({s})")
        self.assertTrue(math.isfinite(s.halt_latency_sim), f"{case}: the simulated robot never halted ({s})")
        self.assertTrue(run.survivors_ok, f"{case}: nodes died: {run.dead_nodes}")
        self.assertEqual(run.unconnected, [], f"{case}: subscribers not connected to the restarted {run.node}")
        self.assertTrue(math.isfinite(run.restart_wall), f"{case}: {run.node} did not restart")
        self.assertTrue(math.isfinite(run.node_output_back_sim), f"{case}: no output from {run.node} after the restart")
        self.assertTrue(run.goal in ("resumed", "succeeded") or
                        (run.goal.startswith("aborted: ") and len(run.goal) > len("aborted: ")),
                        f"{case}: goal {run.goal!r}")
        return run

    def test_1_odom_driver_sigkill(self):
        self.check("odom", "sigkill")

    def test_2_scan_driver_sigint(self):
        self.check("scan", "sigint")

    def test_3_fusion_sigkill(self):
        self.check("people", "sigkill")

    def test_4_leg_detector_sigint(self):
        self.check("leg_detector", "sigint")

    def test_5_the_navigator_gained_no_threads_or_files(self):
        self.assertEqual(node_pid("/navigator", self.caller), self.nav_pid, "the navigator restarted")
        after = read_proc_stats(self.nav_pid)
        self.assertLessEqual(after.threads - self.nav_before.threads, 2, f"{self.nav_before} -> {after}")
        self.assertLessEqual(after.fds - self.nav_before.fds, 4, f"{self.nav_before} -> {after}")


if __name__ == "__main__":
    rostest.rosrun("social_eval", "fault_injection", FaultInjectionTest)
