"""Fault injection bookkeeping (ROS-free): what is killed, what must follow, and how it is measured.

A *fault case* kills one node of the running graph (a sensor driver, the leg detector, the fusion
tracker) mid-episode and lets roslaunch restart it. The navigator's watchdogs decide when its inputs
are stale: odom and scan by the last message's header stamp against ``odom_timeout`` /
``scan_timeout``, people by the receipt time of the last People against ``people_watchdog_timeout``.
From the samples the monitor recorded (every time in simulated seconds, with the wall clock beside it)
:func:`analyse_stop` measures

* input loss: the last input message before the gap that the kill caused;
* stale: loss + the watchdog's timeout (stamp-based inputs: the message's stamp + timeout);
* stop: the first zero ``cmd_vel`` after the last moving command before the deadline
  (stale + bound); the stop latency ``stop - stale`` must be <= the bound (0.2 s, simulated: the
  navigator's clock), and no moving command may follow until the input is back;
* halt: the robot's actual velocity (the simulator's) below ``halt_speed`` for the first time after
  the stop.

:func:`summarise` reduces N repeats of a case to medians and spreads; :func:`read_proc_stats` reads a
process's memory, threads and open files from /proc for the leak check.
"""
from __future__ import annotations

import math
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

#: |v| (m/s) and |w| (rad/s) at or below these a command or a velocity counts as zero.
ZERO_V = 1e-3
ZERO_W = 1e-3


@dataclass(frozen=True)
class FaultTarget:
    """One node to kill and what the navigator should do about it.

    Attributes
    ----------
    case : str
        Short name of the case (table row).
    node : str
        Node to kill (it must respawn).
    node_topic : str
        The node's own output, watched to see it stop and come back.
    input_topic : str
        The navigator input that goes stale because of it ("" = none: the robot may keep driving).
    watchdog_param : str
        Navigator parameter (private) with the input's timeout, s ("" = none).
    stamp_based : bool
        The watchdog compares the header stamp (odom, scan) rather than the receipt time (people).
    """

    case: str
    node: str
    node_topic: str
    input_topic: str = ""
    watchdog_param: str = ""
    stamp_based: bool = False

    @property
    def expect_stop(self) -> bool:
        return bool(self.input_topic and self.watchdog_param)


#: The simulated graph of ``launch/sim_demo.launch fault_injection:=true``. The leg detector's death
#: makes the fusion stop publishing (its ``legs_timeout``), so the navigator's people input goes stale.
SIM_TARGETS: Tuple[FaultTarget, ...] = (
    FaultTarget("odom", "/odom_driver", "/odom", "/odom", "odom_timeout", True),
    FaultTarget("scan", "/scan_driver", "/scan", "/scan", "scan_timeout", True),
    FaultTarget("people (fusion)", "/fusion", "/people", "/people", "people_watchdog_timeout", False),
    FaultTarget("leg_detector", "/leg_detector", "/legs", "/people", "people_watchdog_timeout", False),
    FaultTarget("camera", "/camera_driver", "/camera_people"),
)

#: How a node is killed: SIGINT (a clean shutdown, as Ctrl-C), SIGKILL (a crash), rosnode kill (the
#: master's shutdown request through the node's XML-RPC).
METHODS = ("sigint", "sigkill", "rosnode")


@dataclass(frozen=True)
class Clock:
    """Pairs (simulated s, wall s) the monitor saw, to convert a simulated instant to wall time."""

    sim: Sequence[float]
    wall: Sequence[float]

    def wall_at(self, t_sim: float) -> float:
        """Wall time when the simulated clock reached ``t_sim`` (linear between samples)."""
        if not len(self.sim) or not math.isfinite(t_sim):
            return math.nan
        return float(np.interp(t_sim, np.asarray(self.sim, float), np.asarray(self.wall, float)))


