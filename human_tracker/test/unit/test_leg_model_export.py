"""ONNX export of both model families: onnxruntime reproduces scikit-learn, metadata and contract."""
import numpy as np
import pytest

from human_tracker.core import leg_model_training as lmt
from human_tracker.core.leg_classifier import LegClassifier
from human_tracker.core.leg_features import FEATURE_NAMES
from human_tracker.core.leg_model_export import export_onnx

pytest.importorskip("skl2onnx")


def toy_data(n=400, seed=0):
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(n, len(FEATURE_NAMES))).astype(np.float32)
    y = (x[:, 0] + 0.5 * x[:, 3] - x[:, 7] > 0.2).astype(int)
    return x, y


@pytest.mark.parametrize("config", [
    lmt.ClassifierConfig(n_estimators=15, max_leaf_nodes=7, min_samples_leaf=5),
    lmt.ClassifierConfig(family="forest", n_estimators=5, max_depth=4, min_samples_leaf=2),
])
def test_exported_model_reproduces_scikit_learn_and_carries_metadata(tmp_path, config):
    x, y = toy_data()
    model = lmt.fit_classifier(config, x, y)
    path = tmp_path / "model.onnx"
    path.write_bytes(export_onnx(model, x.shape[1], {"leg_probability_threshold": 0.6}).SerializeToString())
    classifier = LegClassifier(path)
    p_onnx = classifier.predict_proba(x)
    p_sklearn = model.predict_proba(x)[:, 1]
    assert np.max(np.abs(p_onnx - p_sklearn)) < 1e-5
    assert classifier.metadata["leg_probability_threshold"] == "0.6"
    assert classifier.metadata["feature_names"] == ",".join(FEATURE_NAMES)


def test_export_leaves_skl2onnx_as_it_was():
    from skl2onnx.common import tree_ensemble

    before = tree_ensemble.add_node
    x, y = toy_data(100)
    export_onnx(lmt.fit_classifier(lmt.ClassifierConfig(n_estimators=3), x, y), x.shape[1], {})
    assert tree_ensemble.add_node is before


def test_classifier_config_rejects_bad_values_naming_them():
    with pytest.raises(ValueError, match="family"):
        lmt.ClassifierConfig(family="svm").validate()
    with pytest.raises(ValueError, match="learning_rate"):
        lmt.ClassifierConfig(learning_rate=0.0).validate()
    with pytest.raises(ValueError, match="max_leaf_nodes"):
        lmt.ClassifierConfig(max_leaf_nodes=1).validate()
    assert "HistGradientBoostingClassifier" in lmt.ClassifierConfig().describe()
    assert "RandomForestClassifier" in lmt.FOREST.describe()
