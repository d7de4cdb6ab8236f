"""ArUco camera-LiDAR calibration on synthetic data: a marker rendered with known intrinsics and pose
plus a synthetic scan of the box face must give back the known camera offsets within 1 cm."""
import dataclasses
import math
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from human_tracker.core.calibration import (CalibrationAccumulator, CalibrationParams, MarkerDetector,
                                            camera_offsets, front_distance, launch_snippet, transform_dict,
                                            write_outputs)
from social_common.params import ParameterError, from_mapping

CONFIG = Path(__file__).resolve().parents[3] / "config" / "calibration.yaml"
K = np.array([[615.0, 0, 322.0], [0, 615.0, 238.0], [0, 0, 1]])
# Ground truth: camera at (dx, dy, dz) in the LiDAR frame, axes parallel; box face at x = D; marker
# centre on the LiDAR x axis at MARKER_HEIGHT above the scan plane.
TRUE_OFFSET = np.array([0.12, -0.035, 0.25])
FACE_DISTANCE = 1.4
MARKER_HEIGHT = 0.1
PARAMS = CalibrationParams(marker_size_m=0.15, marker_id=7, marker_height_above_lidar_m=MARKER_HEIGHT, frames=10)


def render_marker(marker_in_camera: np.ndarray, rotation: np.ndarray, rng: np.random.Generator,
                  marker_size_m: float = 0.15, marker_id: int = 7) -> np.ndarray:
    """640x480 mono8 image of a marker on white paper (1.5 x the marker), grey background, noise."""
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_4X4_50)
    side_px = 300
    marker = cv2.aruco.generateImageMarker(dictionary, marker_id, side_px)
    paper_px = int(side_px * 1.5)
    paper = np.full((paper_px, paper_px), 255, np.uint8)
    o = (paper_px - side_px) // 2
    paper[o:o + side_px, o:o + side_px] = marker
    paper_m = marker_size_m * paper_px / side_px
    # paper pixel (col, row) -> marker plane (X right, Y up), metres
    to_plane = np.array([[paper_m / paper_px, 0, 0.5 * paper_m / paper_px - paper_m / 2],
                         [0, -paper_m / paper_px, paper_m / 2 - 0.5 * paper_m / paper_px],
                         [0, 0, 1]])
    homography = K @ np.column_stack([rotation[:, 0], rotation[:, 1], marker_in_camera]) @ to_plane
    image = cv2.warpPerspective(paper, homography, (640, 480), flags=cv2.INTER_LINEAR,
                                borderMode=cv2.BORDER_CONSTANT, borderValue=110)
    noisy = image.astype(float) + rng.normal(0, 3.0, image.shape)
    return np.clip(noisy, 0, 255).astype(np.uint8)


def synthetic_scan(rng: np.random.Generator, distance: float = FACE_DISTANCE, beams: int = 720):
    """LaserScan fields of a 0.6 m wide box face at x = distance in front of a 4 m wall, 1 cm noise."""
    angle_min, inc = -math.pi, 2 * math.pi / beams
    theta = angle_min + inc * np.arange(beams)
    ranges = np.full(beams, 4.0)
    on_face = (np.cos(theta) > 0) & (np.abs(distance * np.tan(theta)) < 0.3)
    ranges[on_face] = distance / np.cos(theta[on_face])
    ranges += rng.normal(0, 0.01, beams)
    return ranges, angle_min, inc


def facing_rotation(yaw_deg: float = 0.0) -> np.ndarray:
    """Marker axes in the optical frame: face-on (x right, y up, z towards the camera), then a yaw."""
    face_on = np.diag([1.0, -1.0, -1.0])
    a = math.radians(yaw_deg)
    yaw = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
    return yaw @ face_on


def true_marker_in_camera() -> np.ndarray:
    dx, dy, dz = TRUE_OFFSET
    return np.array([dy, dz - MARKER_HEIGHT, FACE_DISTANCE - dx])


def test_synthetic_marker_and_scan_give_known_offsets_within_1cm():
    rng = np.random.default_rng(4)
    detector = MarkerDetector(PARAMS, K)
    acc = CalibrationAccumulator(PARAMS)
    while not acc.done:
        obs = detector.observe(render_marker(true_marker_in_camera(), facing_rotation(), rng))
        ranges, angle_min, inc = synthetic_scan(rng)
        assert acc.add(obs, front_distance(ranges, angle_min, inc, 0.05, 30.0, PARAMS)) == ""
    result = acc.result()
    assert result.frames == 10
    np.testing.assert_allclose(result.offset_m, TRUE_OFFSET, atol=0.01)
    assert np.all(result.std_m < 0.01)
    assert result.tilt_deg < 3.0


