"""Runs one evaluation episode as its own ``roslaunch`` (own master on a free port).

Each episode is ``roslaunch -p <port> social_eval episode.launch ...`` in a fresh process group with
``ROS_MASTER_URI`` pointing at that port, so episodes never share a master, a clock or parameters
with each other or with anything else on the machine. The episode recorder writes the trace and ends
the launch; a launch that outlives ``timeout`` wall seconds is stopped (SIGINT, then SIGKILL).
:func:`run_episodes` runs several such launches at once (each its own master, port and ROS_HOME).
"""
from __future__ import annotations

import os
import random
import signal
import socket
import subprocess
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, Iterator, Optional, Sequence, Set

from social_eval.core.episode import EpisodeTrace


@dataclass(frozen=True)
class EpisodeRequest:
    """One episode to run.

    Attributes
    ----------
    scenario : Path
        Scenario YAML.
    seed : int
        -1 = the scenario's.
    social : bool
        Social layer enabled in both costmaps.
    use_tracker : bool
        People for the social layer from the fusion tracker (True) or ground truth (False).
    real_time_factor : float
        Simulated s per wall s (0 = as fast as possible).
    output : Path
        Trace (.npz) the recorder writes.
    log : Path
        roslaunch's stdout and stderr.
    timeout : float
        Wall s before the launch is stopped.
    """

    scenario: Path
    seed: int
    social: bool
    use_tracker: bool
    real_time_factor: float
    output: Path
    log: Path
    timeout: float


@dataclass(frozen=True)
class EpisodeRun:
    """What came of a request: the trace (None when none was written), exit code, wall time (s)."""

    request: EpisodeRequest
    trace: Optional[EpisodeTrace]
    returncode: int
    wall_time: float
    error: str = ""


_PORT_LOCK = threading.Lock()
_PORTS_IN_USE: Set[int] = set()


#: Where episode masters listen: below the kernel's ephemeral range, from which every ROS node of every
#: running episode takes its own XML-RPC and TCPROS ports (bind to port 0). A master port drawn from that
#: range could be taken by another episode's node between the check and roslaunch's bind: the launch then
#: failed ("Address already in use"), or reached the node's server instead of a master ("hasParam:
#: unknown method name") - one lost episode of a held-out suite and a failed smoke suite, under load.
MASTER_PORT_RANGE = (20000, 32000)


def ephemeral_port_range(path: str = "/proc/sys/net/ipv4/ip_local_port_range") -> tuple:
    """The kernel's ephemeral port range (low, high); Linux's default (32768, 60999) when unreadable."""
    try:
        with open(path, encoding="ascii") as stream:
            low, high = (int(v) for v in stream.read().split()[:2])
        return low, high
    except (OSError, ValueError):
        return 32768, 60999


def master_port_candidates(ephemeral: tuple, wanted: tuple = MASTER_PORT_RANGE) -> range:
    """Ports for episode masters: ``wanted`` minus the ephemeral range (if they overlap, the part below
    it, else above it; the whole ``wanted`` range when the two do not meet)."""
    lo, hi = wanted
    e_lo, e_hi = ephemeral
    if hi < e_lo or lo > e_hi:
        return range(lo, hi + 1)
    if lo < e_lo:
        return range(lo, e_lo)
    if hi > e_hi:
        return range(e_hi + 1, hi + 1)
    raise RuntimeError(f"the ephemeral port range {e_lo}-{e_hi} covers every episode master port {lo}-{hi}")


def free_port(rng: Optional[random.Random] = None) -> int:
    """A TCP port for an episode master: outside the ephemeral range (MASTER_PORT_RANGE), free a moment
    ago (it binds) and held by no running episode of this process."""
    rng = rng or random.Random()
    candidates = master_port_candidates(ephemeral_port_range())
    with _PORT_LOCK:
        for _ in range(200):
            port = rng.choice(candidates)
            if port in _PORTS_IN_USE:
                continue
            with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
                try:
                    sock.bind(("localhost", port))
                except OSError:
                    continue
            _PORTS_IN_USE.add(port)
            return port
    raise RuntimeError("no free TCP port for an episode master")


def release_port(port: int) -> None:
    """Give a port from :func:`free_port` back once its episode has ended."""
    with _PORT_LOCK:
        _PORTS_IN_USE.discard(port)


