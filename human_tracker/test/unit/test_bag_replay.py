"""Bag replay without a master and the offline evaluation end to end on a generated bag.

The bag is written here: a robot driving in odom (dynamic /tf), static laser and camera frames
(/tf_static), map -> odom offset, two people walking and a chair the LiDAR mistakes for legs, seen by
recorded human_tracker/Detections (message classes generated from the package's .msg files, so no
devel space is needed) and ground truth human_tracker/People in map.
"""
import importlib.machinery
import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

rosbag = pytest.importorskip("rosbag", reason="Debian's python3-rosbag is not installed")
genpy = pytest.importorskip("genpy")
genmsg = pytest.importorskip("genmsg")
from geometry_msgs.msg import TransformStamped  # noqa: E402
from sensor_msgs.msg import LaserScan  # noqa: E402
from tf2_msgs.msg import TFMessage  # noqa: E402

from human_tracker.core.bag_replay import (BagFormatError, BagReplay, DetectionsEvent,  # noqa: E402
                                           GroundTruthEvent, ground_truth_from_msg)
from human_tracker.core.transform_buffer import TransformBuffer  # noqa: E402
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR  # noqa: E402

PKG = Path(__file__).resolve().parents[2]
OPTICAL_Q = (-0.5, 0.5, -0.5, 0.5)        # camera_link (x fwd, z up) -> optical (z fwd, y down)
DURATION = 8.0


def msg_class(msg_type):
    """Message class generated from the .msg definitions (human_tracker's + the system's)."""
    search = {"human_tracker": [str(PKG / "msg")]}
    for dep in ("std_msgs", "geometry_msgs"):
        search[dep] = [f"/usr/share/{dep}/msg"]
    ctx = genmsg.MsgContext.create_default()
    spec = genmsg.msg_loader.load_msg_by_type(ctx, msg_type, search)
    genmsg.msg_loader.load_depends(ctx, spec, search)
    return genpy.dynamic.generate_dynamic(msg_type, genmsg.compute_full_text(ctx, spec))


def yaw_q(yaw):
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def tf_msg(parent, child, stamp, xyz, q):
    m = TransformStamped()
    m.header.stamp = genpy.Time.from_sec(stamp)
    m.header.frame_id, m.child_frame_id = parent, child
    m.transform.translation.x, m.transform.translation.y, m.transform.translation.z = xyz
    m.transform.rotation.x, m.transform.rotation.y, m.transform.rotation.z, m.transform.rotation.w = q
    return m


def people_at(t):
    """True positions in map: A walks +y, B walks -y (ids 1, 2); the chair stands still."""
    return {1: np.array([3.5, -1.2 + 0.3 * t]), 2: np.array([4.5, 1.2 - 0.25 * t])}


CHAIR_MAP = np.array([3.0, 0.9])
LEG_RADIUS = 0.06      # m
N_BEAMS = 768          # like the real leg_tracker training scans: +-135 deg


def leg_scan(legs_laser, rng):
    """Ranges of a 768-beam scan (m) seeing circular legs at ``legs_laser`` (K, 2) and a far wall."""
    angles = np.linspace(-0.75 * math.pi, 0.75 * math.pi, N_BEAMS)
    d = np.column_stack([np.cos(angles), np.sin(angles)])
    ranges = np.full(N_BEAMS, 9.0)                         # a wall 9 m away all around
    for c in legs_laser:
        b = d @ c
        disc = b * b - (c @ c - LEG_RADIUS ** 2)
        hit = (disc >= 0) & (b > 0)
        r = b - np.sqrt(np.where(hit, disc, 0.0))
        ranges = np.where(hit & (r < ranges), r, ranges)
    return angles, ranges + rng.normal(0.0, 0.005, N_BEAMS)


def legs_of(center, heading, t):
    """Two legs 0.2 m apart across the walking direction, swinging +-0.1 m along it."""
    across = np.array([-math.sin(heading), math.cos(heading)])
    along = np.array([math.cos(heading), math.sin(heading)])
    swing = 0.1 * math.sin(2 * math.pi * 0.9 * t)
    return [center + 0.1 * across + swing * along, center - 0.1 * across - swing * along]


