"""Simulation loop: determinism per seed, sensor rates, latency, ROS-free driving, training-data labels."""
import numpy as np
import pytest

from social_sim.core.scenario import load_scenario
from social_sim.core.simulation import Simulation
from social_sim.core.training_data import leg_training_samples


def scans_of(scenario, seed, seconds=3.0):
    sim = Simulation(scenario, seed)
    return [s.ranges for out in sim.run(seconds, controller=lambda s: (0.3, 0.2)) for s in out.scans]


def test_same_seed_gives_identical_scans_and_different_seed_different(worlds_dir):
    scenario = load_scenario(worlds_dir / "crowd_hall.yaml")
    a, b, c = scans_of(scenario, 3), scans_of(scenario, 3), scans_of(scenario, 4)
    assert len(a) == 30
    assert all(np.array_equal(x, y, equal_nan=True) for x, y in zip(a, b))
    assert not all(np.array_equal(x, y, equal_nan=True) for x, y in zip(a, c))


def test_same_seed_gives_identical_people_and_camera_detections(worlds_dir):
    scenario = load_scenario(worlds_dir / "crowd_hall.yaml")

    def run():
        sim = Simulation(scenario)
        dets = [d.position for out in sim.run(5.0) for f in out.camera_frames for d in f.detections]
        return sim.people().positions, np.array(dets)
    (p1, d1), (p2, d2) = run(), run()
    assert np.array_equal(p1, p2) and np.array_equal(d1, d2) and len(d1) > 0


def test_sensors_run_at_their_configured_rates(worlds_dir):
    scenario = load_scenario(worlds_dir / "corridor_standing_person.yaml")
    sim = Simulation(scenario)
    outs = list(sim.run(4.0))
    scan_stamps = np.array([s.stamp for o in outs for s in o.scans])
    frame_stamps = np.array([f.stamp for o in outs for f in o.camera_frames])
    assert np.allclose(np.diff(scan_stamps), 1.0 / scenario.lidar.rate_hz)
    assert np.allclose(np.diff(frame_stamps), 1.0 / scenario.camera.rate_hz)
    assert sim.time == pytest.approx(4.0)


def test_camera_frames_are_released_after_the_latency(worlds_dir):
    scenario = load_scenario(worlds_dir / "corridor_standing_person.yaml")
    sim = Simulation(scenario)
    for out in sim.run(2.0):
        for frame in out.camera_frames:
            assert out.time == pytest.approx(frame.stamp + scenario.camera.latency)


def test_standing_person_is_seen_by_lidar_at_once_and_by_camera_within_its_range(worlds_dir):
    scenario = load_scenario(worlds_dir / "corridor_standing_person.yaml")
    sim = Simulation(scenario)
    scan = [s for out in sim.run(0.2) for s in out.scans][-1]
    r = scan.ranges.astype(float)
    ang = scan.angle_min + scan.angle_increment * np.arange(len(r))
    ok = np.isfinite(r)
    pts = np.column_stack([r[ok] * np.cos(ang[ok]), r[ok] * np.sin(ang[ok])])
    legs = sim.people().legs[0]
    assert np.min(np.linalg.norm(pts[:, None, :] - legs[None], axis=2)) < 0.1
    # 7.85 m from the camera: beyond its 5 m range, so no camera detection yet.
    assert not [f for o in sim.run(1.0) for f in o.camera_frames if f.detections]
    frames = [f for o in sim.run(10.0, controller=lambda s: (0.5, 0.0)) for f in o.camera_frames if f.detections]
    frame = frames[-1]
    (det,) = frame.detections
    cx, cy, _ = frame.camera_pose
    assert det.true_id == 1
    assert det.position[2] == pytest.approx(8.0 - cx, abs=0.15)       # depth along the corridor
    assert det.position[0] == pytest.approx(-(0.7 - cy), abs=0.1)     # person is left -> optical x < 0


def test_commanded_robot_drives_and_nan_commands_are_refused(worlds_dir):
    sim = Simulation(load_scenario(worlds_dir / "corridor_standing_person.yaml"))
    assert not sim.command(float("nan"), 0.0).accepted
    list(sim.run(3.0, controller=lambda s: (0.5, 0.0)))
    assert sim.robot.state.x > 1.0
    assert sim.robot.collisions == []


def test_driving_into_the_standing_person_records_a_collision(worlds_dir):
    sim = Simulation(load_scenario(worlds_dir / "corridor_standing_person.yaml"))
    aim = lambda s: (0.5, 2.0 * (np.arctan2(0.7 - s.robot.state.y, 8.0 - s.robot.state.x) - s.robot.state.yaw))
    events = [e for out in sim.run(25.0, controller=aim) for e in out.collisions]
    assert [(e.kind, e.object_id) for e in events][:1] == [("person", 1)]


def test_training_samples_label_the_legs_the_scan_sees(worlds_dir):
    scenario = load_scenario(worlds_dir / "leg_training_clutter.yaml")
    samples = list(leg_training_samples(scenario, duration=3.0, controller=lambda s: (0.0, 0.5)))
    assert len(samples) == 30
    seen = 0
    for sample in samples:
        assert sample.legs.shape == (12, 2) and len(sample.person_ids) == 12
        r = sample.ranges.astype(float)
        ang = sample.angle_min + sample.angle_increment * np.arange(len(r))
        pts = np.column_stack([r * np.cos(ang), r * np.sin(ang)])[np.isfinite(r)]
        for leg, radius in zip(sample.legs[sample.visible], sample.leg_radius[sample.visible]):
            d = np.linalg.norm(pts - leg, axis=1)
            assert np.min(np.abs(d - radius)) < 0.03 + 1e-6
        seen += int(sample.visible.sum())
    assert seen > 30 * 4                     # most people are in sight most of the time
