"""Files a real robot's launch needs: the camera-LiDAR calibration YAML and a map_server map.

* :func:`calibration_transform` reads the YAML written by human_tracker's ``calibrate_camera_lidar``
  (``parent_frame``, ``child_frame``, ``translation_m: {x, y, z}``, ``rotation_rad: {yaw, pitch,
  roll}``).
* :func:`load_map` reads a map_server map YAML (``image``, ``resolution``, ``origin``, ``negate``,
  ``occupied_thresh``, ``free_thresh``) and its image into occupancy values (0 free, 100 occupied,
  -1 unknown), row 0 = the bottom of the image (the OccupancyGrid convention). Debian has no
  map_server, so the robot launch publishes the map itself.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Tuple, Union

import numpy as np

from social_common.params import ParameterError
from social_common.yaml_files import read_yaml_mapping


def _number(data: Dict[str, Any], key: str, path: Union[str, Path]) -> float:
    value = data.get(key)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ParameterError(f"{path}: {key}: expected a finite number, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class StaticTransform:
    """A static transform: child frame pose in the parent frame (m, rad)."""

    parent_frame: str
    child_frame: str
    translation: Tuple[float, float, float]
    yaw: float
    pitch: float
    roll: float


def calibration_transform(path: Union[str, Path]) -> StaticTransform:
    """The camera pose from a calibration YAML; raises ParameterError naming file and key."""
    data = read_yaml_mapping(path, "the camera-LiDAR calibration")
    for key in ("parent_frame", "child_frame"):
        if not isinstance(data.get(key), str) or not data[key]:
            raise ParameterError(f"{path}: {key}: expected a frame name, got {data.get(key)!r}")
    for key in ("translation_m", "rotation_rad"):
        if not isinstance(data.get(key), dict):
            raise ParameterError(f"{path}: {key}: expected a mapping")
    t = data["translation_m"]
    r = data["rotation_rad"]
    return StaticTransform(
        data["parent_frame"], data["child_frame"],
        tuple(_number(t, k, f"{path}: translation_m") for k in "xyz"),
        *(_number(r, k, f"{path}: rotation_rad") for k in ("yaw", "pitch", "roll")))


@dataclass(frozen=True)
class OccupancyMap:
    """Occupancy values (int8, rows from the bottom), resolution (m/cell), origin (x, y, yaw) in map."""

    data: np.ndarray
    resolution: float
    origin: Tuple[float, float, float]


def load_map(path: Union[str, Path]) -> OccupancyMap:
    """A map_server map (trinary interpretation, as map_server's default mode)."""
    import cv2  # imported here: only this function needs it

    path = Path(path)
    data = read_yaml_mapping(path, "the map YAML")
    image_name = data.get("image")
    if not isinstance(image_name, str):
        raise ParameterError(f"{path}: image: expected a file name, got {image_name!r}")
    resolution = _number(data, "resolution", path)
    if resolution <= 0.0:
        raise ParameterError(f"{path}: resolution: must be > 0 m/cell, got {resolution}")
    origin = data.get("origin", [0.0, 0.0, 0.0])
    if not (isinstance(origin, list) and len(origin) == 3 and all(isinstance(v, (int, float)) for v in origin)):
        raise ParameterError(f"{path}: origin: expected [x, y, yaw], got {origin!r}")
    occupied = float(data.get("occupied_thresh", 0.65))
    free = float(data.get("free_thresh", 0.196))
    image_path = Path(image_name) if Path(image_name).is_absolute() else path.parent / image_name
    image = cv2.imread(str(image_path), cv2.IMREAD_GRAYSCALE)
    if image is None:
        raise ParameterError(f"{path}: image: cannot read {image_path}")
    shade = image.astype(float) / 255.0
    p = shade if data.get("negate", 0) else 1.0 - shade
    values = np.full(image.shape, -1, dtype=np.int8)
    values[p > occupied] = 100
    values[p < free] = 0
    return OccupancyMap(np.ascontiguousarray(values[::-1]), resolution, tuple(float(v) for v in origin))
