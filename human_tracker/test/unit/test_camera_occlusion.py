"""Tracks hidden behind other tracked people from the camera's point of view."""
import numpy as np

from human_tracker.core.camera_occlusion import occluded
from human_tracker.core.tracker import CameraView, Tracker
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch


def test_person_straight_behind_another_is_occluded_and_the_front_one_is_not():
    people = np.array([[2.0, 0.0], [3.0, 0.05]])
    hidden = occluded((0.0, 0.0), people, people, radius=0.25)
    assert hidden.tolist() == [False, True]


def test_person_beside_the_sight_line_or_in_front_is_not_occluded():
    assert not occluded((0.0, 0.0), [[3.0, 0.0]], [[2.0, 0.6]], 0.25).any()   # off the sight line
    assert not occluded((0.0, 0.0), [[2.0, 0.0]], [[3.0, 0.0]], 0.25).any()   # behind the target
    assert not occluded((0.0, 0.0), [[3.0, 0.0]], [[2.9, 0.0]], 0.25).any()   # within a body of it
    assert not occluded((0.0, 0.0), [[3.0, 0.0]], [[2.0, 0.0]], 0.0).any()    # radius 0: off
    assert occluded((1.0, 1.0), [[1.0, 4.0]], [[1.1, 2.5]], 0.25).all()       # camera elsewhere


def _batch(stamp, source, *xy, conf=0.9):
    return DetectionBatch(stamp, "map", source,
                          [Detection(np.array([x, y, 0.0]), np.eye(2) * 0.01, conf, source)
                           for x, y in xy])


def test_lidar_track_hidden_behind_a_camera_seen_person_is_not_rejected():
    view = CameraView((0.0, 0.0), 0.0, np.radians(40.0), 0.3, 5.0)
    results = {}
    for radius in (0.0, 0.25):
        params = TrackerParams(confirm_hits=1, camera_miss_limit=3, reorder_window=0.0,
                               camera_occlusion_radius=radius)
        tr = Tracker(params)
        for k in range(8):
            t = 0.1 * k
            tr.submit(_batch(t, SOURCE_LIDAR, (2.0, 0.0), (3.0, 0.05)))
            tr.submit(_batch(t + 0.05, SOURCE_CAMERA, (2.0, 0.0)), view)   # sees only the front one
        results[radius] = sorted(round(float(s.position[0]), 1) for s in tr.confirmed())
    assert results[0.0] == [2.0]               # without the occlusion test: rejected as furniture
    assert results[0.25] == [2.0, 3.0]
