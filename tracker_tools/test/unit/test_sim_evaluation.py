"""social_sim scenarios through the trackers without ROS: frames, controller, scores."""
import math

import numpy as np
import pytest

from social_sim.core.scenario import load_scenario
from social_sim.core.simulation import Simulation

from human_tracker.core.tracker_params import TrackerParams
from tracker_tools.core import sim_evaluation as se

#: Room 8 m x 6 m, robot at the origin facing +x, one person standing 2.5 m ahead.
STANDING_PERSON = """
name: standing_person_ahead
seed: 4
time_limit: 10.0
world:
  walls:
    - rectangle: {center: [1.0, 0.0], size: [8.0, 6.0]}
robot:
  start: [0.0, 0.0, 0.0]
pedestrians:
  - {id: 7, start: [2.5, 0.3], heading: 3.14, behaviour: scripted}
"""


def write(tmp_path, text, name="scenario.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_camera_only_tracks_the_standing_person_within_8_cm_rmse(tmp_path):
    # Three camera hits confirm (the shipped five confident hits were chosen for LiDAR-only real
    # recordings, issue 10); this test is about the camera pipeline's accuracy over 4 s.
    params = TrackerParams(confirm_hits=3, confirm_min_confidence=0.0)
    result = se.evaluate_scenario(write(tmp_path, STANDING_PERSON), duration=4.0, drive="stand",
                                  params=params)
    s = result.summaries["camera_only"]
    assert list(result.summaries) == ["camera_only"]          # no leg detector given
    assert s.num_objects == 40                                 # 10 Hz truth frames over 4 s
    assert s.rmse < 0.08 and s.recall > 0.85 and s.precision == 1.0 and s.id_switches == 0
    assert result.counts["camera_detections"] > 30
    track = np.array(next(iter(result.tracks["camera_only"].values())))
    np.testing.assert_allclose(track[-1, 1:], [2.5, 0.3], atol=0.1)


def test_camera_detections_land_on_the_person_in_map_with_turned_robot_and_offset_mount(tmp_path):
    text = STANDING_PERSON.replace("start: [0.0, 0.0, 0.0]", "start: [-1.0, 1.5, -0.4]") + """
camera: {mount_x: 0.3, mount_y: -0.1, mount_z: 0.8, mount_yaw: -0.2, keypoint_jitter_px: 0.0,
         subpixel: 0.0, miss_rate: 0.0, latency: 0.0}
"""
    scenario = load_scenario(str(write(tmp_path, text)))
    sim = Simulation(scenario)
    frames = [f for out in sim.run(1.0) for f in out.camera_frames]
    assert frames and all(len(f.detections) == 1 for f in frames)
    batch = frames[-1].to_detection_batch()
    T = se.optical_to_map(frames[-1].camera_pose, scenario.camera.mount_z, batch.frame_id)
    np.testing.assert_allclose(T.apply(batch.detections[0].position)[:2], [2.5, 0.3], atol=1e-6)
    # The camera view built from the same transform looks at the person.
    view = se.CameraView.from_optical_frame(T.rotation, T.translation, TrackerParams())
    assert view.contains(np.array([[2.5, 0.3]])).tolist() == [True]


def test_scan_end_points_land_on_the_walls_in_map_with_rotated_laser(tmp_path):
    text = STANDING_PERSON.replace("start: [0.0, 0.0, 0.0]", "start: [0.5, -1.0, 2.0]").replace(
        "pedestrians:\n  - {id: 7, start: [2.5, 0.3], heading: 3.14, behaviour: scripted}\n",
        "pedestrians: []\n") + "lidar: {mount_x: 0.1, mount_yaw: 3.14159, noise_sigma: 0.0}\n"
    scenario = load_scenario(str(write(tmp_path, text)))
    scan = next(s for out in Simulation(scenario).run(0.2) for s in out.scans)
    a = scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges))
    ok = np.isfinite(scan.ranges)
    r = scan.ranges[ok].astype(float)
    pts = np.column_stack([r * np.cos(a[ok]), r * np.sin(a[ok]), np.zeros(ok.sum())])
    xy = se.laser_to_map(scan.laser_pose, scenario.lidar.mount_z).apply(pts)[:, :2]
    # Distance of every end point to the nearest wall of the rectangle x in [-3, 5], y in [-3, 3].
    to_wall = np.min(np.abs(np.column_stack([xy[:, 0] + 3.0, xy[:, 0] - 5.0,
                                             xy[:, 1] + 3.0, xy[:, 1] - 3.0])), axis=1)
    assert ok.sum() > 400 and to_wall.max() < 1e-3


