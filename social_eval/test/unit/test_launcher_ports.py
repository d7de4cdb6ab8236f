"""Episode launcher: master ports outside the ephemeral range, and one retry of a launch whose master
could not start (no ROS master needed: roslaunch is replaced)."""
import random
import socket
from pathlib import Path

import pytest

from social_eval.ros import launcher
from social_eval.ros.launcher import (EpisodeRequest, EpisodeRun, ephemeral_port_range, free_port,
                                      master_failed_to_start, master_port_candidates, release_port,
                                      run_episode)


def test_ephemeral_range_is_read_or_defaults(tmp_path):
    f = tmp_path / "range"
    f.write_text("40000\t50000\n")
    assert ephemeral_port_range(str(f)) == (40000, 50000)
    assert ephemeral_port_range(str(tmp_path / "missing")) == (32768, 60999)
    f.write_text("garbage\n")
    assert ephemeral_port_range(str(f)) == (32768, 60999)


def test_master_ports_avoid_the_ephemeral_range():
    assert master_port_candidates((32768, 60999)) == range(20000, 32001)  # Linux's default: no overlap
    assert master_port_candidates((25000, 60999)) == range(20000, 25000)
    assert master_port_candidates((1024, 25000)) == range(25001, 32001)
    assert master_port_candidates((40000, 60999)) == range(20000, 32001)
    with pytest.raises(RuntimeError, match="covers every episode master port"):
        master_port_candidates((1024, 65535))


def test_free_port_is_outside_the_ephemeral_range_bindable_and_not_handed_out_twice():
    low, high = ephemeral_port_range()
    rng = random.Random(3)
    held = [free_port(rng) for _ in range(20)]
    try:
        assert len(set(held)) == 20
        for port in held:
            assert not low <= port <= high
    finally:
        for port in held:
            release_port(port)


class _Sequence:
    """A stand-in random.Random whose choice() hands out the given ports in turn."""

    def __init__(self, ports):
        self.ports = list(ports)

    def choice(self, _candidates):
        return self.ports.pop(0)


def test_a_port_another_program_holds_is_skipped():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as busy:
        for port in master_port_candidates(ephemeral_port_range()):
            try:
                busy.bind(("localhost", port))
                break
            except OSError:
                continue
        taken = busy.getsockname()[1]
        busy.listen(1)
        other = free_port(random.Random(7))
        release_port(other)
        got = free_port(_Sequence([taken, other]))
        try:
            assert got == other
        finally:
            release_port(got)


def test_master_start_failures_are_recognised():
    assert master_failed_to_start("ERROR: Unable to start XML-RPC server, port 36985 is already in use")
    assert master_failed_to_start("xmlrpc.client.Fault: <Fault -1: 'hasParam: unknown method name'>")
    assert not master_failed_to_start("[navigator-4] process has died [pid 1, exit code -11]")


def _request(tmp_path: Path) -> EpisodeRequest:
    return EpisodeRequest(tmp_path / "w.yaml", 1, True, True, 2.0, tmp_path / "episodes" / "e.npz",
                          tmp_path / "logs" / "e.log", 30.0)


def test_a_launch_whose_master_did_not_start_is_run_again_on_another_port(tmp_path, monkeypatch):
    ports, outcomes = [], ["ERROR: Unable to start XML-RPC server, port 1 is already in use", "ok"]

    def fake_run(request, port, extra):
        ports.append(port)
        text = outcomes[len(ports) - 1]
        request.log.write_text(text)
        return EpisodeRun(request, None if text != "ok" else object(), 1 if text != "ok" else 0, 0.1)

    monkeypatch.setattr(launcher, "_run_on_port", fake_run)
    run = run_episode(_request(tmp_path))
    assert run.trace is not None and len(ports) == 2
    assert (tmp_path / "logs" / "e.attempt1.log").read_text().startswith("ERROR: Unable")


def test_any_other_failure_is_not_retried(tmp_path, monkeypatch):
    calls = []

    def fake_run(request, port, extra):
        calls.append(port)
        request.log.write_text("[navigator-4] process has died")
        return EpisodeRun(request, None, 1, 0.1, "no trace written")

    monkeypatch.setattr(launcher, "_run_on_port", fake_run)
    run = run_episode(_request(tmp_path))
    assert run.trace is None and run.error == "no trace written" and len(calls) == 1