def write_scenario_bag(path, camera=True, scan=False, rng_seed=0):
    rng = np.random.default_rng(rng_seed)
    classes = msg_class("human_tracker/People")
    classes.update(msg_class("human_tracker/Detections"))
    People, Person = classes["human_tracker/People"], classes["human_tracker/Person"]
    Detections, Detection = classes["human_tracker/Detections"], classes["human_tracker/Detection"]
    statics = [("map", "odom", (0.5, -0.3, 0.0), yaw_q(0.1)),
               ("base_link", "laser", (0.2, 0.0, 0.3), yaw_q(0.0)),
               ("base_link", "camera_color_optical_frame", (0.1, 0.0, 1.0), OPTICAL_Q)]
    frames = TransformBuffer()
    for parent, child, xyz, q in statics:
        frames.set_transform(parent, child, 0.0, xyz, q, static=True)

    def robot(t):
        return (0.15 * t, 0.0, 0.0), yaw_q(0.03 * t)

    def detections(stamp, frame, source, points_map, std):
        T = frames.lookup(frame, "map", stamp)
        msg = Detections()
        msg.header.stamp, msg.header.frame_id = genpy.Time.from_sec(stamp), frame
        for p in points_map:
            local = T.apply(np.array([p[0], p[1], 0.0]) + np.r_[rng.normal(0, std, 2), 0.0])
            d = Detection()
            d.position.x, d.position.y, d.position.z = local
            d.covariance = [std ** 2, 0.0, 0.0, std ** 2]
            d.confidence, d.source = 0.8, source
            msg.detections.append(d)
        return msg

    t0 = 100.0
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/tf_static", TFMessage([tf_msg(p, c, t0, xyz, q) for p, c, xyz, q in statics]),
                  genpy.Time.from_sec(t0))
        for k in range(int(DURATION * 20) + 1):
            t = 0.05 * k
            xyz, q = robot(t)
            frames.set_transform("odom", "base_link", t0 + t, xyz, q)
            bag.write("/tf", TFMessage([tf_msg("odom", "base_link", t0 + t, xyz, q)]),
                      genpy.Time.from_sec(t0 + t))
        for k in range(int(DURATION * 10)):
            t = 0.1 * k + 0.01
            truth = people_at(t)
            bag.write("/legs", detections(t0 + t, "laser", SOURCE_LIDAR,
                                          list(truth.values()) + [CHAIR_MAP], 0.03),
                      genpy.Time.from_sec(t0 + t + 0.02))
            if scan:
                T = frames.lookup("laser", "map", t0 + t)
                legs = legs_of(truth[1], math.pi / 2, t) + legs_of(truth[2], -math.pi / 2, t)
                legs_laser = np.array([T.apply([p[0], p[1], 0.0])[:2] for p in legs])
                angles, ranges = leg_scan(legs_laser, rng)
                msg = LaserScan()
                msg.header.stamp, msg.header.frame_id = genpy.Time.from_sec(t0 + t), "laser"
                msg.angle_min, msg.angle_max = float(angles[0]), float(angles[-1])
                msg.angle_increment = float(angles[1] - angles[0])
                msg.range_min, msg.range_max = 0.05, 11.0
                msg.ranges = ranges.tolist()
                bag.write("/scan", msg, genpy.Time.from_sec(t0 + t + 0.005))
            if camera and k % 2 == 0:
                tc = t + 0.03
                # Recorded after the next scan (latency), still stamped at capture time.
                bag.write("/camera_people", detections(t0 + tc, "camera_color_optical_frame",
                                                       SOURCE_CAMERA, list(people_at(tc).values()),
                                                       0.08),
                          genpy.Time.from_sec(t0 + tc + 0.12))
            tg = t + 0.04
            gt = People()
            gt.header.stamp, gt.header.frame_id = genpy.Time.from_sec(t0 + tg), "map"
            for pid, p in people_at(tg).items():
                person = Person()
                person.id = pid
                person.position.x, person.position.y = p
                gt.people.append(person)
            bag.write("/sim/people", gt, genpy.Time.from_sec(t0 + tg))
    return path


