"""Node parameters: the commented YAML mirrors the dataclass; bad values are refused naming the key."""
import dataclasses
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from social_common.params import ParameterError, from_mapping
from social_sim.core.node_params import SimulatorNodeParams

CONFIG = Path(__file__).resolve().parents[2] / "config" / "simulator.yaml"


def test_config_yaml_matches_dataclass_defaults():
    data = yaml.safe_load(CONFIG.read_text())
    defaults = {f.name: f.default for f in dataclasses.fields(SimulatorNodeParams)}
    assert data == defaults


def test_every_config_key_has_a_comment_block():
    lines = CONFIG.read_text().splitlines()
    for i, line in enumerate(lines):
        if line and not line.startswith("#"):
            assert lines[i - 1].startswith("#"), f"{line!r} has no comment above it"


@pytest.mark.parametrize("key,value", [("real_time_factor", -1.0), ("map_resolution", 0.0), ("seed", 1.5),
                                       ("marker_rate_hz", -2.0), ("scenario", 3), ("real_time_fator", 1.0)])
def test_bad_node_parameters_are_refused_with_the_key(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(SimulatorNodeParams, {key: value}, "/simulator")


def test_core_never_imports_ros():
    code = ("import sys, social_sim.core.simulation, social_sim.core.training_data, social_sim.core.occupancy, "
            "social_sim.core.node_params; bad = [m for m in sys.modules if m.split('.')[0] in "
            "('rospy', 'genpy', 'tf2_ros', 'sensor_msgs', 'human_tracker.msg')]; print(bad); sys.exit(bool(bad))")
    src = Path(__file__).resolve().parents[2] / "src"
    tracker = Path(__file__).resolve().parents[3] / "human_tracker" / "src"
    common = Path(__file__).resolve().parents[3] / "social_common" / "src"
    env = {"PYTHONPATH": f"{src}:{tracker}:{common}", "PATH": "/usr/bin:/bin"}
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
