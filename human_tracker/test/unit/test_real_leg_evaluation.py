"""Real-data evaluation core on synthetic scans (and on the real recordings when present)."""
import numpy as np
import pytest

from human_tracker.core import real_leg_evaluation as rle
from human_tracker.core.leg_bags import LabelledScan, iter_labelled_scans, training_data_available
from human_tracker.core.leg_data_paths import leg_training_dir
from human_tracker.core.leg_dataset import is_held_out
from human_tracker.core.leg_detector import LegDetector
from human_tracker.core.leg_features import FEATURE_NAMES
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.synthetic_scan import render_synthetic_scan

WIDTH = FEATURE_NAMES.index("projected_width")


class ByWidth:
    """Leg probability 0.9 for clusters 8-20 cm wide, else 0.1."""

    def predict_proba(self, features):
        w = features[:, WIDTH]
        return np.where((w > 0.08) & (w < 0.2), 0.9, 0.1)


def labelled(circles, segments, legs, sequence, index=0, n=1):
    scan = render_synthetic_scan(circles, segments)
    return LabelledScan(scan, None if legs is None else np.array(legs, float).reshape(-1, 2),
                        sequence, index, n)


@pytest.fixture
def detector():
    return LegDetector(LegDetectorParams(leg_probability_threshold=0.5,
                                         lone_leg_probability_threshold=0.5), ByWidth())


def test_person_found_on_a_positive_scan_and_false_people_counted_on_an_empty_room(detector):
    wall = [(5.0, -4.0, 5.0, 4.0)]
    legs = [(2.0, 0.15, 0.06), (2.0, -0.15, 0.06)]
    pos = labelled(legs, wall, None, "pos", 0, 1)
    clusters = detector.cluster(pos.scan)
    # Labels are the leg clusters' centroids, as in the data set.
    leg_rows = [k for k in range(clusters.n_clusters) if clusters.centroids()[k][0] < 3.0]
    pos = LabelledScan(pos.scan, clusters.centroids()[leg_rows], "pos", 0, 1)
    post = labelled([(2.0, 1.0, 0.06)], wall, None, "neg", 0, 1)   # a leg-sized post, no person
    scans = rle.prepare_scans([pos, post], detector, test_fraction=0.2)
    assert [s.labels.tolist().count(1) for s in scans] == [2, 0]
    assert (scans[1].labels == 0).all() and scans[1].is_negative
    probs = rle.scan_probabilities(scans, detector)
    score = rle.person_scores(scans, probs, detector)
    assert (score.found, score.labelled, score.positive_scans, score.detections) == (1, 1, 1, 1)
    assert (score.negative_scans, score.false_people) == (1, 1)
    rows = rle.cluster_table(scans, probs, [0.5])
    assert rows[0]["tp"] == 2 and rows[0]["fp"] == 1
    # A stricter lone-leg threshold removes the lone post but keeps the paired person.
    strict = LegDetectorParams(leg_probability_threshold=0.5, lone_leg_probability_threshold=0.95)
    score = rle.person_scores(scans, probs, detector, strict)
    assert (score.found, score.false_people) == (1, 0)


def test_held_out_selection_follows_the_block_split(detector):
    items = [labelled([(2.0, 0.0, 0.06)], [], [], "r", i, 10) for i in range(10)]
    scans = rle.prepare_scans(items, detector, test_fraction=0.2)
    assert rle.select(scans, held_out=True) == [8, 9]
    assert rle.select(scans, held_out=False) == list(range(8))
    assert rle.recordings(scans) == ["r"]


@pytest.mark.skipif(not training_data_available(),
                    reason=f"real leg training bags absent from {leg_training_dir()}")
def test_committed_detector_on_the_held_out_real_blocks():
    """Held-out person-level figures of the committed model at the configured thresholds: lower
    bounds a little under what it measured (README), so a regression fails."""
    from human_tracker.core.leg_classifier import LegClassifier, default_model_path

    detector = LegDetector(LegDetectorParams(), LegClassifier(default_model_path()))
    items = (it for it in iter_labelled_scans() if is_held_out(it.index, it.sequence_length, 0.2))
    scans = rle.prepare_scans(items, detector)
    score = rle.person_scores(scans, rle.scan_probabilities(scans, detector), detector)
    assert score.labelled > 150 and score.negative_scans > 200
    assert score.recall >= 0.70
    assert score.detections_per_scan <= 2.0
    assert score.false_people_per_scan <= 0.5
