"""YAML files are read with the file named in every error."""
import pytest

from social_common.params import ParameterError
from social_common.yaml_files import read_yaml, read_yaml_mapping


def test_mapping_is_returned_as_is(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("a: 1\nb: [2, 3]\n")
    assert read_yaml_mapping(path, "the parameters") == {"a": 1, "b": [2, 3]}
    assert read_yaml(path, "the parameters") == {"a": 1, "b": [2, 3]}


def test_missing_and_unparsable_files_name_the_file(tmp_path):
    with pytest.raises(ParameterError, match=r"missing\.yaml: cannot read the parameters"):
        read_yaml_mapping(tmp_path / "missing.yaml", "the parameters")
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\n")
    with pytest.raises(ParameterError, match=r"bad\.yaml: cannot read the parameters"):
        read_yaml(bad, "the parameters")


def test_non_mapping_is_refused_and_empty_file_only_when_allowed(tmp_path):
    listed = tmp_path / "list.yaml"
    listed.write_text("- a\n")
    with pytest.raises(ParameterError, match=r"list\.yaml: the map must be a mapping, got list"):
        read_yaml_mapping(listed, "the map")
    empty = tmp_path / "empty.yaml"
    empty.write_text("# nothing\n")
    assert read_yaml_mapping(empty, "the map", empty_ok=True) == {}
    assert read_yaml(empty, "the map") is None
    with pytest.raises(ParameterError, match="must be a mapping, got NoneType"):
        read_yaml_mapping(empty, "the map")
