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


@dataclass(frozen=True)
class SimRecipe:
    """The simulated training scans of the shipped model (``train_leg_classifier``'s defaults; the
    leave-one-recording-out refits of ``evaluate_legs_real`` use the same).

    Attributes
    ----------
    worlds : tuple of str
        social_sim worlds: a cluttered office, a crowded hall and a corridor with people walking
        towards the robot (``head_on_corridor``; without a corridor the LD19 detector found the
        standing person of ``corridor_standing_person`` -- a world never trained on -- in 73 % of
        the scans instead of 87 %). None of them is a scenario ``evaluate_sim`` scores except
        ``crowd_hall``.
    seeds, test_seeds : tuple of int
        Training seeds and the held-out simulated seeds.
    duration : float
        s per recording.
    stride : int
        One scan in ``stride``.
    lidars : tuple of str
        Simulated LiDAR layouts (keys of ``training_data.SIM_LIDARS``). Only the LD19: simulated
        scans of the real data's own 768-beam layout compete with the real scans (sim != real: no
        furniture clutter like the real rooms', ideal circles) and cost real recall, while the
        LD19's beam density does not occur in the real data, so its simulated clusters teach only
        the LD19 (issue 10: leave-one-recording-out real recall at 2 % FPR 0.56-0.60 with both
        layouts, 0.605 with LD19 only; held-out sim LD19 F1 0.943 -> 0.963).
    weight : float
        Total weight of the simulated clusters per class relative to the real ones. 1.0 (each domain
        weighs the same): the out-of-fold real recall at 2 % FPR is 0.590 against 0.605 at 0.25,
        but at 0.25 the LD19 detector misses a standing person in a corridor (a world not trained
        on) in 29 % of the scans instead of 22 % (test_leg_detector_sim).
    """

    worlds: tuple = ("leg_training_clutter.yaml", "crowd_hall.yaml", "head_on_corridor.yaml")
    seeds: tuple = (1, 2, 3)
    test_seeds: tuple = (101, 102)
    duration: float = 20.0
    stride: int = 3
    lidars: tuple = ("ld19",)
    weight: float = 1.0
