"""Leg classifier loading (missing, corrupt, wrong contract) and the committed model on real data."""
import numpy as np
import pytest

from human_tracker.core.leg_bags import iter_labelled_scans, training_data_available
from human_tracker.core.leg_classifier import (FEATURE_NAMES_KEY, LegClassifier, LegModelError,
                                               default_model_path)
from human_tracker.core.leg_data_paths import leg_training_dir
from human_tracker.core.leg_dataset import build_dataset, is_held_out
from human_tracker.core.leg_features import FEATURE_NAMES
from human_tracker.core.leg_params import LegDetectorParams

#: Held-out per-cluster figures the committed model must beat at the default threshold (the model
#: card reports the measured values: 0.70 recall, 0.67 precision, 1.3 % false positives; the
#: previous model's 0.64 / 0.35 / 4.4 % would now fail).
MIN_RECALL = 0.65
MIN_PRECISION = 0.6
MAX_FALSE_POSITIVE_RATE = 0.02


def tiny_forest_onnx(path, n_features, feature_names=None):
    """Write a small random forest with ``n_features`` inputs as ONNX (the training script's way)."""
    from sklearn.ensemble import RandomForestClassifier
    from skl2onnx import to_onnx

    rng = np.random.default_rng(0)
    x = rng.normal(size=(60, n_features)).astype(np.float32)
    y = (x[:, 0] > 0).astype(int)
    forest = RandomForestClassifier(n_estimators=3, max_depth=3, random_state=0).fit(x, y)
    model = to_onnx(forest, x[:1], options={id(forest): {"zipmap": False}})
    if feature_names is not None:
        entry = model.metadata_props.add()
        entry.key, entry.value = FEATURE_NAMES_KEY, ",".join(feature_names)
    path.write_bytes(model.SerializeToString())
    return forest


def test_missing_model_raises_naming_the_file_and_the_contract(tmp_path):
    missing = tmp_path / "nope.onnx"
    with pytest.raises(LegModelError) as err:
        LegClassifier(missing)
    assert str(missing) in str(err.value)
    assert f"[N, {len(FEATURE_NAMES)}]" in str(err.value)


def test_corrupt_model_raises_naming_the_file(tmp_path):
    corrupt = tmp_path / "corrupt.onnx"
    corrupt.write_bytes(b"\x08\x07garbage, not a protobuf" * 10)
    with pytest.raises(LegModelError) as err:
        LegClassifier(corrupt)
    assert str(corrupt) in str(err.value) and "cannot be loaded" in str(err.value)


def test_model_with_wrong_input_width_is_refused(tmp_path):
    path = tmp_path / "five.onnx"
    tiny_forest_onnx(path, 5)
    with pytest.raises(LegModelError) as err:
        LegClassifier(path)
    assert "expects 5 features" in str(err.value)


def test_model_trained_on_other_feature_names_is_refused(tmp_path):
    path = tmp_path / "renamed.onnx"
    tiny_forest_onnx(path, len(FEATURE_NAMES), feature_names=[f"f{i}" for i in range(len(FEATURE_NAMES))])
    with pytest.raises(LegModelError, match="trained on features"):
        LegClassifier(path)


def test_valid_model_reproduces_sklearn_probabilities_and_handles_no_clusters(tmp_path):
    path = tmp_path / "ok.onnx"
    forest = tiny_forest_onnx(path, len(FEATURE_NAMES), feature_names=FEATURE_NAMES)
    clf = LegClassifier(path)
    x = np.random.default_rng(1).normal(size=(7, len(FEATURE_NAMES)))
    np.testing.assert_allclose(clf.predict_proba(x), forest.predict_proba(x.astype(np.float32))[:, 1],
                               atol=1e-5)
    assert clf.predict_proba(np.zeros((0, len(FEATURE_NAMES)))).shape == (0,)
    with pytest.raises(ValueError):
        clf.predict_proba(np.zeros((3, 4)))


def test_committed_model_obeys_the_contract_and_is_small():
    path = default_model_path()
    assert path.stat().st_size < 3e6
    clf = LegClassifier(path)
    assert clf.metadata[FEATURE_NAMES_KEY] == ",".join(FEATURE_NAMES)


@pytest.mark.skipif(not training_data_available(),
                    reason=f"real leg training bags absent from {leg_training_dir()}")
def test_committed_model_finds_legs_in_the_held_out_real_scans():
    held_out = (item for item in iter_labelled_scans()
                if is_held_out(item.index, item.sequence_length, 0.2))
    ds = build_dataset(held_out, test_fraction=0.2)
    assert ds.held_out.all() and ds.labels.sum() > 100
    p = LegClassifier(default_model_path()).predict_proba(ds.features)
    predicted = p >= LegDetectorParams().leg_probability_threshold
    legs = ds.labels == 1
    recall = np.mean(predicted[legs])
    precision = np.sum(predicted & legs) / max(np.sum(predicted), 1)
    false_positive_rate = np.mean(predicted[~legs])
    assert recall >= MIN_RECALL
    assert precision >= MIN_PRECISION
    assert false_positive_rate <= MAX_FALSE_POSITIVE_RATE
