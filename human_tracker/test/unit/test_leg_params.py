"""Leg detector parameters: YAML mirrors the dataclass; bad values are refused with the key named."""
import dataclasses
from pathlib import Path

import pytest
import yaml

from human_tracker.core.leg_params import LegDetectorParams
from social_common.params import ParameterError, from_mapping

YAML = Path(__file__).resolve().parents[3] / "config" / "leg_detector.yaml"


def test_yaml_keys_and_defaults_equal_the_dataclass():
    values = yaml.safe_load(YAML.read_text())
    defaults = {f.name: f.default for f in dataclasses.fields(LegDetectorParams)}
    assert values == defaults
    from_mapping(LegDetectorParams, values).validate()


def test_every_yaml_key_has_a_comment_block_with_unit_and_default():
    lines = YAML.read_text().splitlines()
    for i, line in enumerate(lines):
        if line and not line.startswith("#"):
            key = line.split(":")[0]
            block = []
            j = i - 1
            while j >= 0 and lines[j].startswith("#"):
                block.append(lines[j])
                j -= 1
            text = " ".join(block)
            assert "unit:" in text and "default:" in text, key


@pytest.mark.parametrize("key, value", [
    ("cluster_distance", 0.0), ("cluster_distance", float("nan")), ("min_points_per_cluster", 2),
    ("min_points_per_cluster", 3.5), ("max_detect_distance", -1.0),
    ("leg_probability_threshold", 1.5), ("max_leg_pair_distance", 0.0),
    ("lone_leg_confidence_scale", 0.0), ("position_std_floor", 0.0),
    ("lone_leg_position_std", -0.1), ("model_path", 3), ("inference_threads", 0),
])
def test_out_of_range_values_are_refused_naming_the_key(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(LegDetectorParams, {key: value}, context="/leg_detector")


def test_unknown_and_mistyped_keys_are_refused():
    with pytest.raises(ParameterError, match="cluster_dist"):
        from_mapping(LegDetectorParams, {"cluster_dist": 0.1})
    with pytest.raises(ParameterError, match="publish_lone_legs"):
        from_mapping(LegDetectorParams, {"publish_lone_legs": "yes"})
