"""Suite definitions: which generated scenario categories, how many worlds each, which seed.

A suite YAML (``social_eval/suites/*.yaml``)::

    name: quick
    description: free text
    seed: 2026                 # generation seed: world k of category c is social_sim's
                               # generate_scenario(c, <seed-derived>) (see scenario_generator)
    categories:                # category -> number of worlds (each world runs once per variant)
      crossing: 4
      head_on: 4
    variants: [social, ablation]
    real_time_factor: 2.0      # simulated s per wall s of every episode
    use_tracker: true          # false: the layer draws ground-truth people

Episodes = worlds x variants. Unknown keys and categories are refused with the key named.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Sequence, Tuple, Union

from social_common.params import ParameterError
from social_common.yaml_files import read_yaml

VARIANTS = ("social", "ablation")
_KEYS = {"name", "description", "seed", "categories", "variants", "real_time_factor", "use_tracker"}


@dataclass(frozen=True)
class SuiteDefinition:
    """A parsed suite YAML (see the module docstring)."""

    name: str
    seed: int
    categories: Dict[str, int]
    description: str = ""
    variants: Tuple[str, ...] = VARIANTS
    real_time_factor: float = 2.0
    use_tracker: bool = True
    source: str = field(default="", compare=False)

    @property
    def worlds(self) -> int:
        return sum(self.categories.values())

    @property
    def episodes(self) -> int:
        return self.worlds * len(self.variants)


def suite_from_mapping(data: object, known_categories: Sequence[str], source: str = "<suite>") -> SuiteDefinition:
    """Validate a suite mapping; raises ParameterError naming ``source`` and the key."""
    if not isinstance(data, dict):
        raise ParameterError(f"{source}: expected a mapping")
    unknown = set(data) - _KEYS
    if unknown:
        raise ParameterError(f"{source}: unknown key(s) {', '.join(sorted(unknown))}; known: {', '.join(sorted(_KEYS))}")
    for key in ("name", "seed", "categories"):
        if key not in data:
            raise ParameterError(f"{source}: {key}: required")
    seed = data["seed"]
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise ParameterError(f"{source}: seed: must be an int >= 0, got {seed!r}")
    categories = data["categories"]
    if not isinstance(categories, dict) or not categories:
        raise ParameterError(f"{source}: categories: must be a non-empty mapping category -> count")
    for name, count in categories.items():
        if name not in known_categories:
            raise ParameterError(f"{source}: categories.{name}: unknown category; known: {', '.join(known_categories)}")
        if not isinstance(count, int) or isinstance(count, bool) or count < 1:
            raise ParameterError(f"{source}: categories.{name}: must be an int >= 1, got {count!r}")
    variants = tuple(data.get("variants", VARIANTS))
    if not variants or any(v not in VARIANTS for v in variants) or len(set(variants)) != len(variants):
        raise ParameterError(f"{source}: variants: must be a non-empty subset of {list(VARIANTS)}, got {list(variants)}")
    rtf = data.get("real_time_factor", 2.0)
    if not isinstance(rtf, (int, float)) or isinstance(rtf, bool) or not math.isfinite(rtf) or rtf <= 0.0:
        raise ParameterError(f"{source}: real_time_factor: must be > 0, got {rtf!r}")
    use_tracker = data.get("use_tracker", True)
    if not isinstance(use_tracker, bool):
        raise ParameterError(f"{source}: use_tracker: must be true or false, got {use_tracker!r}")
    return SuiteDefinition(name=str(data["name"]), seed=seed, categories={str(k): int(v) for k, v in categories.items()},
                           description=str(data.get("description", "")), variants=variants,
                           real_time_factor=float(rtf), use_tracker=use_tracker, source=source)


def load_suite(path: Union[str, Path], known_categories: Sequence[str]) -> SuiteDefinition:
    """Read a suite YAML; raises ParameterError naming the file (and the key)."""
    return suite_from_mapping(read_yaml(path, "the suite"), known_categories, str(path))
