"""sensor_msgs/Image <-> numpy (no cv_bridge), CameraInfo -> intrinsics, detections -> messages.

Image conversion honours ``step`` (row padding) and ``is_bigendian`` and supports rgb8, bgr8, rgba8,
bgra8, mono8, 16UC1 (and its alias mono16) and 32FC1; any other encoding raises
:class:`ImageEncodingError` naming it. cv_bridge is not used: it breaks under numpy 2.
"""
from __future__ import annotations

from typing import Any, Dict, Tuple

import numpy as np

from human_tracker.core.depth_projection import Intrinsics
from human_tracker.core.types import DetectionBatch

#: encoding -> (numpy dtype, channels)
ENCODINGS: Dict[str, Tuple[Any, int]] = {
    "rgb8": (np.uint8, 3), "bgr8": (np.uint8, 3), "rgba8": (np.uint8, 4), "bgra8": (np.uint8, 4),
    "mono8": (np.uint8, 1), "16UC1": (np.uint16, 1), "mono16": (np.uint16, 1), "32FC1": (np.float32, 1),
}
COLOUR_ENCODINGS = ("rgb8", "bgr8", "rgba8", "bgra8", "mono8")
DEPTH_ENCODINGS = ("16UC1", "mono16", "32FC1")


class ImageEncodingError(ValueError):
    """An Image message has an unsupported encoding or inconsistent size fields."""


def image_to_numpy(msg: Any) -> np.ndarray:
    """sensor_msgs/Image to an array (H, W) or (H, W, C) in native byte order.

    Raises
    ------
    ImageEncodingError
        Unsupported encoding, or ``step``/``data`` too short for ``width`` x ``height``.
    """
    if msg.encoding not in ENCODINGS:
        raise ImageEncodingError(f"image encoding '{msg.encoding}' is not supported; "
                                 f"use one of {', '.join(ENCODINGS)}")
    dtype, channels = ENCODINGS[msg.encoding]
    itemsize = np.dtype(dtype).itemsize
    row_bytes = msg.width * channels * itemsize
    if msg.height == 0 or msg.width == 0:
        raise ImageEncodingError(f"image is empty ({msg.width}x{msg.height})")
    if msg.step < row_bytes:
        raise ImageEncodingError(f"image step {msg.step} < width {msg.width} x {channels} x {itemsize} bytes")
    data = msg.data if isinstance(msg.data, (bytes, bytearray)) else bytes(msg.data)
    if len(data) < msg.step * msg.height:
        raise ImageEncodingError(f"image data has {len(data)} bytes, needs step {msg.step} x "
                                 f"height {msg.height}")
    rows = np.frombuffer(data, dtype=np.uint8, count=msg.step * msg.height).reshape(msg.height, msg.step)
    pixels = rows[:, :row_bytes]
    order = ">" if msg.is_bigendian else "<"
    typed = np.ascontiguousarray(pixels).view(np.dtype(dtype).newbyteorder(order))
    array = typed.astype(np.dtype(dtype).newbyteorder("="), copy=False)
    shape = (msg.height, msg.width) if channels == 1 else (msg.height, msg.width, channels)
    return array.reshape(shape)


def image_to_rgb(msg: Any) -> np.ndarray:
    """A colour (or mono8) Image to contiguous (H, W, 3) uint8 RGB."""
    if msg.encoding not in COLOUR_ENCODINGS:
        raise ImageEncodingError(f"colour image encoding '{msg.encoding}' is not supported; "
                                 f"use one of {', '.join(COLOUR_ENCODINGS)}")
    array = image_to_numpy(msg)
    if msg.encoding == "mono8":
        return np.repeat(array[:, :, None], 3, axis=2)
    if msg.encoding in ("bgr8", "bgra8"):
        return np.ascontiguousarray(array[:, :, 2::-1])
    return np.ascontiguousarray(array[:, :, :3])


def image_to_depth(msg: Any) -> np.ndarray:
    """A depth Image (16UC1 mm or 32FC1 m) to its array (uint16 or float32), unscaled."""
    if msg.encoding not in DEPTH_ENCODINGS:
        raise ImageEncodingError(f"depth image encoding '{msg.encoding}' is not supported; "
                                 f"use one of {', '.join(DEPTH_ENCODINGS)}")
    return image_to_numpy(msg)


def numpy_to_image(array: np.ndarray, encoding: str, frame_id: str = "", stamp: Any = None) -> Any:
    """Array to sensor_msgs/Image (little-endian, dense rows)."""
    from sensor_msgs.msg import Image

    if encoding not in ENCODINGS:
        raise ImageEncodingError(f"image encoding '{encoding}' is not supported; "
                                 f"use one of {', '.join(ENCODINGS)}")
    dtype, channels = ENCODINGS[encoding]
    array = np.asarray(array)
    expected_ndim = 2 if channels == 1 else 3
    if array.ndim != expected_ndim or (channels > 1 and array.shape[2] != channels):
        raise ImageEncodingError(f"array of shape {array.shape} does not fit encoding {encoding}")
    array = np.ascontiguousarray(array, dtype=np.dtype(dtype).newbyteorder("<"))
    msg = Image()
    if stamp is not None:
        msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = int(array.shape[0]), int(array.shape[1])
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = int(array.strides[0])
    msg.data = array.tobytes()
    return msg


def camera_info_to_intrinsics(msg: Any) -> Intrinsics:
    """CameraInfo to :class:`Intrinsics` (raises ``IntrinsicsError`` for an uncalibrated K)."""
    return Intrinsics.from_k(msg.K, msg.width, msg.height, msg.D, msg.distortion_model)


def detections_to_msg(batch: DetectionBatch, stamp: Any) -> Any:
    """DetectionBatch to human_tracker/Detections; ``stamp`` is a rospy.Time (the measurement time)."""
    from geometry_msgs.msg import Point
    from human_tracker.msg import Detection as DetectionMsg, Detections

    msg = Detections()
    msg.header.stamp = stamp
    msg.header.frame_id = batch.frame_id
    msg.coverage = Detections.COVERAGE_FULL if batch.complete else Detections.COVERAGE_PARTIAL
    for det in batch.detections:
        out = DetectionMsg()
        out.position = Point(*(float(c) for c in det.position))
        out.covariance = [float(c) for c in det.covariance.reshape(4)]
        out.confidence = float(det.confidence)
        out.source = int(det.source)
        msg.detections.append(out)
    return msg

