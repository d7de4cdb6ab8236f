"""ROS 1 on loopback by default (issue 12, item 9): tools/ros_env.sh, every ROS target of the Makefile
and tools/run_*.sh, the simulation launch files and the scenario runner's episodes use ROS_IP=127.0.0.1
unless the user set ROS_IP / ROS_HOSTNAME (or a remote master)."""
import os
import re
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from social_eval.ros.launcher import episode_env

ROOT = Path(__file__).resolve().parents[3]
ROS_ENV = ROOT / "tools" / "ros_env.sh"


def ros_ip_after_sourcing(**env: str) -> str:
    """ROS_IP after sourcing tools/ros_env.sh under ``set -u`` in an environment without ROS_* but ``env``."""
    base = {k: v for k, v in os.environ.items() if not k.startswith("ROS_")}
    base.update(env)
    out = subprocess.run(["bash", "-c", f'set -euo pipefail; source "{ROS_ENV}"; echo "ip=${{ROS_IP:-}}"'],
                         env=base, capture_output=True, text=True, check=True)
    return out.stdout.strip().split("=", 1)[1]


def test_ros_env_defaults_to_loopback():
    assert ros_ip_after_sourcing() == "127.0.0.1"
    assert ros_ip_after_sourcing(ROS_MASTER_URI="http://localhost:11399") == "127.0.0.1"
    assert ros_ip_after_sourcing(ROS_MASTER_URI="http://127.0.0.1:11311") == "127.0.0.1"


@pytest.mark.parametrize("env, expected", [
    ({"ROS_IP": "192.168.1.20"}, "192.168.1.20"),
    ({"ROS_HOSTNAME": "robot.local"}, ""),
    ({"ROS_MASTER_URI": "http://robot.local:11311"}, ""),  # nodes on loopback could not be reached from there
])
def test_ros_env_respects_the_users_choice(env, expected):
    assert ros_ip_after_sourcing(**env) == expected


def test_every_ros_target_sources_ros_env():
    scripts = sorted((ROOT / "tools").glob("run_*.sh"))
    assert scripts
    for script in scripts:
        lines = [ln for ln in script.read_text().splitlines() if not ln.lstrip().startswith("#")]
        sourced = [i for i, ln in enumerate(lines) if 'source "$ROOT/tools/ros_env.sh"' in ln]
        assert sourced, f"{script.name} does not source tools/ros_env.sh"
        starts_ros = [i for i, ln in enumerate(lines) if re.search(r"\b(rosrun|roslaunch|rostest|run_tests)\b", ln)]
        assert not starts_ros or sourced[0] < starts_ros[0], f"{script.name}: ROS started before tools/ros_env.sh"
    # Makefile recipes: every line that starts ROS directly sources ros_env.sh; the others call tools/run_*.sh.
    for line in (ROOT / "Makefile").read_text().splitlines():
        if line.startswith("\t") and not line.lstrip().startswith("@echo") and re.search(r"\b(rosrun|roslaunch|rostest)\b", line):
            assert "source tools/ros_env.sh" in line, f"Makefile recipe without tools/ros_env.sh: {line.strip()}"
    makefile = (ROOT / "Makefile").read_text()
    for target, script in (("test", "run_tests.sh"), ("demo", "run_demo.sh"), ("bench", "run_bench.sh")):
        assert re.search(rf"^{target}:.*\n(\t.*\n)*\t.*tools/{script}", makefile, re.M), target


@pytest.mark.parametrize("launch", ["launch/sim_demo.launch", "launch/social_sim.launch",
                                    "launch/costmap_demo.launch"])
def test_sim_launches_put_their_nodes_on_loopback(launch):
    root = ET.parse(ROOT / launch).getroot()
    envs = [e for e in root if e.tag == "env" and e.get("name") == "ROS_IP"]
    assert envs and envs[0].get("value") == "$(optenv ROS_IP 127.0.0.1)", launch
    first_node = next(i for i, e in enumerate(root) if e.tag in ("node", "include", "group", "test"))
    assert list(root).index(envs[0]) < first_node, f"{launch}: <env ROS_IP> after the first node"


def test_episode_env_is_loopback_unless_set(monkeypatch, tmp_path):
    for k in ("ROS_IP", "ROS_HOSTNAME"):
        monkeypatch.delenv(k, raising=False)
    env = episode_env(12345, tmp_path)
    assert env["ROS_IP"] == "127.0.0.1" and env["ROS_MASTER_URI"] == "http://localhost:12345"
    monkeypatch.setenv("ROS_HOSTNAME", "robot.local")
    assert "ROS_IP" not in episode_env(12345, tmp_path)
    monkeypatch.delenv("ROS_HOSTNAME")
    monkeypatch.setenv("ROS_IP", "10.0.0.7")
    assert episode_env(12345, tmp_path)["ROS_IP"] == "10.0.0.7"