@pytest.fixture(scope="module")
def scenario_bag(tmp_path_factory):
    return write_scenario_bag(tmp_path_factory.mktemp("bags") / "scenario.bag")


@pytest.fixture(scope="module")
def scan_bag(tmp_path_factory):
    return write_scenario_bag(tmp_path_factory.mktemp("bags") / "scan.bag", scan=True)


def load_evaluate_bag():
    path = PKG / "scripts" / "evaluate_bag"
    loader = importlib.machinery.SourceFileLoader("evaluate_bag", str(path))
    spec = importlib.util.spec_from_loader("evaluate_bag", loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules["evaluate_bag"] = module          # dataclasses resolve annotations through it
    loader.exec_module(module)
    return module


def test_replay_reads_tf_and_orders_events_by_stamp(scenario_bag):
    with BagReplay(scenario_bag, detection_topics={"/legs": SOURCE_LIDAR,
                                                   "/camera_people": SOURCE_CAMERA},
                   ground_truth_topic="/sim/people") as bag:
        events = bag.events()
        T = bag.transforms.lookup("odom", "laser", 102.0)
        # base_link at (0.3, 0, 0) with yaw 0.06 at t = 2 s; laser 0.2 m ahead of it.
        np.testing.assert_allclose(T.translation, [0.3 + 0.2 * math.cos(0.06),
                                                   0.2 * math.sin(0.06), 0.3], atol=1e-9)
    stamps = [e.stamp for e in events]
    assert stamps == sorted(stamps)
    kinds = {type(e) for e in events}
    assert kinds == {DetectionsEvent, GroundTruthEvent}
    cams = [e for e in events if isinstance(e, DetectionsEvent) and e.topic == "/camera_people"]
    assert cams and all(e.batch.source == SOURCE_CAMERA for e in cams)
    assert cams[0].batch.frame_id == "camera_color_optical_frame"
    gt = next(e for e in events if isinstance(e, GroundTruthEvent))
    assert gt.ids == (1, 2) and gt.frame_id == "map" and gt.positions.shape == (2, 2)


def test_missing_topic_and_missing_bag_fail_with_reason(scenario_bag, tmp_path):
    with pytest.raises(BagFormatError, match="no topic /scan"):
        BagReplay(scenario_bag, scan_topics=["/scan"])
    with pytest.raises(BagFormatError, match="does not exist"):
        BagReplay(tmp_path / "nope.bag")
    corrupt = tmp_path / "corrupt.bag"
    corrupt.write_bytes(b"not a bag at all")
    with pytest.raises(BagFormatError, match="cannot be read"):
        BagReplay(corrupt)


def test_nan_transform_in_bag_is_skipped_and_counted(tmp_path):
    path = tmp_path / "nan_tf.bag"
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/tf", TFMessage([tf_msg("odom", "base_link", 1.0, (0.0, 0.0, 0.0), yaw_q(0.0))]),
                  genpy.Time.from_sec(1.0))
        bag.write("/tf", TFMessage([tf_msg("odom", "base_link", 2.0, (math.nan, 0.0, 0.0),
                                           yaw_q(0.0))]), genpy.Time.from_sec(2.0))
    with BagReplay(path) as replay:
        assert replay.tf_problems == 1
        np.testing.assert_allclose(replay.transforms.lookup("odom", "base_link", 1.0).translation,
                                   [0.0, 0.0, 0.0])


