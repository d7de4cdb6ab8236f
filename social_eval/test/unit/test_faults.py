"""Fault-injection bookkeeping: the input gap, the stop measurement against the bound, /proc stats,
the leak rows over kill cycles, the summary table."""
import math
import os

import pytest

from social_eval.core.faults import (SIM_TARGETS, CaseRun, Clock, LeakLimits, LeakRow, ProcStats, analyse_stop,
                                     fault_table, input_gap, leak_rows, leak_table, max_command_gap, read_proc_stats,
                                     summarise)

DT = 0.05  # the simulator's step


def ticks(t0, t1, dt=DT):
    n = int(round((t1 - t0) / dt))
    return [round(t0 + k * dt, 6) for k in range(n + 1)]


def clock(rtf=2.0, end=60.0):
    sim = ticks(0.0, end)
    return Clock(sim, [s / rtf for s in sim])


def odom_input(gap_from, gap_to, end=30.0, dt=DT, delay=0.0):
    """Receipt times and stamps of an input with a hole (gap_from, gap_to)."""
    recv = [t for t in ticks(0.0, end, dt) if t <= gap_from or t >= gap_to]
    return [t + delay for t in recv], recv


def commands(zero_from, zero_to, end=30.0, period=0.1):
    return [(t, 0.0 if zero_from <= t < zero_to else 0.4, 0.0) for t in ticks(0.0, end, period)]


def velocity(stop_at, end=30.0, decel=1.0, v0=0.4):
    return [(t, v0 if t < stop_at else max(0.0, v0 - decel * (t - stop_at)), 0.0) for t in ticks(0.0, end)]


def test_input_gap_finds_the_hole_the_kill_made():
    recv, _ = odom_input(10.0, 13.0)
    last, resume, gap = input_gap(recv, 10.02, 0.5)
    assert recv[last] == pytest.approx(10.0) and resume == pytest.approx(13.0) and gap == pytest.approx(3.0)
    last, resume, gap = input_gap(recv[:recv.index(10.0) + 1], 10.02, 0.5, end=12.0)  # never back
    assert recv[last] == pytest.approx(10.0) and math.isnan(resume) and gap == pytest.approx(2.0)
    assert input_gap([], 1.0, 0.5)[0] == -1


def test_a_robot_that_stops_one_control_cycle_after_the_timeout_passes():
    recv, stamps = odom_input(10.0, 13.0)
    # watchdog: stale at 10.5; the navigator's next cycle at 10.6 publishes zero; back at 13.0
    m = analyse_stop(10.02, recv, stamps, True, 0.5, commands(10.6, 13.2), velocity(10.6), clock(), 0.2)
    assert m.stale and m.passed
    assert m.stale_sim == pytest.approx(10.5) and m.stop_sim == pytest.approx(10.6)
    assert m.stop_latency_sim == pytest.approx(0.1) and m.stop_latency_wall == pytest.approx(0.05)  # RTF 2
    assert m.loss_to_stop_sim == pytest.approx(0.6)
    assert m.halt_latency_sim == pytest.approx(0.1 + 0.4, abs=DT)  # 0.4 m/s at 1 m/s² (and the 0.02 tolerance)
    assert m.moving_after_deadline == 0 and not m.already_stopped


def test_a_late_stop_and_a_robot_that_keeps_driving_fail():
    recv, stamps = odom_input(10.0, 13.0)
    late = analyse_stop(10.02, recv, stamps, True, 0.5, commands(10.9, 13.2), velocity(10.9), clock(), 0.2)
    assert late.stale and not late.passed and late.stop_latency_sim == pytest.approx(0.4)
    assert late.moving_after_deadline == 1  # the command at 10.8 (10.7 is the deadline itself)
    driving = analyse_stop(10.02, recv, stamps, True, 0.5, commands(99.0, 99.0), velocity(99.0), clock(), 0.2)
    assert driving.stale and not driving.passed and driving.moving_after_deadline > 20
    assert math.isnan(driving.stop_sim)


def test_stamp_or_receipt_time_decides_when_the_input_was_lost():
    recv, stamps = odom_input(10.0, 13.0, delay=0.08)  # received 80 ms after its stamp
    by_stamp = analyse_stop(10.1, recv, stamps, True, 0.5, commands(10.6, 13.2), velocity(10.6), clock(), 0.2)
    by_recv = analyse_stop(10.1, recv, stamps, False, 0.5, commands(10.6, 13.2), velocity(10.6), clock(), 0.2)
    assert by_stamp.stale_sim == pytest.approx(10.5) and by_recv.stale_sim == pytest.approx(10.58)


def test_a_short_hole_is_no_staleness():
    recv, stamps = odom_input(10.0, 10.3)
    m = analyse_stop(10.02, recv, stamps, True, 0.5, commands(99.0, 99.0), velocity(99.0), clock(), 0.2)
    assert not m.stale and not m.passed and m.moving_after_deadline == 0


def test_a_robot_already_stopped_for_another_reason_is_flagged():
    recv, stamps = odom_input(10.0, 13.0)
    m = analyse_stop(10.02, recv, stamps, True, 0.5, commands(9.0, 13.2), velocity(9.0), clock(), 0.2)
    assert m.already_stopped and m.passed and m.stop_latency_sim < 0


