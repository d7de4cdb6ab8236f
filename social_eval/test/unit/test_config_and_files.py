"""config/social_eval.yaml vs the dataclass, robot files (calibration, map), start_gate arguments, and
that the core imports no ROS."""
import ast
import dataclasses
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from human_tracker.core.calibration import CalibrationParams, CalibrationResult, write_outputs
from social_common.params import ParameterError
from social_eval.core.eval_params import EvalParams, load_eval_params
from social_eval.core.robot_files import calibration_transform, load_map

ROOT = Path(__file__).resolve().parents[3]


def test_yaml_mirrors_the_dataclass_defaults():
    data = yaml.safe_load((ROOT / "config/social_eval.yaml").read_text())
    assert set(data) == {f.name for f in dataclasses.fields(EvalParams)}
    assert load_eval_params(ROOT / "config/social_eval.yaml") == EvalParams()


def test_bad_eval_parameters_are_refused_with_the_key_named(tmp_path):
    path = tmp_path / "e.yaml"
    for text, key in (("discomfort_distance: -1\n", "discomfort_distance"),
                      ("intrusion_cost_threshold: 300\n", "intrusion_cost_threshold"),
                      ("stop_on_collision: 1\n", "stop_on_collision"), ("typo: 1\n", "typo"),
                      ("loop_angle: 3.0\n", "loop_angle"), ("loop_window: 0\n", "loop_window"),
                      ("loop_speed: -0.1\n", "loop_speed"), ("loop_moving_fraction: 1.5\n", "loop_moving_fraction")):
        path.write_text(text)
        with pytest.raises(ParameterError, match=key):
            load_eval_params(path)
    with pytest.raises(ParameterError, match="cannot read"):
        load_eval_params(tmp_path / "none.yaml")


def test_calibration_yaml_written_by_the_calibration_script_is_read_back(tmp_path):
    params = CalibrationParams(child_is_optical=True)
    result = CalibrationResult(np.array([0.12, -0.03, 0.25]), np.array([0.001, 0.002, 0.001]), 30, 1.0)
    write_outputs(result, params, str(tmp_path / "calib.yaml"), str(tmp_path / "calib.launch"))
    tf = calibration_transform(tmp_path / "calib.yaml")
    assert (tf.parent_frame, tf.child_frame) == ("laser", "camera_link")
    assert tf.translation == pytest.approx((0.12, -0.03, 0.25))
    assert (tf.yaw, tf.roll) == pytest.approx((-np.pi / 2, -np.pi / 2), abs=1e-5)


def test_malformed_calibration_files_name_the_key(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("parent_frame: laser\nchild_frame: camera_link\ntranslation_m: {x: 0, y: 0}\n"
                    "rotation_rad: {yaw: 0, pitch: 0, roll: 0}\n")
    with pytest.raises(ParameterError, match="translation_m: z"):
        calibration_transform(path)
    path.write_text("parent_frame: ''\n")
    with pytest.raises(ParameterError, match="parent_frame"):
        calibration_transform(path)
    with pytest.raises(ParameterError, match="cannot read"):
        calibration_transform(tmp_path / "missing.yaml")


def test_map_server_map_is_read_bottom_row_first(tmp_path):
    image = np.full((4, 5), 254, np.uint8)  # free
    image[0, :] = 0                          # top row occupied
    image[3, 0] = 205                        # unknown grey at the bottom-left
    cv2.imwrite(str(tmp_path / "m.pgm"), image)
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    grid = load_map(tmp_path / "m.yaml")
    assert grid.data.shape == (4, 5) and grid.resolution == 0.05 and grid.origin == (-1.0, -2.0, 0.0)
    assert grid.data[3].tolist() == [100] * 5 and grid.data[0, 0] == -1 and grid.data[1, 1] == 0
    (tmp_path / "m.yaml").write_text("image: nothere.pgm\nresolution: 0.05\n")
    with pytest.raises(ParameterError, match="image"):
        load_map(tmp_path / "m.yaml")


def test_core_modules_import_no_ros():
    banned = {"rospy", "rosgraph", "rosnode", "tf2_ros", "actionlib", "geometry_msgs", "nav_msgs", "std_msgs"}
    for path in (ROOT / "social_eval/src/social_eval/core").glob("*.py"):
        tree = ast.parse(path.read_text())
        names = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
        names |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
        assert not names & banned, f"{path.name} imports {names & banned}"
        assert not any(n.endswith(".msg") for n in names), path.name
