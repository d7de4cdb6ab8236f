"""ONNX models with the exact MoveNet contracts, generated at test time with the ``onnx`` package.

The graphs look at the pixels, so preprocessing is tested: a person is the brightest pixel of one
colour channel (a "dot"). For a person at normalised input position (yn, xn) = ((row + 0.5) / H,
(col + 0.5) / W) keypoint k is emitted at (yn + dy_k, xn + dx_k) with score s_k * max / 255, where max
is the channel's maximum (an image without a dot gives scores 0). The left/right hips sit at
xn -+ ``HIP_HALF_SPREAD``, so the hip joint (their mean) is exactly the dot; knees and ankles are below.

* SinglePose: channel 0 (red), output [1, 1, 17, 3].
* MultiPose: person 0 from the red channel, person 1 from the green channel, 4 empty rows; box
  (yn -+ 0.1, xn -+ 0.05); person score ``person_score`` * max / 255; output [1, 6, 56]; input H, W
  static or dynamic.

Models are written to the caller's directory (pytest ``tmp_path``); none is committed.
"""
from __future__ import annotations

from pathlib import Path
from typing import Optional, Sequence

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

HIP_HALF_SPREAD = 0.02
#: (dy, dx) per COCO-17 keypoint in normalised input units.
TEMPLATE_OFFSETS = np.zeros((17, 2), dtype=np.float32)
TEMPLATE_OFFSETS[:11, 0] = -0.2                      # head and arms above the hips
TEMPLATE_OFFSETS[11] = (0.0, +HIP_HALF_SPREAD)      # left hip
TEMPLATE_OFFSETS[12] = (0.0, -HIP_HALF_SPREAD)      # right hip
TEMPLATE_OFFSETS[13] = (0.1, +HIP_HALF_SPREAD)      # knees
TEMPLATE_OFFSETS[14] = (0.1, -HIP_HALF_SPREAD)
TEMPLATE_OFFSETS[15] = (0.2, +HIP_HALF_SPREAD)      # ankles
TEMPLATE_OFFSETS[16] = (0.2, -HIP_HALF_SPREAD)
DEFAULT_SCORES = np.full(17, 0.9, dtype=np.float32)

_OPSET = 13
_IR_VERSION = 8


class _Graph:
    """Tiny helper that names nodes and constants."""

    def __init__(self) -> None:
        self.nodes: list = []
        self.inits: list = []
        self._n = 0

    def name(self, prefix: str) -> str:
        self._n += 1
        return f"{prefix}_{self._n}"

    def const(self, value, dtype=np.float32) -> str:
        name = self.name("c")
        self.inits.append(numpy_helper.from_array(np.asarray(value, dtype=dtype), name))
        return name

    def op(self, op_type: str, inputs: Sequence[str], **attrs) -> str:
        out = self.name(op_type.lower())
        self.nodes.append(helper.make_node(op_type, list(inputs), [out], **attrs))
        return out


def _person_row(g: _Graph, xf: str, channel: int, height: str, width: str, offsets: np.ndarray,
                scores: np.ndarray):
    """Per-keypoint (y, x, s) tensors [17] for the dot of ``channel``; also yn, xn, max/255."""
    plane = g.op("Gather", [xf, g.const(channel, np.int64)], axis=3)           # [1, H, W]
    flat = g.op("Reshape", [plane, g.const([1, -1], np.int64)])                 # [1, H*W]
    idx = g.op("Cast", [g.op("ArgMax", [flat], axis=1, keepdims=0)], to=TensorProto.FLOAT)  # [1]
    peak = g.op("Div", [g.op("ReduceMax", [flat], axes=[1], keepdims=0), g.const(255.0)])  # [1]
    row = g.op("Floor", [g.op("Div", [idx, width])])
    col = g.op("Sub", [idx, g.op("Mul", [row, width])])
    yn = g.op("Div", [g.op("Add", [row, g.const(0.5)]), height])
    xn = g.op("Div", [g.op("Add", [col, g.const(0.5)]), width])
    ky = g.op("Add", [yn, g.const(offsets[:, 0])])
    kx = g.op("Add", [xn, g.const(offsets[:, 1])])
    ks = g.op("Mul", [peak, g.const(scores)])
    axis = g.const([1], np.int64)
    kps = g.op("Concat", [g.op("Unsqueeze", [ky, axis]), g.op("Unsqueeze", [kx, axis]),
                          g.op("Unsqueeze", [ks, axis])], axis=1)               # [17, 3]
    return kps, yn, xn, peak


