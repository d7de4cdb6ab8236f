"""Per-cluster metrics, PR curve and the FPR-budget threshold."""
import numpy as np
import pytest

from human_tracker.core.cluster_metrics import (binary_metrics, pr_curve, recall_at_fpr,
                                                threshold_for_fpr)


def test_confusion_counts_and_rates():
    y = np.array([1, 1, 1, 0, 0, 0, 0])
    p = np.array([0.9, 0.6, 0.2, 0.8, 0.1, 0.1, 0.3])
    m = binary_metrics(y, p, 0.5)
    assert (m["tp"], m["fp"], m["fn"], m["tn"]) == (2, 1, 1, 3)
    assert m["precision"] == pytest.approx(2 / 3)
    assert m["recall"] == pytest.approx(2 / 3)
    assert m["fpr"] == pytest.approx(0.25)


def test_threshold_for_fpr_keeps_the_budget_and_is_the_smallest_such():
    rng = np.random.default_rng(0)
    y = np.r_[np.ones(200, int), np.zeros(1000, int)]
    p = np.r_[rng.uniform(0.3, 1.0, 200), rng.uniform(0.0, 0.9, 1000)]
    t = threshold_for_fpr(y, p, 0.02)
    assert binary_metrics(y, p, t)["fpr"] <= 0.02
    below = np.nextafter(np.sort(p[y == 0])[::-1][20], -np.inf)
    assert binary_metrics(y, p, below)["fpr"] > 0.02
    recall, t2 = recall_at_fpr(y, p, 0.02)
    assert t2 == t and recall == binary_metrics(y, p, t)["recall"]


def test_pr_curve_ends_at_full_recall():
    y = np.array([1, 0, 1, 0])
    p = np.array([0.9, 0.8, 0.4, 0.1])
    precision, recall, thresholds = pr_curve(y, p)
    np.testing.assert_allclose(thresholds, [0.9, 0.8, 0.4, 0.1])
    np.testing.assert_allclose(recall, [0.5, 0.5, 1.0, 1.0])
    np.testing.assert_allclose(precision, [1.0, 0.5, 2 / 3, 0.5])