def test_ground_truth_accepts_pose_position_with_id_and_refuses_id_less_lists():
    class P:
        def __init__(self, i, x, y):
            self.id = i
            self.pose = type("Pose", (), {"position": type("Pt", (), {"x": x, "y": y})()})()

    class Msg:
        people = [P(4, 1.0, 2.0), P(9, 3.0, 4.0)]

    ids, xy = ground_truth_from_msg(Msg())
    assert ids == (4, 9)
    np.testing.assert_allclose(xy, [[1.0, 2.0], [3.0, 4.0]])

    class PoseArrayLike:
        poses = []

    with pytest.raises(BagFormatError, match="no list field"):
        ground_truth_from_msg(PoseArrayLike())


def test_fused_tracking_scores_well_and_camera_removes_the_lidar_false_positive(scenario_bag):
    result = load_evaluate_bag().evaluate(scenario_bag, "/sim/people", legs_topic="/legs",
                                          camera_topic="/camera_people", progress=False)
    fused, lidar = result.summaries["fused"], result.summaries["lidar_only"]
    assert set(result.summaries) == {"fused", "lidar_only", "camera_only"}
    assert result.dropped["tf"] == 0
    assert fused.id_switches == 0
    assert fused.recall > 0.9 and fused.precision > 0.9 and fused.mota > 0.8
    assert fused.rmse < 0.15
    # The chair stays a confirmed track without the camera...
    assert lidar.precision < 0.75
    # ...and the fused tracker rejects it, once, after the camera has looked at it a few times.
    assert result.tracker_stats["fused"].get("rejected_camera_false_positive") == 1
    assert fused.num_false_positives < lidar.num_false_positives / 3


def test_evaluate_bag_main_prints_table_and_writes_png(scenario_bag, tmp_path, capsys):
    png = tmp_path / "tracks.png"
    rc = load_evaluate_bag().main([str(scenario_bag), "--gt-topic", "/sim/people", "--legs-topic",
                                   "/legs", "--camera-topic", "/camera_people", "--plot", str(png),
                                   "--quiet"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "| fused |" in out and "| lidar_only |" in out and "mota" in out
    assert png.stat().st_size > 10_000 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_evaluate_bag_reports_missing_topic_and_exits_nonzero(scenario_bag, capsys):
    rc = load_evaluate_bag().main([str(scenario_bag), "--gt-topic", "/nope", "--legs-topic",
                                   "/legs", "--quiet"])
    assert rc == 2 and "no topic /nope" in capsys.readouterr().err


def test_scans_go_through_the_leg_detector_core_and_people_are_tracked(scan_bag):
    pytest.importorskip("human_tracker.core.leg_detector", reason="leg detector core not present")
    from human_tracker.core.leg_classifier import default_model_path
    if not default_model_path().is_file():
        pytest.skip(f"no trained leg classifier at {default_model_path()}")
    result = load_evaluate_bag().evaluate(scan_bag, "/sim/people", scan_topic="/scan",
                                          camera_topic="/camera_people", progress=False)
    fused = result.summaries["fused"]
    assert result.dropped["tf"] == 0
    assert fused.recall > 0.8 and fused.precision > 0.8, fused
    assert fused.id_switches == 0


def test_detections_coverage_partial_makes_the_batch_incomplete_and_old_messages_are_full():
    # issue 12 D1: Detections.coverage (COVERAGE_PARTIAL = 1) -> DetectionBatch.complete False;
    # a message recorded before the field existed (no attribute) counts as full coverage.
    from human_tracker.core.bag_replay import detections_from_msg

    classes = msg_class("human_tracker/Detections")
    Detections = classes["human_tracker/Detections"]
    assert Detections.COVERAGE_FULL == 0 and Detections.COVERAGE_PARTIAL == 1
    msg = Detections()
    msg.header.frame_id = "camera_color_optical_frame"
    assert detections_from_msg(msg, SOURCE_CAMERA).complete
    msg.coverage = Detections.COVERAGE_PARTIAL
    assert not detections_from_msg(msg, SOURCE_CAMERA).complete

    class OldDetections:                       # the message as recorded before issue 12
        header, detections = msg.header, []

    assert detections_from_msg(OldDetections(), SOURCE_CAMERA).complete
