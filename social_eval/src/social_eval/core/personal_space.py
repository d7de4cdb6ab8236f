"""Personal-space cost model: a numpy port of social_layer's ``core::personalSpaceCost``.

The formula (social_layer/src/core/personal_space.cpp, the README's "Personal space"): a person at p
with velocity u, speed s = |u|, heading theta = atan2(u_y, u_x); for a point q,
d_f = (q - p) . (cos theta, sin theta) and d_s = (q - p) . (-sin theta, cos theta);

* standing (s < static_speed_threshold): f = exp(-|q - p|^2 / (2 sigma_static^2));
* walking: sigma_h = max(velocity_scale * s, sigma_min), sigma_s = side_ratio * sigma_h,
  sigma_r = rear_ratio * sigma_h, f = exp(-(d_f^2 / (2 sigma_f^2) + d_s^2 / (2 sigma_s^2))) with
  sigma_f = sigma_h in front (d_f >= 0) and sigma_r behind;
* cost = floor(amplitude * f + 0.5) where that is >= cutoff, else 0; |q - p| <= body_radius gives 254.

The evaluation uses the parameters the costmaps use (config/social_layer.yaml), so "intrusion" means
"where the robot's own social layer would have put a cost of at least the threshold".
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Mapping, Union

import numpy as np

from social_common.params import ParameterError, from_mapping, require
from social_common.yaml_files import read_yaml_mapping

#: costmap_2d's lethal cost, written inside a person's body radius.
LETHAL_COST = 254
#: Keys of config/social_layer.yaml that configure the layer's ROS glue (input handling and plausibility
#: limits), not the cost model.
LAYER_ONLY_KEYS = ("enabled", "people_topic", "keep_time", "max_person_range", "max_person_speed",
                   "draw_moving_people")


#: The social layer's parameter file: the costmaps load it, and it gives this model its defaults.
LAYER_CONFIG = Path(__file__).resolve().parents[4] / "config" / "social_layer.yaml"
#: The cost-model keys (the fields of :class:`PersonalSpaceParams`).
MODEL_KEYS = ("amplitude", "cutoff", "sigma_static", "static_speed_threshold", "velocity_scale",
              "sigma_min", "side_ratio", "rear_ratio", "body_radius")


def _layer_defaults(path: Path) -> Dict[str, float]:
    """The cost-model values of the layer file ``path``; raises ParameterError naming a missing one."""
    data = read_yaml_mapping(path, "personal-space parameters")
    missing = [k for k in MODEL_KEYS if k not in data]
    if missing:
        raise ParameterError(f"{path}: missing personal-space parameter(s) {', '.join(missing)}")
    for key in MODEL_KEYS:
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParameterError(f"{path}: {key} must be a number, got {value!r}")
    return {k: float(data[k]) for k in MODEL_KEYS}


_DEFAULTS = _layer_defaults(LAYER_CONFIG)


@dataclass(frozen=True)
class PersonalSpaceParams:
    """Parameters of the personal-space model; mirrors ``core::PersonalSpaceParams`` (C++).

    Attributes are in the units of config/social_layer.yaml: costs 0..254, sigmas in m (standard
    deviations), speeds in m/s, ``velocity_scale`` in s. The defaults are that file's values
    (:data:`LAYER_CONFIG`, read once at import), the file the costmaps load: the numbers are written
    once, in the YAML.
    """

    amplitude: float = _DEFAULTS["amplitude"]
    cutoff: float = _DEFAULTS["cutoff"]
    sigma_static: float = _DEFAULTS["sigma_static"]
    static_speed_threshold: float = _DEFAULTS["static_speed_threshold"]
    velocity_scale: float = _DEFAULTS["velocity_scale"]
    sigma_min: float = _DEFAULTS["sigma_min"]
    side_ratio: float = _DEFAULTS["side_ratio"]
    rear_ratio: float = _DEFAULTS["rear_ratio"]
    body_radius: float = _DEFAULTS["body_radius"]

    def validate(self) -> None:
        """Same ranges as the C++ ``validate()``; raises ParameterError naming the key."""
        require(0.0 < self.amplitude <= 252.0, "amplitude", f"must be in (0, 252], got {self.amplitude}")
        require(1.0 <= self.cutoff <= self.amplitude, "cutoff", f"must be in [1, amplitude], got {self.cutoff}")
        for name in ("sigma_static", "velocity_scale", "sigma_min", "side_ratio", "rear_ratio"):
            value = getattr(self, name)
            require(math.isfinite(value) and value > 0.0, name, f"must be > 0, got {value}")
        for name in ("static_speed_threshold", "body_radius"):
            value = getattr(self, name)
            require(math.isfinite(value) and value >= 0.0, name, f"must be >= 0, got {value}")


def params_from_layer_config(mapping: Mapping[str, Any], context: str = "social_layer") -> PersonalSpaceParams:
    """Model parameters from a social-layer parameter mapping (the layer-only keys are ignored)."""
    model = {k: v for k, v in dict(mapping or {}).items() if k not in LAYER_ONLY_KEYS}
    return from_mapping(PersonalSpaceParams, model, context)


def load_personal_space_params(path: Union[str, Path]) -> PersonalSpaceParams:
    """Read config/social_layer.yaml (or a file of the same schema).

    Raises
    ------
    ParameterError
        The file is missing, not a mapping, or holds an unknown / out-of-range key (named).
    """
    data = read_yaml_mapping(path, "personal-space parameters")
    return params_from_layer_config(data, str(path))


def personal_space_value(params: PersonalSpaceParams, person_xy: np.ndarray, person_v: np.ndarray,
                         query_xy: np.ndarray) -> np.ndarray:
    """Gaussian value f in (0, 1] of one person's personal space at the query points.

    Parameters
    ----------
    params : PersonalSpaceParams
    person_xy, person_v : array_like, shape (2,)
        Person position (m) and velocity (m/s), same frame as ``query_xy``.
    query_xy : array_like, shape (..., 2)
        Points, m.

    Returns
    -------
    np.ndarray, shape (...)
    """
    p = np.asarray(person_xy, dtype=float)
    v = np.asarray(person_v, dtype=float)
    q = np.asarray(query_xy, dtype=float)
    dx, dy = q[..., 0] - p[0], q[..., 1] - p[1]
    speed = math.hypot(v[0], v[1])
    if speed < params.static_speed_threshold:
        return np.exp(-(dx * dx + dy * dy) / (2.0 * params.sigma_static ** 2))
    heading = math.atan2(v[1], v[0])
    c, s = math.cos(heading), math.sin(heading)
    d_f = c * dx + s * dy
    d_s = -s * dx + c * dy
    sigma_h = max(params.velocity_scale * speed, params.sigma_min)
    sigma_f = np.where(d_f >= 0.0, sigma_h, params.rear_ratio * sigma_h)
    sigma_s = params.side_ratio * sigma_h
    return np.exp(-(d_f * d_f / (2.0 * sigma_f * sigma_f) + d_s * d_s / (2.0 * sigma_s * sigma_s)))


def personal_space_cost(params: PersonalSpaceParams, person_xy: np.ndarray, person_v: np.ndarray,
                        query_xy: np.ndarray) -> np.ndarray:
    """Cost (0..254) of one person's personal space at the query points, exactly as the C++ layer.

    Non-finite person states give 0 everywhere (the layer skips them too).

    Returns
    -------
    np.ndarray of int, shape (...)
    """
    q = np.asarray(query_xy, dtype=float)
    p = np.asarray(person_xy, dtype=float)
    v = np.asarray(person_v, dtype=float)
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(v))):
        return np.zeros(q.shape[:-1], dtype=int)
    f = personal_space_value(params, p, v, q)
    cost = np.floor(params.amplitude * f + 0.5)
    cost = np.where(cost >= params.cutoff, cost, 0.0).astype(int)
    d2 = (q[..., 0] - p[0]) ** 2 + (q[..., 1] - p[1]) ** 2
    return np.where(d2 <= params.body_radius ** 2, LETHAL_COST, cost)


def max_personal_space_cost(params: PersonalSpaceParams, people_xy: np.ndarray, people_v: np.ndarray,
                            query_xy: np.ndarray) -> np.ndarray:
    """Highest cost over several people (the layer combines with max); NaN rows are absent people.

    Parameters
    ----------
    people_xy, people_v : array_like, shape (P, 2)
    query_xy : array_like, shape (..., 2)
    """
    q = np.asarray(query_xy, dtype=float)
    out = np.zeros(q.shape[:-1], dtype=int)
    for xy, v in zip(np.asarray(people_xy, dtype=float).reshape(-1, 2),
                     np.asarray(people_v, dtype=float).reshape(-1, 2)):
        out = np.maximum(out, personal_space_cost(params, xy, v, q))
    return out


#: Directions of the polar contour trace.
CONTOUR_RAYS = 72
#: Radial step of the contour trace, m.
RADIAL_STEP = 0.02
#: Farthest contour radius traced, m.
MAX_RADIUS = 6.0


def contour_polygon(space: PersonalSpaceParams, xy: np.ndarray, v: np.ndarray, level: float) -> np.ndarray:
    """Closed polygon (K + 1, 2) where the cost falls below ``level`` along rays from the person (m)."""
    angles = np.linspace(0.0, 2.0 * math.pi, CONTOUR_RAYS, endpoint=False)
    radii = np.arange(RADIAL_STEP, MAX_RADIUS, RADIAL_STEP)
    rays = np.stack([np.cos(angles)[:, None] * radii, np.sin(angles)[:, None] * radii], axis=-1) + xy
    cost = personal_space_cost(space, xy, v, rays)  # (rays, radii)
    inside = cost >= level
    # Last radius still inside along each ray (the cost decreases monotonically along a ray).
    last = np.where(inside.any(axis=1), inside.shape[1] - 1 - np.argmax(inside[:, ::-1], axis=1), 0)
    r = radii[last] * inside.any(axis=1)
    poly = np.stack([xy[0] + r * np.cos(angles), xy[1] + r * np.sin(angles)], axis=1)
    return np.vstack([poly, poly[:1]])
