"""Fitting the leg classifier and cross-validating it over recordings (ROS-free; needs scikit-learn,
imported when a model is fitted).

One recipe serves ``scripts/train_leg_classifier`` (the shipped model), ``scripts/evaluate_legs_real``
and ``scripts/evaluate_tracking_real`` (leave-one-recording-out refits), so all measure the same
model: a class-balanced tree ensemble on real clusters plus, optionally, simulated ones whose total
weight per class is ``sim_weight`` times the real clusters' of that class. Two families, both
exported by skl2onnx: gradient-boosted trees (``HistGradientBoostingClassifier``, the default since
issue 10: leave-one-recording-out real recall at 2 % FPR 0.67 against the forest's 0.55-0.58 on the
same training blocks) and the random forest of the earlier models.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, Iterable, Optional

import numpy as np


#: Model families of :class:`ClassifierConfig`.
FAMILIES = ("boosting", "forest")


@dataclass(frozen=True)
class ClassifierConfig:
    """Hyper-parameters of the leg classifier (scikit-learn names).

    Attributes
    ----------
    family : str
        ``"boosting"``: ``HistGradientBoostingClassifier`` (``n_estimators`` boosting iterations of
        trees with at most ``max_leaf_nodes`` leaves, ``learning_rate``, ``l2_regularization``, no early
        stopping so a refit is reproducible); ``"forest"``: ``RandomForestClassifier``
        (``n_estimators`` trees of at most ``max_depth`` levels).
    min_samples_leaf : int
        Both families.
    """

    family: str = "boosting"
    n_estimators: int = 150
    max_depth: int = 20
    min_samples_leaf: int = 20
    max_leaf_nodes: int = 31
    learning_rate: float = 0.1
    l2_regularization: float = 1.0
    seed: int = 0

    def validate(self) -> None:
        """Raise ValueError naming the first bad field."""
        if self.family not in FAMILIES:
            raise ValueError(f"family must be one of {FAMILIES}, got {self.family!r}")
        for name in ("n_estimators", "max_depth", "min_samples_leaf", "max_leaf_nodes"):
            if int(getattr(self, name)) < (2 if name == "max_leaf_nodes" else 1):
                raise ValueError(f"{name} must be a positive integer, got {getattr(self, name)}")
        if not 0 < self.learning_rate <= 1:
            raise ValueError(f"learning_rate must be in (0, 1], got {self.learning_rate}")
        if self.l2_regularization < 0:
            raise ValueError(f"l2_regularization must be >= 0, got {self.l2_regularization}")

    def describe(self) -> str:
        """The scikit-learn constructor call this config makes (model card text)."""
        if self.family == "forest":
            return (f'RandomForestClassifier(n_estimators={self.n_estimators}, max_depth={self.max_depth}, '
                    f'min_samples_leaf={self.min_samples_leaf}, class_weight="balanced", '
                    f'random_state={self.seed})')
        return (f'HistGradientBoostingClassifier(max_iter={self.n_estimators}, '
                f'learning_rate={self.learning_rate:g}, max_leaf_nodes={self.max_leaf_nodes}, '
                f'min_samples_leaf={self.min_samples_leaf}, l2_regularization={self.l2_regularization:g}, '
                f'early_stopping=False, class_weight="balanced", random_state={self.seed})')


#: The previous models' random forest (40 trees, depth 20, leaves of 5).
FOREST = ClassifierConfig(family="forest", n_estimators=40, max_depth=20, min_samples_leaf=5)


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


def make_classifier(config: ClassifierConfig):
    """Unfitted scikit-learn classifier of ``config`` (class_weight balanced; a forest uses one thread)."""
    config.validate()
    if config.family == "forest":
        from sklearn.ensemble import RandomForestClassifier  # noqa: PLC0415 - training only
        return RandomForestClassifier(n_estimators=config.n_estimators, max_depth=config.max_depth,
                                      min_samples_leaf=config.min_samples_leaf,
                                      class_weight="balanced", n_jobs=1, random_state=config.seed)
    from sklearn.ensemble import HistGradientBoostingClassifier  # noqa: PLC0415 - training only
    return HistGradientBoostingClassifier(max_iter=config.n_estimators, learning_rate=config.learning_rate,
                                          max_leaf_nodes=config.max_leaf_nodes,
                                          min_samples_leaf=config.min_samples_leaf,
                                          l2_regularization=config.l2_regularization,
                                          early_stopping=False, class_weight="balanced",
                                          random_state=config.seed)


def fit_classifier(config: ClassifierConfig, x_real: np.ndarray, y_real: np.ndarray,
                   x_sim: Optional[np.ndarray] = None, y_sim: Optional[np.ndarray] = None,
                   sim_weight: float = 0.0):
    """Fitted classifier of ``config`` on real (+ sim) clusters (class_weight balanced)."""

    x, y = np.asarray(x_real, dtype=np.float32), np.asarray(y_real)
    weights = np.ones(y.size)
    if x_sim is not None and y_sim is not None and len(y_sim) and sim_weight > 0:
        weights = domain_weights(y, np.asarray(y_sim), sim_weight)
        x = np.vstack((x, np.asarray(x_sim, dtype=np.float32)))
        y = np.concatenate((y, y_sim))
    return make_classifier(config).fit(x, y, sample_weight=weights)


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


class ModelProbabilities:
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