def _save(g: _Graph, path: Path, input_info, output_info, name: str) -> Path:
    graph = helper.make_graph(g.nodes, name, [input_info], [output_info], initializer=g.inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", _OPSET)],
                              producer_name="movenet_fixtures")
    model.ir_version = _IR_VERSION
    onnx.checker.check_model(model)
    path = Path(path)
    onnx.save(model, str(path))
    return path


def make_singlepose_model(path: Path, size: int = 192, dtype: str = "uint8",
                          scores: Optional[Sequence[float]] = None,
                          offsets: Optional[np.ndarray] = None) -> Path:
    """SinglePose-contract model: input ``dtype`` [1, size, size, 3], output [1, 1, 17, 3]."""
    g = _Graph()
    elem = TensorProto.UINT8 if dtype == "uint8" else TensorProto.INT32
    xf = g.op("Cast", ["input"], to=TensorProto.FLOAT)
    side = g.const(float(size))
    kps, _, _, _ = _person_row(g, xf, 0, side, side,
                               TEMPLATE_OFFSETS if offsets is None else np.asarray(offsets, np.float32),
                               DEFAULT_SCORES if scores is None else np.asarray(scores, np.float32))
    g.op("Reshape", [kps, g.const([1, 1, 17, 3], np.int64)])
    g.nodes[-1].output[0] = "output_0"
    return _save(g, path, helper.make_tensor_value_info("input", elem, [1, size, size, 3]),
                 helper.make_tensor_value_info("output_0", TensorProto.FLOAT, [1, 1, 17, 3]),
                 "singlepose_fixture")


def make_multipose_model(path: Path, height: Optional[int] = None, width: Optional[int] = None,
                         person_score: float = 0.8, scores: Optional[Sequence[float]] = None) -> Path:
    """MultiPose-contract model: input int32 [1, H, W, 3] (None = dynamic), output [1, 6, 56]."""
    g = _Graph()
    xf = g.op("Cast", ["input"], to=TensorProto.FLOAT)
    shape = g.op("Cast", [g.op("Shape", ["input"])], to=TensorProto.FLOAT)     # [4]
    h = g.op("Gather", [shape, g.const(1, np.int64)], axis=0)
    w = g.op("Gather", [shape, g.const(2, np.int64)], axis=0)
    kp_scores = DEFAULT_SCORES if scores is None else np.asarray(scores, np.float32)
    rows = []
    for channel in (0, 1):
        kps, yn, xn, peak = _person_row(g, xf, channel, h, w, TEMPLATE_OFFSETS, kp_scores)
        flat = g.op("Reshape", [kps, g.const([51], np.int64)])
        box = g.op("Concat", [g.op("Sub", [yn, g.const([0.1])]), g.op("Sub", [xn, g.const([0.05])]),
                              g.op("Add", [yn, g.const([0.1])]), g.op("Add", [xn, g.const([0.05])])], axis=0)
        score = g.op("Mul", [peak, g.const([person_score])])
        rows.append(g.op("Unsqueeze", [g.op("Concat", [flat, box, score], axis=0), g.const([0], np.int64)]))
    rows.append(g.const(np.zeros((4, 56))))
    table = g.op("Concat", rows, axis=0)                                       # [6, 56]
    g.op("Reshape", [table, g.const([1, 6, 56], np.int64)])
    g.nodes[-1].output[0] = "output_0"
    dims = [1, height if height else "height", width if width else "width", 3]
    return _save(g, path, helper.make_tensor_value_info("input", TensorProto.INT32, dims),
                 helper.make_tensor_value_info("output_0", TensorProto.FLOAT, [1, 6, 56]),
                 "multipose_fixture")


def make_wrong_contract_model(path: Path) -> Path:
    """A valid ONNX model that is not MoveNet: float32 [1, 3, 224, 224] -> [1, 1000]."""
    g = _Graph()
    flat = g.op("Reshape", ["input", g.const([1, -1], np.int64)])
    g.op("Slice", [flat, g.const([0], np.int64), g.const([1000], np.int64), g.const([1], np.int64)])
    g.nodes[-1].output[0] = "output_0"
    return _save(g, path, helper.make_tensor_value_info("input", TensorProto.FLOAT, [1, 3, 224, 224]),
                 helper.make_tensor_value_info("output_0", TensorProto.FLOAT, [1, 1000]), "classifier")


def draw_dot(image: np.ndarray, u: int, v: int, channel: int = 0, radius: int = 3) -> np.ndarray:
    """Set a (2 radius + 1)^2 square of ``channel`` to 255 around pixel (u, v), in place."""
    image[max(0, v - radius):v + radius + 1, max(0, u - radius):u + radius + 1, channel] = 255
    return image
