"""MoveNet pose estimation on onnxruntime: model contract, letterbox preprocessing, decoding to pixels.

Two model families are supported and told apart from the model's own input/output metadata:

* **MultiPose Lightning**: input int32 [1, H, W, 3] RGB 0..255, H and W multiples of 32 with the long
  side 256 (static, or dynamic and chosen per frame); output float32 [1, 6, 56]: per person 17 x
  (y, x, score), then the box (ymin, xmin, ymax, xmax) and the person score, all coordinates
  normalised to the input tensor.
* **SinglePose Lightning / Thunder**: input int32 or uint8 [1, 192, 192, 3] or [1, 256, 256, 3];
  output float32 [1, 1, 17, 3] (y, x, score) normalised to the input tensor. It sees one person per
  input, so the caller gives crops around candidate people (see ``crop_planner``).

Preprocessing is the letterbox of ``tf.image.resize_with_pad``: scale to fit keeping the aspect ratio,
pad with zeros, the padding split with the smaller half on the top/left. The inverse maps normalised
model coordinates back to pixels of the full colour image, crop offset included. Coordinates use the
pixel-centre convention (pixel (0, 0) has its centre at u = v = 0).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, List, Optional, Sequence, Tuple

import cv2
import numpy as np

from human_tracker.core.keypoints import NUM_KEYPOINTS, Pose
from human_tracker.core.pose_params import PoseDetectorParams

MULTIPOSE = "multipose"
SINGLEPOSE = "singlepose"
MULTIPOSE_LONG_SIDE = 256
MULTIPOSE_STRIDE = 32
MULTIPOSE_PEOPLE = 6
MULTIPOSE_ROW = 3 * NUM_KEYPOINTS + 5  # 56
SINGLEPOSE_SIZES = (192, 256)

#: Human-readable contracts, quoted by every model loading error.
EXPECTED_CONTRACTS = (
    "MoveNet MultiPose Lightning: input int32 [1,H,W,3] (H, W multiples of 32, long side 256, or "
    "dynamic), output float32 [1,6,56]; or MoveNet SinglePose Lightning/Thunder: input int32 or uint8 "
    "[1,192,192,3] or [1,256,256,3], output float32 [1,1,17,3]")

_ONNX_DTYPES = {"tensor(int32)": np.int32, "tensor(uint8)": np.uint8}


class ModelLoadError(RuntimeError):
    """The pose model file is missing, unreadable or does not follow a MoveNet contract."""


@dataclass(frozen=True)
class ModelSpec:
    """The contract of a loaded model, read from its metadata.

    Parameters
    ----------
    kind : str
        :data:`MULTIPOSE` or :data:`SINGLEPOSE`.
    input_name, output_name : str
        Tensor names.
    input_dtype : numpy dtype
        ``np.int32`` or ``np.uint8``.
    input_height, input_width : int or None
        Static input size in pixels; None when the model accepts any (MultiPose only).
    """

    kind: str
    input_name: str
    output_name: str
    input_dtype: Any
    input_height: Optional[int]
    input_width: Optional[int]

    def input_size_for(self, image_width: int, image_height: int) -> Tuple[int, int]:
        """(height, width) of the input tensor for an image (or crop) of the given size, pixels."""
        if self.input_height is not None and self.input_width is not None:
            return self.input_height, self.input_width
        scale = MULTIPOSE_LONG_SIDE / max(image_width, image_height)
        height = MULTIPOSE_STRIDE * math.ceil(round(image_height * scale) / MULTIPOSE_STRIDE)
        width = MULTIPOSE_STRIDE * math.ceil(round(image_width * scale) / MULTIPOSE_STRIDE)
        return max(height, MULTIPOSE_STRIDE), max(width, MULTIPOSE_STRIDE)


def _static_dim(dim: Any) -> Optional[int]:
    return dim if isinstance(dim, int) and dim > 0 else None


def detect_contract(inputs: Sequence[Any], outputs: Sequence[Any], source: str = "model") -> ModelSpec:
    """Tell the MoveNet family of a model from its onnxruntime input/output metadata.

    Parameters
    ----------
    inputs, outputs : sequence of onnxruntime ``NodeArg``
        ``session.get_inputs()`` / ``session.get_outputs()`` (anything with ``name``, ``shape``,
        ``type``).
    source : str
        File name quoted in errors.

    Raises
    ------
    ModelLoadError
        When the metadata matches neither contract; the message names ``source``, what the model
        has and :data:`EXPECTED_CONTRACTS`.
    """
    described = (f"inputs {[(i.name, list(i.shape), i.type) for i in inputs]}, "
                 f"outputs {[(o.name, list(o.shape), o.type) for o in outputs]}")

    def refuse(reason: str) -> ModelLoadError:
        return ModelLoadError(f"pose model {source}: {reason} (model has {described}); "
                              f"expected {EXPECTED_CONTRACTS}")

    if len(inputs) != 1:
        raise refuse(f"needs exactly one input, has {len(inputs)}")
    inp = inputs[0]
    shape = list(inp.shape)
    if inp.type not in _ONNX_DTYPES:
        raise refuse(f"input type {inp.type} is neither int32 nor uint8")
    if len(shape) != 4 or _static_dim(shape[3]) != 3 or _static_dim(shape[0]) not in (1, None):
        raise refuse(f"input shape {shape} is not [1,H,W,3]")
    height, width = _static_dim(shape[1]), _static_dim(shape[2])
    for out in outputs:
        oshape = [_static_dim(d) for d in out.shape]
        if out.type != "tensor(float)":
            continue
        if len(oshape) == 3 and oshape[1:] == [MULTIPOSE_PEOPLE, MULTIPOSE_ROW]:
            if inp.type != "tensor(int32)":
                raise refuse("a MultiPose model needs an int32 input")
            if (height is None) != (width is None):
                raise refuse("MultiPose input must have both or neither of H, W static")
            if height is not None and (height % MULTIPOSE_STRIDE or width % MULTIPOSE_STRIDE
                                       or max(height, width) != MULTIPOSE_LONG_SIDE):
                raise refuse(f"MultiPose input {height}x{width} is not multiples of 32 with long side 256")
            return ModelSpec(MULTIPOSE, inp.name, out.name, np.int32, height, width)
        if len(oshape) == 4 and oshape[1:] == [1, NUM_KEYPOINTS, 3]:
            if height is None or height != width or height not in SINGLEPOSE_SIZES:
                raise refuse(f"SinglePose input must be 192x192 or 256x256, got {shape[1]}x{shape[2]}")
            return ModelSpec(SINGLEPOSE, inp.name, out.name, _ONNX_DTYPES[inp.type], height, width)
    raise refuse("no float32 output of shape [1,6,56] (MultiPose) or [1,1,17,3] (SinglePose)")


def create_session(model_path: str, intra_op_threads: int = 1) -> Any:
    """Open ``model_path`` with onnxruntime on the CPU.

    Raises
    ------
    ModelLoadError
        Missing or unreadable/corrupt file; the message names the file and the expected contract.
    """
    import onnxruntime as ort  # imported here so the pure pre/post-processing needs no onnxruntime

    path = Path(model_path).expanduser()
    if not model_path or not path.is_file():
        raise ModelLoadError(f"pose model file '{model_path}' not found; set ~model_path to a MoveNet "
                             f"ONNX file ({EXPECTED_CONTRACTS})")
    options = ort.SessionOptions()
    if intra_op_threads > 0:
        options.intra_op_num_threads = intra_op_threads
    try:
        return ort.InferenceSession(str(path), sess_options=options, providers=["CPUExecutionProvider"])
    except Exception as exc:  # onnxruntime raises its own Fail/InvalidProtobuf/RuntimeException types
        raise ModelLoadError(f"pose model file '{model_path}' cannot be loaded by onnxruntime "
                             f"({type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}); "
                             f"expected {EXPECTED_CONTRACTS}") from exc


@dataclass(frozen=True)
class Letterbox:
    """Geometry of one letterboxed model input, for the inverse mapping to image pixels.

    Parameters
    ----------
    origin_u, origin_v : int
        Top-left pixel of the crop in the full image.
    scale_x, scale_y : float
        Input pixels per image pixel.
    pad_x, pad_y : int
        Zero padding on the left / top of the input, input pixels.
    input_width, input_height : int
        Size of the input tensor, pixels.
    """

    origin_u: int
    origin_v: int
    scale_x: float
    scale_y: float
    pad_x: int
    pad_y: int
    input_width: int
    input_height: int

    def to_image(self, x_norm: np.ndarray, y_norm: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """Normalised model coordinates (0..1 over the input tensor) to full-image pixels (centres)."""
        # Edge coordinates (pixel i spans [i, i+1)) are what scale exactly; -0.5 goes to centres.
        u = self.origin_u + (np.asarray(x_norm) * self.input_width - self.pad_x) / self.scale_x - 0.5
        v = self.origin_v + (np.asarray(y_norm) * self.input_height - self.pad_y) / self.scale_y - 0.5
        return u, v


def letterbox(image: np.ndarray, box: Tuple[int, int, int, int], input_height: int, input_width: int,
              dtype: Any) -> Tuple[np.ndarray, Letterbox]:
    """Cut ``box`` out of ``image``, scale it to fit the input keeping its aspect, pad with zeros.

    Parameters
    ----------
    image : np.ndarray, (H, W, 3) uint8 RGB
    box : (u0, v0, u1, v1)
        Crop in pixels, end-exclusive, inside the image.
    input_height, input_width : int
        Model input size, pixels.
    dtype : numpy dtype
        Input tensor type (int32 or uint8).

    Returns
    -------
    tensor : np.ndarray, (1, input_height, input_width, 3)
    geometry : Letterbox
    """
    u0, v0, u1, v1 = box
    crop = image[v0:v1, u0:u1]
    height, width = crop.shape[:2]
    scale = min(input_width / width, input_height / height)
    new_w = min(input_width, max(1, int(round(width * scale))))
    new_h = min(input_height, max(1, int(round(height * scale))))
    interpolation = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    resized = cv2.resize(crop, (new_w, new_h), interpolation=interpolation)
    pad_x, pad_y = (input_width - new_w) // 2, (input_height - new_h) // 2
    tensor = np.zeros((1, input_height, input_width, 3), dtype=dtype)
    tensor[0, pad_y:pad_y + new_h, pad_x:pad_x + new_w] = resized
    return tensor, Letterbox(u0, v0, new_w / width, new_h / height, pad_x, pad_y, input_width, input_height)


def box_iou(a: np.ndarray, b: np.ndarray) -> float:
    """Intersection over union of two (u0, v0, u1, v1) boxes; 0 when either is empty."""
    iw = min(a[2], b[2]) - max(a[0], b[0])
    ih = min(a[3], b[3]) - max(a[1], b[1])
    if iw <= 0 or ih <= 0:
        return 0.0
    inter = iw * ih
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return float(inter / union) if union > 0 else 0.0


def suppress_duplicates(poses: Sequence[Pose], iou_threshold: float) -> List[Pose]:
    """Keep the best-scoring pose of every group whose boxes overlap more than ``iou_threshold``."""
    kept: List[Pose] = []
    for pose in sorted(poses, key=lambda p: -p.score):
        if all(box_iou(pose.box, other.box) <= iou_threshold for other in kept):
            kept.append(pose)
    return kept


@dataclass
class StageTiming:
    """Wall time spent per stage for one frame, seconds (all passes summed)."""

    preprocess_s: float = 0.0
    inference_s: float = 0.0
    postprocess_s: float = 0.0


@dataclass
class PoseEstimate:
    """Poses found in one frame (duplicates across passes suppressed) and the time per stage."""

    poses: List[Pose] = field(default_factory=list)
    timing: StageTiming = field(default_factory=StageTiming)
    passes: int = 0


class PoseEstimator:
    """Runs a MoveNet model (session passed in) on a frame or on crops of it.

    Parameters
    ----------
    session : onnxruntime.InferenceSession-like
        Needs ``get_inputs()``, ``get_outputs()`` and ``run(output_names, feeds)``.
    params : PoseDetectorParams
        Thresholds (``person_threshold``, ``keypoint_threshold``, ``duplicate_iou``).
    source : str
        Model file name, quoted in contract errors.

    Raises
    ------
    ModelLoadError
        The model follows neither MoveNet contract.
    """

    def __init__(self, session: Any, params: PoseDetectorParams, source: str = "model") -> None:
        self.session = session
        self.params = params
        self.spec = detect_contract(session.get_inputs(), session.get_outputs(), source)

    @classmethod
    def from_path(cls, model_path: str, params: PoseDetectorParams) -> "PoseEstimator":
        """Open ``model_path`` (see :func:`create_session`) and check its contract."""
        return cls(create_session(model_path, params.intra_op_threads), params, source=model_path)

    @property
    def needs_crops(self) -> bool:
        """True for a SinglePose model (one person per input)."""
        return self.spec.kind == SINGLEPOSE

    def estimate(self, image: np.ndarray,
                 crops: Optional[Sequence[Tuple[int, int, int, int]]] = None) -> PoseEstimate:
        """Find the poses in ``image``.

        Parameters
        ----------
        image : np.ndarray, (H, W, 3) uint8 RGB
        crops : sequence of (u0, v0, u1, v1) or None
            Pixel boxes (end-exclusive) to run the model on; None = the full frame only. Boxes are
            clipped to the image; empty ones are skipped.

        Returns
        -------
        PoseEstimate
            Poses above ``person_threshold`` in full-image pixels, duplicates suppressed.
        """
        height, width = image.shape[:2]
        result = PoseEstimate()
        boxes = [(0, 0, width, height)] if crops is None else list(crops)
        poses: List[Pose] = []
        for box in boxes:
            u0, v0 = max(0, int(box[0])), max(0, int(box[1]))
            u1, v1 = min(width, int(box[2])), min(height, int(box[3]))
            if u1 <= u0 or v1 <= v0:
                continue
            t0 = time.perf_counter()
            in_h, in_w = self.spec.input_size_for(u1 - u0, v1 - v0)
            tensor, geometry = letterbox(image, (u0, v0, u1, v1), in_h, in_w, self.spec.input_dtype)
            t1 = time.perf_counter()
            output = self.session.run([self.spec.output_name], {self.spec.input_name: tensor})[0]
            t2 = time.perf_counter()
            poses.extend(self.decode(np.asarray(output, dtype=np.float32), geometry))
            result.timing.preprocess_s += t1 - t0
            result.timing.inference_s += t2 - t1
            result.timing.postprocess_s += time.perf_counter() - t2
            result.passes += 1
        t3 = time.perf_counter()
        result.poses = suppress_duplicates(poses, self.params.duplicate_iou) if len(boxes) > 1 else poses
        result.timing.postprocess_s += time.perf_counter() - t3
        return result

    def decode(self, output: np.ndarray, geometry: Letterbox) -> List[Pose]:
        """Model output of one pass to poses in full-image pixels (person threshold applied)."""
        if self.spec.kind == MULTIPOSE:
            return self._decode_multipose(output.reshape(MULTIPOSE_PEOPLE, MULTIPOSE_ROW), geometry)
        return self._decode_singlepose(output.reshape(NUM_KEYPOINTS, 3), geometry)

    def _decode_multipose(self, rows: np.ndarray, geometry: Letterbox) -> List[Pose]:
        poses = []
        for row in rows:
            score = float(row[55])
            if not np.isfinite(score) or score < self.params.person_threshold:
                continue
            kps = row[:51].reshape(NUM_KEYPOINTS, 3)
            u, v = geometry.to_image(kps[:, 1], kps[:, 0])
            bu, bv = geometry.to_image(row[[52, 54]], row[[51, 53]])
            poses.append(Pose(np.stack([u, v], axis=1), kps[:, 2], score,
                              np.array([bu[0], bv[0], bu[1], bv[1]])))
        return poses

    def _decode_singlepose(self, kps: np.ndarray, geometry: Letterbox) -> List[Pose]:
        scores = np.nan_to_num(kps[:, 2], nan=0.0)
        score = float(np.mean(scores))
        if score < self.params.person_threshold:
            return []
        u, v = geometry.to_image(kps[:, 1], kps[:, 0])
        keypoints = np.stack([u, v], axis=1)
        good = (scores >= self.params.keypoint_threshold) & np.all(np.isfinite(keypoints), axis=1)
        if np.count_nonzero(good) >= 2:
            box = np.concatenate([keypoints[good].min(axis=0), keypoints[good].max(axis=0)])
        else:  # too few keypoints for a box: the letterboxed crop stands for the person
            cu, cv = geometry.to_image(np.array([0.0, 1.0]), np.array([0.0, 1.0]))
            box = np.array([cu[0], cv[0], cu[1], cv[1]])
        return [Pose(keypoints, scores, score, box)]