def test_goal_controller_drives_the_robot_to_the_goal_and_stops(tmp_path):
    text = STANDING_PERSON.replace("start: [0.0, 0.0, 0.0]",
                                   "start: [0.0, -2.0, 1.0]\n  goal: [3.0, -2.0, 0.0]")
    scenario = load_scenario(str(write(tmp_path, text)))
    sim = Simulation(scenario)
    control = se.GoalController((3.0, -2.0))
    for _ in sim.run(10.0, control):
        pass
    s = sim.robot.state
    assert math.hypot(s.x - 3.0, s.y + 2.0) < control.tolerance + 0.05 and abs(s.v) < 0.05


def test_robot_standing_still_with_drive_stand(tmp_path):
    text = STANDING_PERSON.replace("start: [0.0, 0.0, 0.0]",
                                   "start: [0.0, 0.0, 0.0]\n  goal: [3.0, -2.0, 0.0]")
    result = se.evaluate_scenario(write(tmp_path, text), duration=1.0, drive="stand")
    assert {(x, y) for _, x, y in result.robot_path} == {(0.0, 0.0)}
    with pytest.raises(ValueError, match="drive"):
        se.evaluate_scenario(write(tmp_path, text), duration=1.0, drive="fly")


def test_tracker_camera_model_is_the_simulated_camera():
    scenario = load_scenario(str(se.Path(se.__file__).resolve().parents[4]
                                 / "social_sim" / "worlds" / "crossing_person.yaml"))
    p = se.tracker_params_for(scenario, TrackerParams())
    assert p.camera_hfov_deg == pytest.approx(math.degrees(scenario.camera.horizontal_fov))
    assert (p.camera_min_range, p.camera_max_range) == (scenario.camera.min_range,
                                                        scenario.camera.max_range)
    p.validate()


def test_three_runs_with_the_committed_leg_detector(tmp_path):
    from human_tracker.core.leg_classifier import LegModelError
    try:
        detect, model = se.make_leg_detector()
    except LegModelError as exc:
        pytest.skip(f"committed leg model unusable right now: {exc}")
    assert model.size_bytes > 0 and len(model.sha256) == 12
    result = se.evaluate_scenario(write(tmp_path, STANDING_PERSON), duration=3.0, drive="stand",
                                  leg_detector=detect)
    assert list(result.summaries) == ["fused", "lidar_only", "camera_only"]
    assert result.counts["scans"] == 30 and result.counts["scans_refused"] == 0
    # Whatever the leg model finds, the camera keeps the fused track on the person.
    fused = result.summaries["fused"]
    assert fused.recall > 0.8 and fused.rmse < 0.15
    table = se.results_table([result])
    assert table.count("| standing_person_ahead |") == 3


def test_track_on_a_person_just_beyond_the_truth_range_is_not_a_false_positive():
    scored, beyond = np.array([[1.0, 0.0]]), np.array([[4.1, 0.0]])
    assert se._on_dont_care(np.array([4.05, 0.0]), scored, beyond, 0.3)
    assert not se._on_dont_care(np.array([2.0, 0.0]), scored, beyond, 0.3)      # on nobody
    assert not se._on_dont_care(np.array([1.1, 0.0]), scored, beyond, 0.3)      # on a scored one
    assert not se._on_dont_care(np.array([4.05, 0.0]), scored, np.zeros((0, 2)), 0.3)


def test_common_rmse_uses_only_pairs_every_run_matched_where_both_sensors_saw():
    from human_tracker.core.mot_metrics import MotEvaluator

    a, b = MotEvaluator(0.3), MotEvaluator(0.3)
    truth = np.array([[0.0, 0.0], [5.0, 0.0]])
    a.add_frame([1, 2], truth, [10, 11], np.array([[0.1, 0.0], [5.2, 0.0]]))
    b.add_frame([1, 2], truth, [20], np.array([[0.0, 0.2]]))                    # misses person 2
    a.add_frame([1, 2], truth, [10, 11], np.array([[0.05, 0.0], [5.0, 0.0]]))
    b.add_frame([1, 2], truth, [20, 21], np.array([[0.0, 0.1], [5.0, 0.1]]))
    rmse, pairs = se.common_rmse({"a": a, "b": b})
    assert pairs == 3
    assert rmse["a"] == pytest.approx(np.sqrt((0.1 ** 2 + 0.05 ** 2 + 0.0) / 3))
    rmse, pairs = se.common_rmse({"a": a, "b": b}, within={(1, 1)})
    assert pairs == 1 and rmse["b"] == pytest.approx(0.1)
    rmse, pairs = se.common_rmse({"a": a})
    assert pairs == 0 and np.isnan(rmse["a"])