def test_marker_pose_recovered_for_a_turned_marker():
    rng = np.random.default_rng(1)
    obs = MarkerDetector(PARAMS, K).observe(render_marker(np.array([0.2, -0.05, 1.1]), facing_rotation(20), rng))
    np.testing.assert_allclose(obs.position, [0.2, -0.05, 1.1], atol=0.01)
    assert obs.tilt_deg == pytest.approx(20, abs=2)


def test_paper_equations_dx_is_d_minus_za_and_dy_is_xa():
    np.testing.assert_allclose(camera_offsets(np.array([0.04, 0.2, 1.1]), 1.3, CalibrationParams()),
                               [0.2, 0.04, 0.2])


def test_no_marker_and_wrong_id_give_reasons():
    rng = np.random.default_rng(2)
    detector = MarkerDetector(PARAMS, K)
    assert "no ArUco marker" in detector.observe(np.full((480, 640), 128, np.uint8)).reason
    other = render_marker(true_marker_in_camera(), facing_rotation(), rng, marker_id=3)
    obs = detector.observe(other)
    assert obs.position is None and "id 7 not seen" in obs.reason and "3" in obs.reason
    anyid = MarkerDetector(dataclasses.replace(PARAMS, marker_id=-1), K).observe(other)
    assert anyid.marker_id == 3


def test_front_distance_is_robust_to_nan_inf_outliers_and_negative_increment():
    rng = np.random.default_rng(3)
    params = dataclasses.replace(PARAMS, beam_half_width_deg=2.2)  # 9 beams of 0.5 deg
    ranges, angle_min, inc = synthetic_scan(rng, distance=2.0)
    centre = int(round(-angle_min / inc))
    ranges[centre] = np.nan
    ranges[centre + 1] = np.inf
    ranges[centre - 1] = 0.3  # a stray reflection: valid, but the median ignores it
    forward = front_distance(ranges, angle_min, inc, 0.05, 30.0, params)
    reverse = front_distance(ranges[::-1], angle_min + inc * (len(ranges) - 1), -inc, 0.05, 30.0, params)
    assert forward.distance_m == pytest.approx(2.0, abs=0.01)
    assert forward.beams == 7
    assert reverse.distance_m == pytest.approx(forward.distance_m)
    assert reverse.beams == 7


def test_scan_without_beams_ahead_is_refused_with_reason():
    far = front_distance(np.full(100, np.nan), -0.5, 0.01, 0.05, 30.0, PARAMS)
    assert far.distance_m is None and "valid beams" in far.reason
    assert front_distance([], 0.0, 0.01, 0.05, 30.0, PARAMS).distance_m is None
    acc = CalibrationAccumulator(PARAMS)
    assert "valid beams" in acc.add(MarkerDetector(PARAMS, K).observe(
        render_marker(true_marker_in_camera(), facing_rotation(), np.random.default_rng(0))), far)
    assert acc.result() is None


def test_yaml_and_launch_snippet_publish_the_transform(tmp_path):
    acc = CalibrationAccumulator(PARAMS)
    acc.offsets = [np.array([0.1, -0.03, 0.2]), np.array([0.12, -0.05, 0.22])]
    acc.tilts = [1.0, 2.0]
    result = acc.result()
    warnings = write_outputs(result, PARAMS, str(tmp_path / "t.yaml"), str(tmp_path / "t.launch"))
    data = yaml.safe_load((tmp_path / "t.yaml").read_text())
    assert data["translation_m"] == {"x": 0.11, "y": -0.04, "z": 0.21}
    assert data["parent_frame"] == "laser" and data["child_frame"] == "camera_link"
    assert data["std_m"]["x"] == pytest.approx(0.01)
    assert warnings == []
    launch = (tmp_path / "t.launch").read_text()
    assert 'pkg="tf" type="static_transform_publisher"' in launch
    assert 'args="0.1100 -0.0400 0.2100 0.000000 0.000000 0.000000 laser camera_link 100"' in launch
    optical = dataclasses.replace(PARAMS, child_frame="camera_color_optical_frame", child_is_optical=True)
    assert "-1.570796 0.000000 -1.570796 laser camera_color_optical_frame" in launch_snippet(result, optical)
    assert transform_dict(result, optical)["rotation_rad"]["yaw"] == pytest.approx(-math.pi / 2, abs=1e-6)


