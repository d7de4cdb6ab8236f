"""Fitting the leg classifier and cross-validating it over recordings (ROS-free; needs scikit-learn,
imported when a forest is fitted).

One recipe serves ``scripts/train_leg_classifier`` (the shipped model) and
``scripts/evaluate_legs_real`` (leave-one-recording-out refits), so both measure the same model:
a class-balanced random forest on real clusters plus, optionally, simulated ones whose total weight
per class is ``sim_weight`` times the real clusters' of that class.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, Iterable, Optional

import numpy as np


@dataclass(frozen=True)
class ForestConfig:
    """Random-forest hyper-parameters (scikit-learn names)."""

    n_estimators: int = 40
    max_depth: int = 20
    min_samples_leaf: int = 5
    seed: int = 0


def domain_weights(y_real: np.ndarray, y_sim: np.ndarray, sim_weight: float) -> np.ndarray:
    """Sample weights of ``concatenate(real, sim)``: real clusters weigh 1; per class, the simulated
    clusters together weigh ``sim_weight`` times the real ones, so the plentiful simulated legs do
    not drown the real ones (``sim_weight`` 0 gives them no weight)."""
    w_real = np.ones(y_real.size)
    w_sim = np.zeros(y_sim.size)
    for label in (0, 1):
        n_real, n_sim = np.sum(y_real == label), np.sum(y_sim == label)
        if n_sim:
            w_sim[y_sim == label] = sim_weight * max(n_real, 1) / n_sim
    return np.concatenate((w_real, w_sim))


def fit_forest(config: ForestConfig, x_real: np.ndarray, y_real: np.ndarray,
               x_sim: Optional[np.ndarray] = None, y_sim: Optional[np.ndarray] = None,
               sim_weight: float = 0.0):
    """Fitted ``RandomForestClassifier`` (class_weight balanced, one thread) on real (+ sim) clusters."""
    from sklearn.ensemble import RandomForestClassifier  # noqa: PLC0415 - training only

    x, y = np.asarray(x_real, dtype=np.float32), np.asarray(y_real)
    weights = np.ones(y.size)
    if x_sim is not None and y_sim is not None and len(y_sim) and sim_weight > 0:
        weights = domain_weights(y, np.asarray(y_sim), sim_weight)
        x = np.vstack((x, np.asarray(x_sim, dtype=np.float32)))
        y = np.concatenate((y, y_sim))
    forest = RandomForestClassifier(n_estimators=config.n_estimators, max_depth=config.max_depth,
                                    min_samples_leaf=config.min_samples_leaf,
                                    class_weight="balanced", n_jobs=1, random_state=config.seed)
    return forest.fit(x, y, sample_weight=weights)


def out_of_fold_probabilities(features: np.ndarray, labels: np.ndarray, groups: np.ndarray,
                              fit: Callable[[np.ndarray, np.ndarray], object],
                              progress: Optional[Callable[[Iterable], Iterable]] = None
                              ) -> np.ndarray:
    """Leg probability of every row from a model that never saw its group (recording).

    Parameters
    ----------
    features : np.ndarray, shape (n, F)
    labels : np.ndarray, shape (n,)
        1 / 0; rows with another value (e.g. -1, unusable) are predicted but never fitted on.
    groups : np.ndarray, shape (n,)
        Recording of each row; one fold per distinct value.
    fit : callable
        ``fit(x, y) -> model`` with ``model.predict_proba(x)[:, 1]``.
    progress : callable, optional
        Wraps the iterator over groups (e.g. tqdm).
    """
    out = np.full(labels.size, np.nan)
    usable = (labels == 0) | (labels == 1)
    names = sorted(set(groups.tolist()))
    for name in (names if progress is None else progress(names)):
        test = groups == name
        train = usable & ~test
        if not np.any(test):
            continue
        model = fit(features[train], labels[train])
        out[test] = model.predict_proba(np.asarray(features[test], dtype=np.float32))[:, 1]
    return out


class ForestProbabilities:
    """Adapter: a fitted scikit-learn classifier as the detector's ``predict_proba(x) -> (K,)``."""

    def __init__(self, model) -> None:
        self.model = model

    def predict_proba(self, features: np.ndarray) -> np.ndarray:
        x = np.asarray(features, dtype=np.float32)
        if x.shape[0] == 0:
            return np.zeros(0)
        return self.model.predict_proba(x)[:, 1]


def summary_spread(values: Dict[str, float]) -> Dict[str, float]:
    """N, mean, standard deviation, min and max of per-recording values (NaNs dropped)."""
    v = np.array([x for x in values.values() if np.isfinite(x)], dtype=float)
    if v.size == 0:
        return dict(n=0, mean=np.nan, std=np.nan, min=np.nan, max=np.nan)
    return dict(n=int(v.size), mean=float(v.mean()), std=float(v.std(ddof=1)) if v.size > 1 else 0.0,
                min=float(v.min()), max=float(v.max()))