@dataclass(frozen=True)
class StopMeasurement:
    """Outcome of one kill as seen on the navigator's input and on cmd_vel (s; nan = did not happen).

    ``*_sim`` are simulated seconds, ``*_wall`` wall seconds. ``stale`` False: the input never went
    stale (no gap longer than the timeout). ``moving_after_deadline``: moving commands after
    stale + bound while the input was still missing (the robot kept driving).
    """

    stale: bool
    timeout: float
    loss_sim: float
    stale_sim: float
    resume_sim: float
    stop_sim: float
    stop_latency_sim: float
    stop_latency_wall: float
    loss_to_stop_sim: float
    loss_to_stop_wall: float
    halt_latency_sim: float
    halt_latency_wall: float
    moving_after_deadline: int
    already_stopped: bool
    bound: float

    @property
    def passed(self) -> bool:
        """Stopped within the bound after the input went stale, and stayed stopped until it came back."""
        return (self.stale and self.moving_after_deadline == 0 and math.isfinite(self.stop_latency_sim)
                and self.stop_latency_sim <= self.bound + 1e-9)


def is_zero(v: float, w: float) -> bool:
    return abs(v) <= ZERO_V and abs(w) <= ZERO_W


def input_gap(times: Sequence[float], t_kill: float, timeout: float,
              end: Optional[float] = None) -> Tuple[int, float, float]:
    """The gap the kill caused in an input's receipt times (simulated, sorted).

    Returns (index of the last sample before the gap, the first sample's time after it or nan when
    none came before ``end``, gap length). The gap is the longest one between samples starting at or
    after ``t_kill - timeout`` (a message can be in flight when the node dies), the time from the last
    sample to ``end`` included (None: the last sample); the index is -1 when no sample precedes it.
    """
    t = np.asarray(times, float)
    if t.size == 0:
        return -1, math.nan, 0.0
    first = max(0, int(np.searchsorted(t, t_kill - timeout, side="left")) - 1)
    gaps = np.diff(t[first:])
    k = int(np.argmax(gaps)) if gaps.size else -1
    tail = (end if end is not None else t[-1]) - t[-1]
    if k < 0 or tail > gaps[k]:
        return t.size - 1, math.nan, float(tail)
    return first + k, float(t[first + k + 1]), float(gaps[k])


def analyse_stop(t_kill: float, input_recv: Sequence[float], input_stamp: Sequence[float], stamp_based: bool,
                 timeout: float, cmds: Sequence[Tuple[float, float, float]],
                 velocity: Sequence[Tuple[float, float, float]], clock: Clock, bound: float = 0.2,
                 halt_speed: float = 0.02, end_sim: Optional[float] = None) -> StopMeasurement:
    """Measure one kill (see the module docstring).

    ``input_recv`` / ``input_stamp``: receipt time and header stamp (simulated s) of every input
    message, sorted by receipt; ``cmds``: (receipt time, v, w) of every cmd_vel; ``velocity``: (time,
    v, w) of the robot's actual velocity; ``end_sim``: when recording stopped (an input that never came
    back counts as missing until then; None: the last command or input).
    """
    nan = math.nan
    if end_sim is None:
        end_sim = max([c[0] for c in cmds[-1:]] + list(input_recv[-1:]) + [t_kill])
    last, resume, gap = input_gap(input_recv, t_kill, timeout, end_sim)
    if last < 0:
        loss = nan
    else:
        loss = float(input_stamp[last] if stamp_based else input_recv[last])
    stale_at = loss + timeout
    went_stale = last >= 0 and math.isfinite(stale_at) and (resume if math.isfinite(resume) else end_sim) > stale_at
    if not went_stale:
        return StopMeasurement(False, timeout, loss, nan, resume, nan, nan, nan, nan, nan, nan, nan, 0, False, bound)
    until = resume if math.isfinite(resume) else end_sim
    deadline = stale_at + bound
    window = [(t, v, w) for (t, v, w) in cmds if t_kill <= t < until]
    moving_late = sum(1 for (t, v, w) in window if t > deadline and not is_zero(v, w))
    moving_early = [t for (t, v, w) in window if t <= deadline and not is_zero(v, w)]
    after = moving_early[-1] if moving_early else t_kill
    already = not moving_early and not any(not is_zero(v, w) for (t, v, w) in cmds if t_kill - 0.5 <= t < t_kill)
    stops = [t for (t, v, w) in window if t >= after and is_zero(v, w)]
    stop = stops[0] if stops else nan
    halts = [t for (t, v, w) in velocity if t >= (stop if math.isfinite(stop) else until) and t < until + 5.0
             and abs(v) <= halt_speed and abs(w) <= 2.5 * halt_speed]
    halt = halts[0] if halts else nan
    wall = clock.wall_at
    return StopMeasurement(
        True, timeout, loss, stale_at, resume, stop, stop - stale_at, wall(stop) - wall(stale_at),
        stop - loss, wall(stop) - wall(loss), halt - stale_at, wall(halt) - wall(stale_at), moving_late, already,
        bound)


