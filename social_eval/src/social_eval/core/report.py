"""Evaluation report: per-(scenario, variant) summary as a markdown table and everything as JSON."""
from __future__ import annotations

import json
import math
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, Iterable, List, Sequence, Tuple, Union

import numpy as np

from social_eval.core.metrics import (OUTCOME_COLLISION, OUTCOME_SUCCESS, EpisodeMetrics)


@dataclass(frozen=True)
class Summary:
    """Aggregate of the episodes of one scenario and variant (means over episodes).

    ``time_to_goal`` is the mean over successful episodes only; ``min_person_distance`` is also given
    as the worst (smallest) episode.
    """

    scenario: str
    social: bool
    episodes: int
    successes: int
    collisions: int
    other_failures: int
    time_to_goal: float
    path_length: float
    min_person_distance: float
    worst_min_person_distance: float
    intrusion_time: float
    discomfort_frequency: float
    linear_jerk_rms: float
    angular_jerk_rms: float
    omega_sign_flips: float
    cycle_time_median_ms: float
    cycle_time_p95_ms: float
    real_time_factor: float


def _mean(values: Iterable[float]) -> float:
    finite = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(finite)) if finite else float("nan")


def summarise(metrics: Sequence[EpisodeMetrics]) -> List[Summary]:
    """One :class:`Summary` per (scenario, social), in first-seen scenario order, social first."""
    groups: "OrderedDict[Tuple[str, bool], List[EpisodeMetrics]]" = OrderedDict()
    for m in metrics:
        groups.setdefault((m.scenario, m.social), []).append(m)
    scenarios = list(dict.fromkeys(m.scenario for m in metrics))
    order = sorted(groups, key=lambda key: (scenarios.index(key[0]), not key[1]))
    out = []
    for scenario, social in order:
        ms = groups[(scenario, social)]
        successes = sum(m.outcome == OUTCOME_SUCCESS for m in ms)
        collisions = sum(m.outcome == OUTCOME_COLLISION for m in ms)
        distances = [m.min_person_distance for m in ms if math.isfinite(m.min_person_distance)]
        out.append(Summary(
            scenario=scenario, social=social, episodes=len(ms), successes=successes, collisions=collisions,
            other_failures=len(ms) - successes - collisions,
            time_to_goal=_mean(m.time_to_goal for m in ms if m.outcome == OUTCOME_SUCCESS),
            path_length=_mean(m.path_length for m in ms),
            min_person_distance=_mean(distances),
            worst_min_person_distance=float(min(distances)) if distances else float("nan"),
            intrusion_time=_mean(m.intrusion_time for m in ms),
            discomfort_frequency=_mean(m.discomfort_frequency for m in ms),
            linear_jerk_rms=_mean(m.linear_jerk_rms for m in ms),
            angular_jerk_rms=_mean(m.angular_jerk_rms for m in ms),
            omega_sign_flips=_mean(float(m.omega_sign_flips) for m in ms),
            cycle_time_median_ms=_mean(m.cycle_time_median_ms for m in ms),
            cycle_time_p95_ms=_mean(m.cycle_time_p95_ms for m in ms),
            real_time_factor=_mean(m.real_time_factor for m in ms)))
    return out


def _fmt(value: float, digits: int = 2) -> str:
    return "—" if value is None or not math.isfinite(value) else f"{value:.{digits}f}"


#: (header, how to format a Summary) for the markdown table.
COLUMNS = (
    ("scenario", lambda s: s.scenario),
    ("social layer", lambda s: "on" if s.social else "off"),
    ("success", lambda s: f"{s.successes}/{s.episodes}"),
    ("collision", lambda s: f"{s.collisions}/{s.episodes}"),
    ("time to goal (s)", lambda s: _fmt(s.time_to_goal, 1)),
    ("path (m)", lambda s: _fmt(s.path_length, 2)),
    ("min dist (m) mean / worst", lambda s: f"{_fmt(s.min_person_distance)} / {_fmt(s.worst_min_person_distance)}"),
    ("intrusion (s)", lambda s: _fmt(s.intrusion_time, 2)),
    ("discomfort (%)", lambda s: _fmt(100.0 * s.discomfort_frequency, 1)),
    ("jerk v (m/s³)", lambda s: _fmt(s.linear_jerk_rms, 1)),
    ("jerk ω (rad/s³)", lambda s: _fmt(s.angular_jerk_rms, 1)),
    ("ω flips", lambda s: _fmt(s.omega_sign_flips, 1)),
    ("cycle ms median / p95", lambda s: f"{_fmt(s.cycle_time_median_ms)} / {_fmt(s.cycle_time_p95_ms)}"),
    ("RTF", lambda s: _fmt(s.real_time_factor, 2)),
)


def markdown_table(summaries: Sequence[Summary]) -> str:
    """The summary as a markdown table (one row per scenario and variant)."""
    lines = ["| " + " | ".join(h for h, _ in COLUMNS) + " |",
             "|" + "|".join("---" for _ in COLUMNS) + "|"]
    for s in summaries:
        lines.append("| " + " | ".join(f(s) for _, f in COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def _json_safe(value: Any) -> Any:
    """NaN/inf to None (JSON has no NaN); recurse into containers."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.generic):
        return _json_safe(value.item())
    return value


def write_report(directory: Union[str, Path], metrics: Sequence[EpisodeMetrics],
                 meta: Dict[str, Any]) -> Tuple[Path, Path, str]:
    """Write ``results.json`` and ``table.md`` into ``directory``; returns (json path, md path, table)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    summaries = summarise(metrics)
    table = markdown_table(summaries)
    document = {"meta": meta, "summary": [s.__dict__ for s in summaries],
                "episodes": [m.to_dict() for m in metrics]}
    json_path = directory / "results.json"
    json_path.write_text(json.dumps(_json_safe(document), indent=2) + "\n", encoding="utf-8")
    md_path = directory / "table.md"
    md_path.write_text(table, encoding="utf-8")
    return json_path, md_path, table