def test_proc_stats_read_memory_threads_and_fds(tmp_path):
    (tmp_path / "7" / "fd").mkdir(parents=True)
    (tmp_path / "7" / "status").write_text("Name:\tfusion\nVmRSS:\t  1024 kB\nThreads:\t9\n")
    for k in range(3):
        (tmp_path / "7" / "fd" / str(k)).write_text("")
    s = read_proc_stats(7, tmp_path)
    assert (s.rss_kb, s.threads, s.fds) == (1024, 9, 3)
    assert read_proc_stats(8, tmp_path) == ProcStats(None, None, None)
    me = read_proc_stats(os.getpid())
    assert me.rss_kb > 1000 and me.threads >= 1 and me.fds >= 3


def test_leak_rows_take_each_nodes_longest_stretch_with_one_pid():
    def st(rss, thr, fds):
        return ProcStats(rss, thr, fds)
    snaps = [{"/navigator": (1, st(20000, 10, 30)), "/fusion": (2, st(100000, 12, 20))},
             {"/navigator": (1, st(20100, 10, 31)), "/fusion": (3, st(100000, 12, 20))},
             {"/navigator": (1, st(40000, 10, 40)), "/fusion": (3, st(101000, 12, 21))}]
    rows = {r.node: r for r in leak_rows(snaps, [6, 6])}
    assert rows["/navigator"].cycles == 12 and rows["/fusion"].cycles == 6
    assert rows["/fusion"].before.rss_kb == 100000 and rows["/fusion"].leaks(LeakLimits()) == []
    problems = rows["/navigator"].leaks(LeakLimits())
    assert any(p.startswith("rss") for p in problems) and any(p.startswith("fds") for p in problems)
    assert "leak" in leak_table(list(rows.values()), LeakLimits())
    assert LeakRow("/x", 1, st(None, 1, 1), st(1, 1, 1), 1).leaks(LeakLimits()) == ["rss unreadable"]


def test_summary_and_table_over_repeats():
    recv, stamps = odom_input(10.0, 13.0)
    good = analyse_stop(10.02, recv, stamps, True, 0.5, commands(10.6, 13.2), velocity(10.6), clock(), 0.2)
    late = analyse_stop(10.02, recv, stamps, True, 0.5, commands(10.9, 13.2), velocity(10.9), clock(), 0.2)
    runs = [CaseRun("odom", "/odom_driver", "sigkill", m, 1.2, 2.4, 13.0, g, True)
            for m, g in ((good, "resumed"), (good, "aborted: no valid command"), (late, "resumed"))]
    runs[0].tracks_before, runs[0].tracks_back_sim = 1, 13.4  # the person tracked 0.4 s after the first People
    runs[1].tracks_before = 2                                   # ... and never again
    assert [r.passed for r in runs] == [True, True, False]
    assert not CaseRun("odom", "/o", "sigint", good, 1.0, 2.0, math.nan, "resumed", True).passed  # never back
    assert not CaseRun("odom", "/o", "sigint", good, 1.0, 2.0, 13.0, "resumed", False).passed  # a node died
    starved = CaseRun("people", "/fusion", "sigkill", good, 1.0, 2.0, 13.0, "aborted: x", True,
                      unconnected=["/navigator"])
    assert not starved.passed  # a subscriber never reconnected to the restarted node
    fine = CaseRun("people", "/fusion", "sigkill", good, 1.0, 2.0, 13.0, "resumed", True)
    assert "| 1/2 (not: /navigator) |" in fault_table(summarise([fine, starved]), 0.2)
    rows = summarise(runs)
    assert len(rows) == 1 and rows[0]["n"] == 3 and rows[0]["passed"] == 2
    assert rows[0]["stop_latency_sim"] == "0.10 [0.10, 0.40]"
    assert rows[0]["goal"] == "aborted 1, resumed 2" and rows[0]["abort_reasons"] == ["no valid command"]
    assert (rows[0]["tracked_before"], rows[0]["tracked_again"], rows[0]["tracks_back_sim"]) == (2, 1, "0.4")
    table = fault_table(rows, 0.2)
    assert "| odom | sigkill | 3 | 2/3 |" in table and "(≤ 0.2)" in table and "| 1/2: 0.4 |" in table
    driving = analyse_stop(10.02, recv, stamps, True, 0.5, commands(99.0, 99.0), velocity(99.0), clock(), 0.2)
    camera = CaseRun("camera", "/camera_driver", "sigint", driving, 1.0, 2.0, 13.0, "resumed", True,
                     expect_stop=False)
    assert camera.passed  # no navigator input depends on it: driving on is right
    row = summarise([camera])[0]
    assert "no navigator input" in fault_table([row], 0.2) and "(kept driving: expected)" in fault_table([row], 0.2)


def test_the_sim_targets_name_the_navigators_watchdog_parameters():
    by_case = {t.case.split()[0]: t for t in SIM_TARGETS}
    assert by_case["odom"].watchdog_param == "odom_timeout" and by_case["odom"].stamp_based
    assert by_case["scan"].watchdog_param == "scan_timeout" and by_case["scan"].stamp_based
    assert by_case["people"].watchdog_param == "people_watchdog_timeout" and not by_case["people"].stamp_based
    assert not by_case["camera"].expect_stop and by_case["leg_detector"].expect_stop


def test_the_longest_command_gap_shows_a_starved_navigator():
    cmds = commands(99.0, 99.0)  # every 0.1 s
    assert max_command_gap(cmds, 10.0, 12.0) == pytest.approx(0.1)
    starved = [c for c in cmds if not 11.2 < c[0] < 11.6]
    assert max_command_gap(starved, 10.0, 12.0) == pytest.approx(0.4)
    assert max_command_gap(cmds, 50.0, 60.0) == 0.0
