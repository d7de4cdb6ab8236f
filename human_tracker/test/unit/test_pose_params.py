"""Pose detector parameters: defaults valid, YAML mirrors them, bad values refused with the key named."""
import dataclasses
from pathlib import Path

import pytest
import yaml

from human_tracker.core.pose_params import PoseDetectorParams
from social_common.params import ParameterError, from_mapping

CONFIG = Path(__file__).resolve().parents[3] / "config" / "pose_detector.yaml"


def test_defaults_validate():
    PoseDetectorParams().validate()


def test_yaml_mirrors_dataclass_defaults_key_for_key():
    values = yaml.safe_load(CONFIG.read_text())
    defaults = dataclasses.asdict(PoseDetectorParams())
    assert set(values) == set(defaults)
    for key, value in values.items():
        assert value == pytest.approx(defaults[key]) if isinstance(value, float) else value == defaults[key], key


def test_every_yaml_key_has_a_comment_block():
    lines = CONFIG.read_text().splitlines()
    for i, line in enumerate(lines):
        if line and not line.startswith("#") and ":" in line:
            assert i > 0 and lines[i - 1].startswith("#"), f"key without comment: {line}"


@pytest.mark.parametrize("key, value", [
    ("keypoint_threshold", 1.5), ("person_threshold", -0.1), ("depth_window_px", 4),
    ("depth_window_wide_px", 3), ("max_depth_m", 0.1), ("stereo_baseline_m", 0.0),
    ("max_rate_hz", float("nan")), ("crop_z_max_m", -1.0), ("max_crops", -1), ("intra_op_threads", -2),
])
def test_out_of_range_value_refused_naming_key(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(PoseDetectorParams, {key: value}, "/pose_detector")


def test_unknown_key_refused():
    with pytest.raises(ParameterError, match="keypoint_treshold"):
        from_mapping(PoseDetectorParams, {"keypoint_treshold": 0.3})


def test_float_for_integer_window_refused():
    with pytest.raises(ParameterError, match="depth_window_px"):
        from_mapping(PoseDetectorParams, {"depth_window_px": 5.0})
