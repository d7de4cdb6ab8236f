"""Leave-one-recording-out probabilities, domain weights and the committed thresholds."""
from pathlib import Path

import numpy as np
import pytest
import yaml

from human_tracker.core import leg_model_training as lmt
from human_tracker.core.leg_classifier import LegClassifier, default_model_path

YAML = Path(__file__).resolve().parents[3] / "config" / "leg_detector.yaml"


class Memorise:
    """A 'model' that predicts the fraction of legs among the rows it was fitted on whose first
    feature equals the query's, i.e. it knows only the recordings it saw."""

    def fit(self, x, y):
        self.table = {float(v): float(np.mean(y[x[:, 0] == v])) for v in np.unique(x[:, 0])}
        return self

    def predict_proba(self, x):
        p = np.array([self.table.get(float(v), -1.0) for v in x[:, 0]])
        return np.column_stack((1 - p, p))


def test_out_of_fold_rows_are_predicted_by_a_model_that_never_saw_their_recording():
    groups = np.array(["a", "a", "b", "b", "c"])
    x = np.array([[0.0], [0.0], [1.0], [1.0], [0.0]])   # recordings a and c look alike
    y = np.array([1, 1, 0, 0, -1])                      # c's row is unusable: never fitted on
    p = lmt.out_of_fold_probabilities(x, y, groups, lambda xf, yf: Memorise().fit(xf, yf))
    assert p[0] == p[1] == -1.0      # a's rows: only b was usable, which has no feature 0
    assert p[2] == p[3] == -1.0      # b's rows: a has no feature 1
    assert p[4] == 1.0               # c's row: learnt from a


def test_domain_weights_give_each_simulated_class_the_requested_share():
    y_real = np.array([1, 1, 0, 0, 0, 0])
    y_sim = np.array([1] * 10 + [0] * 40)
    w = lmt.domain_weights(y_real, y_sim, 0.25)
    w_sim = w[y_real.size:]
    assert w[:y_real.size].tolist() == [1.0] * 6
    assert w_sim[y_sim == 1].sum() == pytest.approx(0.25 * 2)
    assert w_sim[y_sim == 0].sum() == pytest.approx(0.25 * 4)


def test_summary_spread():
    s = lmt.summary_spread({"a": 0.5, "b": 0.7, "c": float("nan")})
    assert s["n"] == 2 and s["mean"] == pytest.approx(0.6) and s["min"] == 0.5 and s["max"] == 0.7
    assert s["std"] == pytest.approx(np.std([0.5, 0.7], ddof=1))


def test_config_carries_the_thresholds_the_committed_model_was_selected_with():
    meta = LegClassifier(default_model_path()).metadata
    config = yaml.safe_load(YAML.read_text())
    assert float(meta["leg_probability_threshold"]) == pytest.approx(config["leg_probability_threshold"])
    assert float(meta["lone_leg_probability_threshold"]) == \
        pytest.approx(config["lone_leg_probability_threshold"])
    assert (meta["publish_lone_legs"] == "True") == config["publish_lone_legs"]
    assert float(meta["lone_leg_track_memory"]) == pytest.approx(config["lone_leg_track_memory"])