def first_after(times: Sequence[float], t: float) -> float:
    """The first of ``times`` at or after ``t`` (nan when none)."""
    later = [x for x in times if x >= t]
    return min(later) if later else math.nan


@dataclass
class ProcStats:
    """Resident memory (kB), threads and open file descriptors of one process (None = unreadable)."""

    rss_kb: Optional[int]
    threads: Optional[int]
    fds: Optional[int]


def read_proc_stats(pid: int, proc: Path = Path("/proc")) -> ProcStats:
    """VmRSS and Threads from /proc/<pid>/status, the number of entries of /proc/<pid>/fd."""
    rss = threads = fds = None
    try:
        for line in (proc / str(pid) / "status").read_text().splitlines():
            key, _, value = line.partition(":")
            parts = value.split()
            if key == "VmRSS" and parts and parts[0].isdigit():
                rss = int(parts[0])
            elif key == "Threads" and parts and parts[0].isdigit():
                threads = int(parts[0])
    except OSError:
        pass
    try:
        fds = len(os.listdir(proc / str(pid) / "fd"))
    except OSError:
        pass
    return ProcStats(rss, threads, fds)


@dataclass(frozen=True)
class LeakLimits:
    """Largest growth of a long-lived node over the kill/restart cycles that is not a leak."""

    rss_mb: float = 10.0
    threads: int = 2
    fds: int = 4


@dataclass(frozen=True)
class LeakRow:
    """One long-lived node before and after the cycles (same pid throughout)."""

    node: str
    pid: int
    before: ProcStats
    after: ProcStats
    cycles: int

    def deltas(self) -> Tuple[float, float, float]:
        def d(a, b, scale=1.0):
            return (b - a) / scale if a is not None and b is not None else math.nan
        return (d(self.before.rss_kb, self.after.rss_kb, 1024.0), d(self.before.threads, self.after.threads),
                d(self.before.fds, self.after.fds))

    def leaks(self, limits: LeakLimits) -> List[str]:
        """What grew beyond the limits (empty: no leak); unreadable counts as a problem too."""
        rss, threads, fds = self.deltas()
        out = []
        for name, value, limit in (("rss", rss, limits.rss_mb), ("threads", threads, limits.threads),
                                   ("fds", fds, limits.fds)):
            if not math.isfinite(value):
                out.append(f"{name} unreadable")
            elif value > limit:
                out.append(f"{name} +{value:g} > {limit:g}")
        return out