def episode_env(port: int, ros_home: Path) -> Dict[str, str]:
    """Environment of an episode's roslaunch: its own master URI and ROS_HOME (logs), and the loopback
    interface (ROS_IP=127.0.0.1) unless the user set ROS_IP or ROS_HOSTNAME: the episode's master is on
    localhost, and ROS 1 has no authentication."""
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = f"http://localhost:{port}"
    if not env.get("ROS_IP") and not env.get("ROS_HOSTNAME"):
        env["ROS_IP"] = "127.0.0.1"
    env["ROS_HOME"] = str(ros_home)
    env["ROS_LOG_DIR"] = str(ros_home / "log")
    env.pop("ROS_NAMESPACE", None)
    return env


def _stop(process: subprocess.Popen) -> None:
    """SIGINT the process group (roslaunch shuts its nodes down), SIGKILL after 10 s."""
    for sig, wait in ((signal.SIGINT, 10.0), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(wait)
            return
        except subprocess.TimeoutExpired:
            continue


#: roslaunch log lines of a master that never came up on its port (the episode never started).
MASTER_START_FAILURES = ("Unable to start XML-RPC server", "Address already in use",
                         "unknown method name", "could not contact master")


def master_failed_to_start(log_text: str) -> bool:
    """Did the launch fail because its master could not start or was not a master (port taken)?"""
    return any(marker in log_text for marker in MASTER_START_FAILURES)


def run_episode(request: EpisodeRequest, extra_args: Optional[Dict[str, str]] = None,
                attempts: int = 2) -> EpisodeRun:
    """Run one episode and load its trace. A launch whose master could not start (its port taken in
    the meantime) never simulated anything: it is started again on another port, up to ``attempts``
    times in all; any other failure is returned as it is."""
    request.output.parent.mkdir(parents=True, exist_ok=True)
    request.log.parent.mkdir(parents=True, exist_ok=True)
    run = None
    for attempt in range(max(1, attempts)):
        if request.output.exists():
            request.output.unlink()
        port = free_port()
        try:
            run = _run_on_port(request, port, extra_args)
        finally:
            release_port(port)
        if run.trace is not None or attempt + 1 >= attempts:
            break
        try:
            text = request.log.read_text(encoding="utf-8", errors="replace")
        except OSError:
            break
        if not master_failed_to_start(text):
            break
        request.log.rename(request.log.with_suffix(f".attempt{attempt + 1}.log"))
    return run


def _run_on_port(request: EpisodeRequest, port: int, extra_args: Optional[Dict[str, str]]) -> EpisodeRun:
    args = {"scenario": str(request.scenario), "output": str(request.output), "seed": str(request.seed),
            "social": str(request.social).lower(), "use_tracker": str(request.use_tracker).lower(),
            "real_time_factor": f"{request.real_time_factor:g}", **(extra_args or {})}
    command = ["roslaunch", "-p", str(port), "social_eval", "episode.launch"] + [f"{k}:={v}" for k, v in args.items()]
    start = time.monotonic()
    with open(request.log, "w", encoding="utf-8") as log:
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                   env=episode_env(port, request.log.parent / "ros_home"))
        error = ""
        try:
            process.wait(request.timeout)
        except subprocess.TimeoutExpired:
            error = f"roslaunch still running after {request.timeout:.0f} s wall; stopped"
            _stop(process)
        _stop(process)  # the master and stray nodes of a launch that ended by itself
    wall = time.monotonic() - start
    trace = None
    if request.output.exists():
        try:
            trace = EpisodeTrace.load(request.output)
        except ValueError as exc:
            error = str(exc)
    elif not error:
        error = f"no trace written (roslaunch exit code {process.returncode}); see {request.log}"
    return EpisodeRun(request, trace, int(process.returncode if process.returncode is not None else -1), wall, error)


def run_episodes(requests: Sequence[EpisodeRequest], jobs: int = 1,
                 extra_args: Optional[Callable[[EpisodeRequest], Dict[str, str]]] = None) -> Iterator[EpisodeRun]:
    """Run the requests, ``jobs`` launches at a time; yields each :class:`EpisodeRun` as it finishes
    (completion order, not request order).

    Each launch has its own master on its own port, so parallel episodes share nothing but the CPU:
    with too many jobs for the machine the graph falls behind the simulated clock (the episodes' RTF
    column then reads below the requested real-time factor and the navigator's watchdogs may stop
    the robot), which is why the suite runner reports the achieved RTF of every episode.
    """
    if jobs < 1:
        raise ValueError(f"jobs must be >= 1, got {jobs}")
    if jobs == 1:
        for request in requests:
            yield run_episode(request, extra_args(request) if extra_args else None)
        return
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_episode, r, extra_args(r) if extra_args else None) for r in requests]
        for future in as_completed(futures):
            yield future.result()
