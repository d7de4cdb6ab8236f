"""launch/robot.launch splits perception and planning over two computers with ROS 1 <machine>s (issue 12,
item 10): parsed with roslaunch's own loader (no master, no ssh), as `roslaunch --nodes` does."""
import subprocess
from pathlib import Path

import pytest

roslaunch_config = pytest.importorskip("roslaunch.config", reason="python3-roslaunch not installed")

ROOT = Path(__file__).resolve().parents[3]
ROBOT = str(ROOT / "launch" / "robot.launch")
BASE_ARGS = ["map:=/tmp/map.yaml", "pose_model:=/tmp/movenet.onnx"]
PERCEPTION = {"/leg_detector", "/pose_detector", "/fusion", "/base_to_laser", "/calibration_tf"}
PLANNING = {"/navigator", "/map_publisher", "/map_to_odom", "/personal_space_markers"}


def have_packages() -> bool:
    """roslaunch resolves $(find social_eval): the devel space must be sourced (make test does)."""
    try:
        return subprocess.run(["rospack", "find", "social_eval"], capture_output=True).returncode == 0
    except FileNotFoundError:
        return False


pytestmark = pytest.mark.skipif(not have_packages(), reason="devel space not sourced (source devel/setup.bash)")


def machines_of(args):
    """{node name: (machine name, address)} of robot.launch with ``args``."""
    config = roslaunch_config.load_config_default([(ROBOT, BASE_ARGS + list(args))], None)
    return {f"/{n.name}" if not n.namespace.strip("/") else n.namespace + n.name:
            (n.machine_name or "", n.machine.address if n.machine else None) for n in config.nodes}


def test_one_computer_by_default():
    nodes = machines_of(["rviz:=true"])
    assert PERCEPTION | PLANNING <= set(nodes)
    assert all(machine == "" for machine, _ in nodes.values()), nodes


def test_perception_and_planning_on_two_computers():
    nodes = machines_of(["rviz:=true", "perception_address:=192.0.2.2", "perception_user:=robot",
                         "planning_address:=192.0.2.3"])
    for name in PERCEPTION:
        assert nodes[name] == ("perception", "192.0.2.2"), name
    for name in PLANNING:
        assert nodes[name] == ("planning", "192.0.2.3"), name
    assert nodes["/rviz"][0] == "", "rviz stays on the computer roslaunch runs on"
    config = roslaunch_config.load_config_default(
        [(ROBOT, BASE_ARGS + ["perception_address:=192.0.2.2", "perception_user:=robot"])], None)
    perception = config.machines["perception"]
    assert perception.user == "robot"
    assert perception.env_loader.endswith("tools/env_loader.sh")


def test_only_perception_remote():
    nodes = machines_of(["perception_address:=192.0.2.2"])
    assert all(nodes[n][0] == "perception" for n in PERCEPTION)
    assert all(nodes[n][0] == "" for n in PLANNING if n in nodes)


def test_env_loader_sets_ros_ip_towards_the_master(tmp_path):
    if not (ROOT / "devel" / "setup.bash").exists():
        pytest.skip("no devel space")
    env = {"PATH": "/usr/bin:/bin:/usr/sbin:/sbin", "HOME": str(tmp_path),
           "ROS_MASTER_URI": "http://127.0.0.1:11311"}
    out = subprocess.run([str(ROOT / "tools" / "env_loader.sh"), "printenv", "ROS_IP"], env=env,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "127.0.0.1"
    env["ROS_HOSTNAME"] = "robot.local"  # the user's choice is kept
    out = subprocess.run([str(ROOT / "tools" / "env_loader.sh"), "printenv", "ROS_IP"], env=env,
                         capture_output=True, text=True)
    assert out.stdout.strip() == ""