@dataclass
class CaseRun:
    """One kill: the target, the method, the stop measurement and what followed.

    ``goal``: ``resumed`` (the robot drove again on the same goal), ``succeeded`` (reached meanwhile),
    or ``aborted: <the action's status text>``, or ``active`` (neither within the wait).
    """

    case: str
    node: str
    method: str
    stop: StopMeasurement
    restart_wall: float
    restart_sim: float
    node_output_back_sim: float
    goal: str
    survivors_ok: bool
    dead_nodes: List[str] = field(default_factory=list)
    tracks_before: int = 0
    tracks_back_sim: float = math.nan
    expect_stop: bool = True
    #: raw samples around the kill for a reader of the JSON: cmd_vel (t, v, w) and input arrivals (t, stamp)
    window: Dict[str, list] = field(default_factory=dict)
    #: subscribers of the node's output that had no connection to the restarted node at the end
    unconnected: List[str] = field(default_factory=list)
    #: longest cmd_vel gap around the stale instant (:func:`max_command_gap`), simulated s
    cmd_gap_sim: float = math.nan

    @property
    def passed(self) -> bool:
        ok_stop = self.stop.passed if self.expect_stop else True
        back = math.isfinite(self.node_output_back_sim)
        goal_ok = self.goal in ("resumed", "succeeded") or self.goal.startswith("aborted: ")
        return ok_stop and back and self.survivors_ok and goal_ok and not self.unconnected

    def to_dict(self) -> dict:
        d = asdict(self)
        d["passed"] = self.passed
        d["stop"]["passed"] = self.stop.passed
        return d


def _spread(values: Sequence[float], digits: int = 2) -> str:
    v = [x for x in values if math.isfinite(x)]
    if not v:
        return "-"
    med = float(np.median(v))
    if len(v) == 1:
        return f"{med:.{digits}f}"
    return f"{med:.{digits}f} [{min(v):.{digits}f}, {max(v):.{digits}f}]"


def summarise(runs: Sequence[CaseRun]) -> List[dict]:
    """One row per (case, method), in first-seen order: N, passes, medians [min, max]."""
    groups: Dict[Tuple[str, str], List[CaseRun]] = {}
    for r in runs:
        groups.setdefault((r.case, r.method), []).append(r)
    rows = []
    for (case, method), rs in groups.items():
        goals: Dict[str, int] = {}
        for r in rs:
            key = "aborted" if r.goal.startswith("aborted") else r.goal
            goals[key] = goals.get(key, 0) + 1
        aborts = sorted({r.goal[len("aborted: "):] for r in rs if r.goal.startswith("aborted: ")})
        rows.append({
            "case": case, "method": method, "n": len(rs), "passed": sum(r.passed for r in rs),
            "expect_stop": rs[0].expect_stop,
            "stale": sum(r.stop.stale for r in rs),
            "stop_latency_sim": _spread([r.stop.stop_latency_sim for r in rs]),
            "stop_latency_wall": _spread([r.stop.stop_latency_wall for r in rs]),
            "loss_to_stop_sim": _spread([r.stop.loss_to_stop_sim for r in rs]),
            "halt_latency_sim": _spread([r.stop.halt_latency_sim for r in rs]),
            "moving_after_deadline": sum(r.stop.moving_after_deadline for r in rs),
            "cmd_gap_sim": _spread([r.cmd_gap_sim for r in rs]),
            "restart_wall": _spread([r.restart_wall for r in rs], 1),
            "tracked_before": sum(r.tracks_before > 0 for r in rs),
            "tracked_again": sum(r.tracks_before > 0 and math.isfinite(r.tracks_back_sim) for r in rs),
            "tracks_back_sim": _spread([r.tracks_back_sim - r.node_output_back_sim for r in rs], 1),
            "goal": ", ".join(f"{k} {v}" for k, v in sorted(goals.items())),
            "abort_reasons": aborts,
            "survivors_ok": all(r.survivors_ok for r in rs),
            "unconnected": sorted({n for r in rs for n in r.unconnected}),
            "reconnected": sum(not r.unconnected for r in rs),
        })
    return rows


