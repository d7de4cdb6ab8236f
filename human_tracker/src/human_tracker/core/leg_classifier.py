"""Leg classifier: the trained random forest, run as ONNX with onnxruntime (ROS-free, no pickle).

The model contract (written by ``scripts/train_leg_classifier``, checked on load):

- one float tensor input of shape ``[N, F]`` with ``F == len(FEATURE_NAMES)`` (N may be dynamic);
- an output named ``probabilities`` of shape ``[N, 2]`` (column 1 = leg), i.e. skl2onnx with
  ``zipmap`` disabled;
- optional metadata ``feature_names`` (comma separated); when present it must equal
  :data:`~human_tracker.core.leg_features.FEATURE_NAMES`.
"""
from __future__ import annotations

from pathlib import Path
from typing import Sequence, Union

import numpy as np
import onnxruntime as ort

from human_tracker.core.leg_features import FEATURE_NAMES

#: Name of the probability output in the exported model.
PROBABILITY_OUTPUT = "probabilities"
#: Metadata key holding the comma-separated feature names.
FEATURE_NAMES_KEY = "feature_names"


class LegModelError(RuntimeError):
    """The leg classifier file is missing, unreadable or does not match the contract."""


def default_model_path() -> Path:
    """The package's committed model, ``human_tracker/models/leg_classifier.onnx`` (source tree)."""
    return Path(__file__).resolve().parents[3] / "models" / "leg_classifier.onnx"


def contract_text(n_features: int = len(FEATURE_NAMES)) -> str:
    """Human-readable model contract used in error messages."""
    return (f"expected an ONNX classifier with one float input [N, {n_features}] "
            f"(features: {', '.join(FEATURE_NAMES)}) and an output '{PROBABILITY_OUTPUT}' [N, 2] "
            f"(skl2onnx, zipmap disabled); train one with scripts/train_leg_classifier")


class LegClassifier:
    """Probability that each cluster is a leg.

    Parameters
    ----------
    model_path : str or Path
        ONNX file obeying the module's contract.
    threads : int
        onnxruntime intra-op threads (1 keeps the detector from competing with other nodes).

    Raises
    ------
    LegModelError
        Naming the file and the expected contract when the model is missing, corrupt or different.
    """

    def __init__(self, model_path: Union[str, Path], threads: int = 1) -> None:
        self.model_path = Path(model_path)
        if not self.model_path.is_file():
            raise LegModelError(f"leg classifier model {self.model_path} not found; {contract_text()}")
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        options.log_severity_level = 3
        try:
            self._session = ort.InferenceSession(str(self.model_path), sess_options=options,
                                                 providers=["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime raises several private exception types
            raise LegModelError(f"leg classifier model {self.model_path} cannot be loaded "
                                f"({type(exc).__name__}: {exc}); {contract_text()}") from None
        self._check_contract()

    def _check_contract(self) -> None:
        """Raise :class:`LegModelError` unless the session matches the contract."""
        inputs = self._session.get_inputs()
        outputs = {o.name: o for o in self._session.get_outputs()}
        where = f"leg classifier model {self.model_path}"
        if len(inputs) != 1 or inputs[0].type != "tensor(float)" or len(inputs[0].shape) != 2:
            got = [(i.name, i.type, i.shape) for i in inputs]
            raise LegModelError(f"{where} has inputs {got}; {contract_text()}")
        width = inputs[0].shape[1]
        if width != len(FEATURE_NAMES):
            raise LegModelError(f"{where} expects {width} features per cluster but the detector "
                                f"computes {len(FEATURE_NAMES)}; {contract_text()}")
        if PROBABILITY_OUTPUT not in outputs:
            raise LegModelError(f"{where} has outputs {sorted(outputs)}, no '{PROBABILITY_OUTPUT}'; "
                                f"{contract_text()}")
        meta = self._session.get_modelmeta().custom_metadata_map
        if FEATURE_NAMES_KEY in meta and tuple(meta[FEATURE_NAMES_KEY].split(",")) != FEATURE_NAMES:
            raise LegModelError(f"{where} was trained on features {meta[FEATURE_NAMES_KEY]}; "
                                f"{contract_text()}")
        self._input_name = inputs[0].name

    @property
    def metadata(self) -> dict:
        """Custom metadata stored in the model (training data summary, metrics...)."""
        return dict(self._session.get_modelmeta().custom_metadata_map)

    def predict_proba(self, features: np.ndarray) -> np.ndarray:
        """Leg probability of each cluster.

        Parameters
        ----------
        features : np.ndarray, shape (K, len(FEATURE_NAMES))
            Rows from :func:`~human_tracker.core.leg_features.compute_features`.

        Returns
        -------
        np.ndarray, shape (K,), float64 in [0, 1]
        """
        x = np.ascontiguousarray(features, dtype=np.float32)
        if x.ndim != 2 or x.shape[1] != len(FEATURE_NAMES):
            raise ValueError(f"features must have shape (K, {len(FEATURE_NAMES)}), got {x.shape}")
        if x.shape[0] == 0:
            return np.zeros(0)
        probabilities = self._session.run([PROBABILITY_OUTPUT], {self._input_name: x})[0]
        return np.asarray(probabilities, dtype=float)[:, 1]


def feature_names_metadata(names: Sequence[str] = FEATURE_NAMES) -> str:
    """Value stored under :data:`FEATURE_NAMES_KEY` by the training script."""
    return ",".join(names)
