"""Export of a fitted leg classifier to ONNX with skl2onnx (ROS-free; training only).

Writes the detector's contract (:mod:`~human_tracker.core.leg_classifier`): one float input
``[N, F]``, an output ``probabilities`` ``[N, 2]`` (zipmap off) and the feature names plus any
training information in the model's metadata.

skl2onnx 1.20 cannot convert a ``HistGradientBoostingClassifier`` from scikit-learn >= 1.4 as
shipped: for every leaf it passes the Python bool ``False`` as ``nodes_missing_value_tracks_true``,
an ONNX integer attribute, and onnx refuses the node ("Expected an int, got a boolean").
:func:`export_onnx` therefore wraps skl2onnx's ``add_node`` of its tree-ensemble helper for the
duration of one conversion so that the flag reaches onnx as 0/1 (the value is unchanged); the
training script then checks that onnxruntime reproduces scikit-learn's probabilities.
"""
from __future__ import annotations

import contextlib
from typing import Dict, Iterator

import numpy as np

from human_tracker.core.leg_classifier import FEATURE_NAMES_KEY, feature_names_metadata

#: ONNX opsets of the exported model.
TARGET_OPSET = {"": 17, "ai.onnx.ml": 3}


@contextlib.contextmanager
def _integer_missing_flags() -> Iterator[None]:
    """While active, skl2onnx's tree-ensemble ``add_node`` gets ``nodes_missing_value_tracks_true``
    as an int (see the module docstring)."""
    from skl2onnx.common import tree_ensemble  # noqa: PLC0415 - training only

    original = tree_ensemble.add_node

    def add_node(*args, **kwargs):
        if "nodes_missing_value_tracks_true" in kwargs:
            kwargs["nodes_missing_value_tracks_true"] = int(kwargs["nodes_missing_value_tracks_true"])
        return original(*args, **kwargs)

    tree_ensemble.add_node = add_node
    try:
        yield
    finally:
        tree_ensemble.add_node = original


def export_onnx(model, n_features: int, info: Dict[str, object],
                doc: str = "Leg / non-leg tree ensemble for 2D laser clusters (human_tracker)"):
    """ONNX ``ModelProto`` of the fitted scikit-learn ``model`` (random forest or histogram gradient
    boosting) with float input [N, ``n_features``], a ``probabilities`` output and metadata
    (:data:`~human_tracker.core.leg_classifier.FEATURE_NAMES_KEY` plus ``info`` as strings)."""
    from skl2onnx import to_onnx  # noqa: PLC0415 - training only

    with _integer_missing_flags():
        onnx_model = to_onnx(model, np.zeros((1, n_features), dtype=np.float32),
                             options={id(model): {"zipmap": False}}, target_opset=TARGET_OPSET)
    meta = {FEATURE_NAMES_KEY: feature_names_metadata(), **{k: str(v) for k, v in info.items()}}
    for key, value in meta.items():
        entry = onnx_model.metadata_props.add()
        entry.key, entry.value = key, value
    onnx_model.doc_string = doc
    return onnx_model
