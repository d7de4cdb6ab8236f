"""Tracker parameters: defaults valid, bad values refused naming the key, YAML mirrors defaults."""
import dataclasses
from pathlib import Path

import pytest
import yaml

from human_tracker.core.tracker_params import FusionNodeParams, TrackerParams
from social_common.params import ParameterError, from_mapping

YAML = Path(__file__).resolve().parents[3] / "config" / "fusion.yaml"


def test_defaults_are_valid():
    TrackerParams().validate()


@pytest.mark.parametrize("key,value", [
    ("sigma_a", 0.0), ("r_lidar_std", -0.1), ("gate_probability", 1.0), ("confirm_hits", 0),
    ("max_age", float("nan")), ("camera_hfov_deg", 200.0), ("camera_fov_margin_deg", 40.0),
    ("camera_min_range", 6.0), ("static_speed_enter", 0.5), ("reorder_window", 2.0),
    ("kalman_backend", "eigen"), ("confidence_smoothing", 0.0), ("camera_miss_limit", -1),
    ("confirm_min_confidence", 1.5), ("confirm_min_confidence", -0.1), ("static_max_age", 0.0),
    ("lidar_extra_std", -0.01), ("camera_extra_std", float("inf")), ("camera_occlusion_radius", -1.0),
])
def test_out_of_range_value_is_refused_naming_the_key(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(TrackerParams, {key: value}, "/fusion")


def test_fractional_integer_parameter_is_refused():
    with pytest.raises(ParameterError, match="confirm_hits"):
        from_mapping(TrackerParams, {"confirm_hits": 2.5})


def test_unknown_key_is_refused():
    with pytest.raises(ParameterError, match="sigma_acc"):
        from_mapping(TrackerParams, {"sigma_acc": 1.0})


@pytest.mark.parametrize("key,value", [("fixed_frame", ""), ("min_publish_rate_hz", 0.0),
                                       ("tf_timeout", 5.0)])
def test_node_parameter_out_of_range_is_refused(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(FusionNodeParams, {key: value})


def test_yaml_mirrors_dataclass_defaults():
    data = yaml.safe_load(YAML.read_text())
    expected = {}
    for cls in (TrackerParams, FusionNodeParams):
        expected.update({f.name: f.default for f in dataclasses.fields(cls)})
    assert set(data) == set(expected), "config/fusion.yaml and the dataclasses list different keys"
    for key, default in expected.items():
        assert data[key] == default, key
    tracker_keys = {f.name for f in dataclasses.fields(TrackerParams)}
    assert from_mapping(TrackerParams, {k: v for k, v in data.items() if k in tracker_keys}) \
        == TrackerParams()
