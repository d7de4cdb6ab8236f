"""Per-cluster classification metrics: confusion counts at a threshold, PR curve, recall at a
false-positive-rate budget, and the threshold that meets such a budget (ROS-free)."""
from __future__ import annotations

from typing import Dict, Tuple

import numpy as np


def binary_metrics(labels: np.ndarray, probabilities: np.ndarray, threshold: float) -> Dict[str, float]:
    """Precision, recall, F1, false-positive rate and the confusion counts of ``p >= threshold``.

    Parameters
    ----------
    labels : array_like of int, shape (n,)
        1 = leg, 0 = not a leg.
    probabilities : array_like, shape (n,)
        Leg probability per cluster.
    threshold : float
    """
    y = np.asarray(labels)
    predicted = np.asarray(probabilities) >= threshold
    tp = int(np.sum(predicted & (y == 1)))
    fp = int(np.sum(predicted & (y == 0)))
    fn = int(np.sum(~predicted & (y == 1)))
    tn = int(np.sum(~predicted & (y == 0)))
    precision = tp / max(tp + fp, 1)
    recall = tp / max(tp + fn, 1)
    f1 = 2 * precision * recall / max(precision + recall, 1e-12)
    return dict(threshold=float(threshold), tp=tp, fp=fp, fn=fn, tn=tn, precision=precision,
                recall=recall, f1=f1, fpr=fp / max(fp + tn, 1))


def threshold_for_fpr(labels: np.ndarray, probabilities: np.ndarray, max_fpr: float) -> float:
    """Smallest threshold among the scores whose false-positive rate is at most ``max_fpr``.

    A threshold just above a negative's score rejects it, so the answer is the next score up
    from the ``floor(max_fpr * n_negatives)``-th highest negative; 1.0 + tiny when no budget is left.
    """
    y = np.asarray(labels)
    negatives = np.sort(np.asarray(probabilities, dtype=float)[y == 0])[::-1]
    allowed = int(np.floor(max_fpr * negatives.size + 1e-9))
    if negatives.size == 0:
        return 0.0
    if allowed >= negatives.size:
        return 0.0
    # Reject the (allowed + 1)-th highest negative and everything below it.
    return float(np.nextafter(negatives[allowed], np.inf))


def recall_at_fpr(labels: np.ndarray, probabilities: np.ndarray, max_fpr: float) -> Tuple[float, float]:
    """(recall, threshold) at the threshold :func:`threshold_for_fpr` picks on these same clusters."""
    threshold = threshold_for_fpr(labels, probabilities, max_fpr)
    return binary_metrics(labels, probabilities, threshold)["recall"], threshold


def pr_curve(labels: np.ndarray, probabilities: np.ndarray) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(precision, recall, threshold) at every distinct score, highest threshold first."""
    y = np.asarray(labels)
    p = np.asarray(probabilities, dtype=float)
    order = np.argsort(-p, kind="stable")
    y, p = y[order], p[order]
    tp = np.cumsum(y == 1)
    fp = np.cumsum(y == 0)
    last = np.r_[np.flatnonzero(np.diff(p) != 0), p.size - 1] if p.size else np.zeros(0, int)
    tp, fp = tp[last], fp[last]
    precision = tp / np.maximum(tp + fp, 1)
    recall = tp / max(int(np.sum(y == 1)), 1)
    return precision, recall, p[last]