def test_large_spread_is_warned():
    acc = CalibrationAccumulator(PARAMS)
    acc.offsets = [np.array([0.1, 0.0, 0.2]), np.array([0.2, 0.0, 0.2])]
    acc.tilts = [0.0, 0.0]
    warnings = write_outputs(acc.result(), PARAMS, "/dev/null", "/dev/null")
    assert len(warnings) == 1 and "std of x" in warnings[0]


def test_calibration_yaml_mirrors_defaults_and_bad_values_are_refused():
    values = yaml.safe_load(CONFIG.read_text())
    assert values == dataclasses.asdict(CalibrationParams())
    for bad in ("DICT_NOPE", "DetectorParameters"):
        with pytest.raises(ParameterError, match="dictionary"):
            from_mapping(CalibrationParams, {"dictionary": bad})
    with pytest.raises(ParameterError, match="marker_size_m"):
        from_mapping(CalibrationParams, {"marker_size_m": 0.0})
    with pytest.raises(ParameterError, match="child_frame"):
        from_mapping(CalibrationParams, {"child_frame": ""})


def test_offline_script_recovers_offsets_from_a_synthetic_bag(tmp_path):
    rosbag = pytest.importorskip("rosbag", reason="rosbag (ROS) not importable")
    sensor_msgs = pytest.importorskip("sensor_msgs.msg", reason="sensor_msgs (ROS) not importable")
    import subprocess
    import sys

    import rospy

    rng = np.random.default_rng(5)
    bag_path = tmp_path / "calib.bag"
    with rosbag.Bag(str(bag_path), "w") as bag:
        info = sensor_msgs.CameraInfo(width=640, height=480, K=K.reshape(9).tolist(), D=[0.0] * 5,
                                      distortion_model="plumb_bob")
        for i in range(12):
            stamp = rospy.Time(100 + 0.1 * i)
            image = render_marker(true_marker_in_camera(), facing_rotation(), rng)
            img = sensor_msgs.Image(height=480, width=640, encoding="mono8", step=640, data=image.tobytes())
            img.header.stamp = stamp
            ranges, angle_min, inc = synthetic_scan(rng)
            scan = sensor_msgs.LaserScan(angle_min=angle_min, angle_max=angle_min + inc * (len(ranges) - 1),
                                         angle_increment=inc, range_min=0.05, range_max=30.0,
                                         ranges=ranges.tolist())
            scan.header.stamp = stamp + rospy.Duration(0.01)
            info.header.stamp = stamp
            bag.write("/camera/color/camera_info", info, stamp)
            bag.write("/camera/color/image_raw", img, stamp)
            bag.write("/scan", scan, scan.header.stamp)
    params_file = tmp_path / "params.yaml"
    params_file.write_text(yaml.safe_dump({"marker_id": 7, "marker_height_above_lidar_m": MARKER_HEIGHT}))
    script = Path(__file__).resolve().parents[2] / "scripts" / "calibrate_camera_lidar"
    out = subprocess.run([sys.executable, str(script), "--bag", str(bag_path), "--params", str(params_file),
                          "--frames", "10", "--output-yaml", str(tmp_path / "c.yaml"),
                          "--output-launch", str(tmp_path / "c.launch")],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    data = yaml.safe_load((tmp_path / "c.yaml").read_text())
    assert data["frames"] == 10
    got = [data["translation_m"][k] for k in "xyz"]
    np.testing.assert_allclose(got, TRUE_OFFSET, atol=0.01)
    assert "static_transform_publisher" in (tmp_path / "c.launch").read_text()


def test_offline_script_has_help_and_refuses_missing_bag(tmp_path):
    import subprocess
    import sys

    script = Path(__file__).resolve().parents[2] / "scripts" / "calibrate_camera_lidar"
    helped = subprocess.run([sys.executable, str(script), "--help"], capture_output=True, text=True, timeout=60)
    assert helped.returncode == 0 and "--bag" in helped.stdout
    missing = subprocess.run([sys.executable, str(script), "--bag", str(tmp_path / "none.bag")],
                             capture_output=True, text=True, timeout=60)
    assert missing.returncode == 2 and "none.bag not found" in missing.stderr


# --- D4 (issue 12): frame names, XML escaping, output paths ----------------------------------------
def _result():
    acc = CalibrationAccumulator(PARAMS)
    acc.offsets, acc.tilts = [np.array([0.1, -0.03, 0.2])], [0.0]
    return acc.result()


@pytest.mark.parametrize("bad", ['laser" evil="1', "laser\tcam", "laser cam", "la<ser", "a&b", "1laser",
                                 "~laser", "laser/", "a//b", "", "/", "läser", "laser\n"])
@pytest.mark.parametrize("key", ["parent_frame", "child_frame"])
def test_frames_must_be_ros_graph_names(key, bad):
    with pytest.raises(ParameterError, match=key):
        from_mapping(CalibrationParams, {key: bad})


@pytest.mark.parametrize("good", ["laser", "/laser", "robot1/laser_frame", "base_link", "L2"])
def test_legal_graph_names_are_accepted(good):
    assert from_mapping(CalibrationParams, {"parent_frame": good}).parent_frame == good


def test_parent_and_child_frame_must_differ():
    with pytest.raises(ParameterError, match="child_frame"):
        from_mapping(CalibrationParams, {"parent_frame": "laser", "child_frame": "/laser"})


def test_launch_snippet_escapes_every_value_even_unvalidated_ones():
    import xml.etree.ElementTree as ET

    # Built without validate(): the snippet itself must still be safe.
    evil = dataclasses.replace(PARAMS, parent_frame='laser"/><node pkg="x" type="rm -rf" name="y',
                               child_frame="cam&<tab>\t--")
    text = launch_snippet(_result(), evil)
    root = ET.fromstring(text)           # well-formed (the comment holds no '--' either)
    nodes = root.findall("node")
    assert len(nodes) == 1 and set(nodes[0].attrib) == {"pkg", "type", "name", "args"}
    assert nodes[0].attrib["args"].split(" ")[6] == evil.parent_frame.split(" ")[0]
    assert evil.child_frame in nodes[0].attrib["args"]
    ok = ET.fromstring(launch_snippet(_result(), PARAMS)).find("node").attrib
    assert ok["args"].endswith("laser camera_link 100") and ok["type"] == "static_transform_publisher"


def test_output_paths_need_an_existing_directory_and_force_to_overwrite(tmp_path):
    from human_tracker.core.calibration import OutputPathError, check_output_paths

    y, l = tmp_path / "c.yaml", tmp_path / "c.launch"
    with pytest.raises(OutputPathError, match="does not exist"):
        write_outputs(_result(), PARAMS, str(tmp_path / "no_dir" / "c.yaml"), str(l))
    assert not l.exists()                        # nothing written when any path is refused
    with pytest.raises(OutputPathError, match="is a directory"):
        check_output_paths([str(tmp_path), str(l)])
    with pytest.raises(OutputPathError, match="same file"):
        check_output_paths([str(y), str(y)])
    write_outputs(_result(), PARAMS, str(y), str(l))
    y.write_text("keep me")
    with pytest.raises(OutputPathError, match="--force"):
        write_outputs(_result(), PARAMS, str(y), str(l))
    assert y.read_text() == "keep me"
    write_outputs(_result(), PARAMS, str(y), str(l), force=True)
    assert yaml.safe_load(y.read_text())["frames"] == 1
    check_output_paths(["/dev/null", "/dev/null"])  # devices are written to, never replaced


def test_offline_script_refuses_existing_output_and_missing_directory_before_reading(tmp_path):
    import subprocess
    import sys

    script = Path(__file__).resolve().parents[2] / "scripts" / "calibrate_camera_lidar"
    existing = tmp_path / "c.yaml"
    existing.write_text("old")
    run = subprocess.run([sys.executable, str(script), "--bag", str(tmp_path / "none.bag"), "--output-yaml",
                          str(existing), "--output-launch", str(tmp_path / "c.launch")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "exists" in run.stderr and "--force" in run.stderr
    assert existing.read_text() == "old"
    run = subprocess.run([sys.executable, str(script), "--bag", str(tmp_path / "none.bag"), "--output-yaml",
                          str(tmp_path / "nodir" / "c.yaml")], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "does not exist" in run.stderr
    run = subprocess.run([sys.executable, str(script), "--bag", str(tmp_path / "none.bag"), "--force",
                          "--output-yaml", str(existing), "--output-launch", str(tmp_path / "c.launch")],
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "none.bag not found" in run.stderr   # --force passes the check