def fault_table(rows: Sequence[dict], bound: float) -> str:
    """Markdown table of :func:`summarise`'s rows (times: median [min, max] over the N repeats)."""
    head = ("| case | kill | N | pass | input stale | stale → zero cmd_vel, sim s (≤ %g) | same, wall s | "
            "loss → zero cmd_vel, sim s | stale → robot halted, sim s | longest cmd_vel gap near stale, sim s | "
            "moving cmds after deadline | "
            "restart, wall s | subscribers reconnected | person tracked again (of those tracked before), sim s after the first People | goal | "
            "others alive |" % bound)
    lines = [head, "|" + "---|" * 16]
    for r in rows:
        times = [r[k] for k in ("stop_latency_sim", "stop_latency_wall", "loss_to_stop_sim", "halt_latency_sim",
                                "cmd_gap_sim")]
        if r["expect_stop"]:
            stale, moving = f"{r['stale']}/{r['n']}", str(r["moving_after_deadline"])
        else:
            stale, moving = "no navigator input", f"{r['moving_after_deadline']} (kept driving: expected)"
            times = ["-"] * 5
        reconnected = f"{r['reconnected']}/{r['n']}" + (f" (not: {', '.join(r['unconnected'])})" if r["unconnected"] else "")
        tracked = (f"{r['tracked_again']}/{r['tracked_before']}: {r['tracks_back_sim']}" if r.get("tracked_before")
                   else "-")
        lines.append(f"| {r['case']} | {r['method']} | {r['n']} | {r['passed']}/{r['n']} | {stale} | "
                     f"{times[0]} | {times[1]} | {times[2]} | {times[3]} | {times[4]} | {moving} | {r['restart_wall']} | {reconnected} | "
                     f"{tracked} | "
                     f"{r['goal']} | {'yes' if r['survivors_ok'] else 'NO'} |")
    return "\n".join(lines)


def leak_table(rows: Sequence[LeakRow], limits: LeakLimits) -> str:
    """Markdown table of the long-lived nodes' growth over the cycles."""
    lines = ["| node | kill/restart cycles survived | RSS before → after (MB) | threads | open fds | leak |",
             "|---|---|---|---|---|---|"]

    def fmt(a, b, scale=1.0, digits=0):
        if a is None or b is None:
            return "?"
        return f"{a / scale:.{digits}f} → {b / scale:.{digits}f}"
    for r in rows:
        problems = r.leaks(limits)
        lines.append(f"| {r.node} | {r.cycles} | {fmt(r.before.rss_kb, r.after.rss_kb, 1024.0, 1)} | "
                     f"{fmt(r.before.threads, r.after.threads)} | {fmt(r.before.fds, r.after.fds)} | "
                     f"{'; '.join(problems) if problems else 'no'} |")
    return "\n".join(lines)


def leak_rows(snapshots: Sequence[Dict[str, Tuple[int, ProcStats]]], kills_between: Sequence[int]) -> List[LeakRow]:
    """Each node's longest stretch of snapshots with one pid (the kill/restart cycles it lived through).

    ``snapshots[i]``: node -> (pid, stats) at block boundary i; ``kills_between[i]``: kills between
    snapshots i and i + 1. Nodes that never lived through a kill are left out.
    """
    rows = []
    names = sorted({n for s in snapshots for n in s})
    for name in names:
        best: Optional[Tuple[int, int, int]] = None    # (cycles, first, last)
        i = 0
        while i < len(snapshots):
            if name not in snapshots[i]:
                i += 1
                continue
            pid = snapshots[i][name][0]
            j = i
            while j + 1 < len(snapshots) and name in snapshots[j + 1] and snapshots[j + 1][name][0] == pid:
                j += 1
            cycles = int(sum(kills_between[i:j]))
            if cycles > 0 and (best is None or cycles > best[0]):
                best = (cycles, i, j)
            i = j + 1
        if best is not None:
            cycles, i, j = best
            pid, before = snapshots[i][name]
            rows.append(LeakRow(name, pid, before, snapshots[j][name][1], cycles))
    return rows


def max_command_gap(cmds: Sequence[Tuple[float, float, float]], t0: float, t1: float) -> float:
    """Longest time between consecutive cmd_vel arrivals within [t0, t1] (simulated s; 0 with < 2).

    The navigator publishes a command every control cycle, so a gap much longer than its period means
    it did not get the CPU (the simulator's clock runs on regardless): a stop latency measured then
    says more about the machine's load than about the watchdog.
    """
    t = [c[0] for c in cmds if t0 <= c[0] <= t1]
    return float(max(np.diff(t))) if len(t) >= 2 else 0.0
