"""Parameters of the leg detector (clustering, classification, pairing); mirrored by config/leg_detector.yaml."""
from __future__ import annotations

import math
from dataclasses import dataclass

from social_common.params import require


@dataclass(frozen=True)
class LegDetectorParams:
    """Leg detector parameters; see ``config/leg_detector.yaml`` for each key's meaning and range.

    Attributes
    ----------
    cluster_distance : float
        m; consecutive valid points farther apart than this start a new cluster.
    min_points_per_cluster : int
        Clusters with fewer points are ignored (>= 3, the features need three points).
    max_detect_distance : float
        m; clusters whose median is farther from the laser are not classified.
    leg_probability_threshold : float
        A cluster is a leg when the classifier's probability is at least this.
    max_leg_pair_distance : float
        m; two legs whose centres are at most this far apart form one person.
    lone_leg_confidence_scale : float
        A person seen as a single leg gets confidence = leg probability * this.
    publish_lone_legs : bool
        Whether a leg without a partner is reported as a person at all.
    lone_leg_probability_threshold : float
        A leg without a partner is reported only when its probability is at least this.
    position_std_floor : float
        m; standard deviation added isotropically to every detection's covariance.
    lone_leg_position_std : float
        m; extra isotropic standard deviation of a lone-leg person (the body centre is beside it).
    lone_leg_track_memory : float
        s; a lone leg below ``lone_leg_probability_threshold`` is reported when a confident person
        (a pair, or a lone leg at that threshold) was reported near it this recently; 0 = never.
    lone_leg_track_radius : float
        m; how near "near" is for ``lone_leg_track_memory``.
    model_path : str
        ONNX leg classifier; empty means the package's ``models/leg_classifier.onnx``.
    inference_threads : int
        onnxruntime intra-op threads.
    """

    cluster_distance: float = 0.13
    min_points_per_cluster: int = 3
    max_detect_distance: float = 8.0
    leg_probability_threshold: float = 0.433
    max_leg_pair_distance: float = 0.8
    lone_leg_confidence_scale: float = 0.5
    publish_lone_legs: bool = True
    lone_leg_probability_threshold: float = 0.98
    position_std_floor: float = 0.05
    lone_leg_position_std: float = 0.15
    lone_leg_track_memory: float = 2.0
    lone_leg_track_radius: float = 0.5
    model_path: str = ""
    inference_threads: int = 1

    def validate(self) -> None:
        """Raise :class:`~social_common.params.ParameterError` naming the first bad key."""
        def positive(name: str) -> None:
            value = getattr(self, name)
            require(math.isfinite(value) and value > 0, name, f"must be a finite number > 0, got {value}")

        def unit_interval(name: str, allow_zero: bool) -> None:
            value = getattr(self, name)
            low_ok = value >= 0 if allow_zero else value > 0
            require(math.isfinite(value) and low_ok and value <= 1, name,
                    f"must be in {'[0' if allow_zero else '(0'}, 1], got {value}")

        positive("cluster_distance")
        require(isinstance(self.min_points_per_cluster, int) and self.min_points_per_cluster >= 3,
                "min_points_per_cluster", f"must be an integer >= 3, got {self.min_points_per_cluster}")
        positive("max_detect_distance")
        unit_interval("leg_probability_threshold", allow_zero=True)
        positive("max_leg_pair_distance")
        unit_interval("lone_leg_confidence_scale", allow_zero=False)
        require(isinstance(self.publish_lone_legs, bool), "publish_lone_legs",
                f"must be a bool, got {self.publish_lone_legs!r}")
        unit_interval("lone_leg_probability_threshold", allow_zero=True)
        positive("position_std_floor")
        require(math.isfinite(self.lone_leg_position_std) and self.lone_leg_position_std >= 0,
                "lone_leg_position_std", f"must be a finite number >= 0, got {self.lone_leg_position_std}")
        require(math.isfinite(self.lone_leg_track_memory) and self.lone_leg_track_memory >= 0,
                "lone_leg_track_memory", f"must be a finite number >= 0 (s), got {self.lone_leg_track_memory}")
        positive("lone_leg_track_radius")
        require(isinstance(self.model_path, str), "model_path",
                f"must be a string (file path), got {self.model_path!r}")
        require(isinstance(self.inference_threads, int) and 1 <= self.inference_threads <= 16,
                "inference_threads", f"must be an integer in [1, 16], got {self.inference_threads}")


#: The detector's defaults: the one source of the clustering (``cluster_distance``,
#: ``min_points_per_cluster``) the training data, the dataset tools and :func:`cluster_scan` default to.
LEG_DEFAULTS = LegDetectorParams()
