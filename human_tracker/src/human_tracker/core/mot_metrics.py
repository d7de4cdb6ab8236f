"""CLEAR-MOT scores of tracks against ground truth (py-motmetrics) plus detection precision/recall.

A track and a true person match when they are at most ``match_distance`` apart (default 0.3 m) in
the ground plane; motmetrics' CLEAR-MOT matching keeps last frame's pairs when still inside that
distance, counts identity switches, and gives MOTA, MOTP (mean matched distance, m), precision
(matches / tracks reported) and recall (matches / true people). The position RMSE of the matched
pairs is added for comparing fused, LiDAR-only and camera-only tracking.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Dict, Sequence

import numpy as np

_METRICS = ["mota", "motp", "num_switches", "precision", "recall", "num_frames", "num_objects",
            "num_matches", "num_false_positives", "num_misses"]


@dataclass(frozen=True)
class MotSummary:
    """Scores of one evaluated run.

    Attributes
    ----------
    mota : float
        1 - (misses + false positives + switches) / true objects (can be negative).
    motp : float
        Mean distance of matched pairs, m.
    id_switches : int
    precision, recall : float
        Detection precision and recall at ``match_distance``, 0..1.
    rmse : float
        Root mean square distance of matched pairs, m.
    num_frames, num_objects, num_matches, num_false_positives, num_misses : int
        Ground-truth frames, true person instances, matches, unmatched tracks, unmatched people.
    """

    mota: float
    motp: float
    id_switches: int
    precision: float
    recall: float
    rmse: float
    num_frames: int
    num_objects: int
    num_matches: int
    num_false_positives: int
    num_misses: int


class MotEvaluator:
    """Accumulates frames of (ground truth, tracks) and scores them.

    Parameters
    ----------
    match_distance : float
        Largest distance at which a track may match a true person, m.
    """

    def __init__(self, match_distance: float = 0.3) -> None:
        if not match_distance > 0:
            raise ValueError(f"match_distance must be > 0, got {match_distance}")
        import motmetrics  # deferred: importing pandas costs ~0.5 s, only evaluators need it
        self.match_distance = float(match_distance)
        self._mm = motmetrics
        self._acc = motmetrics.MOTAccumulator(auto_id=True)
        self._frames = 0

    def add_frame(self, gt_ids: Sequence[int], gt_xy: np.ndarray, track_ids: Sequence[int],
                  track_xy: np.ndarray) -> None:
        """Add one ground-truth instant.

        Parameters
        ----------
        gt_ids : sequence of int
            True person ids.
        gt_xy : np.ndarray, shape (G, 2)
            True positions, m, same frame as ``track_xy``.
        track_ids : sequence of int
            Ids of the reported tracks at the same instant.
        track_xy : np.ndarray, shape (T, 2)
            Track positions, m.
        """
        gt_xy = np.asarray(gt_xy, dtype=float).reshape(-1, 2)
        track_xy = np.asarray(track_xy, dtype=float).reshape(-1, 2)
        dist = np.linalg.norm(gt_xy[:, None, :] - track_xy[None, :, :], axis=2)
        dist[~(dist <= self.match_distance)] = np.nan        # also NaN positions: never a match
        self._acc.update(list(gt_ids), list(track_ids), dist)
        self._frames += 1

    def summary(self) -> MotSummary:
        """Scores over all frames so far (NaN ratios when there was nothing to score)."""
        if self._frames == 0:
            nan = float("nan")
            return MotSummary(nan, nan, 0, nan, nan, nan, 0, 0, 0, 0, 0)
        s = self._mm.metrics.create().compute(self._acc, metrics=_METRICS, name="run").iloc[0]
        events = self._acc.mot_events
        d = events.loc[events["Type"].isin(["MATCH", "SWITCH"]), "D"].to_numpy(dtype=float)
        return MotSummary(
            mota=float(s["mota"]), motp=float(s["motp"]), id_switches=int(s["num_switches"]),
            precision=float(s["precision"]), recall=float(s["recall"]),
            rmse=float(math.sqrt(np.mean(d ** 2))) if d.size else float("nan"),
            num_frames=int(s["num_frames"]), num_objects=int(s["num_objects"]),
            num_matches=int(s["num_matches"]), num_false_positives=int(s["num_false_positives"]),
            num_misses=int(s["num_misses"]))


def matched_distances(evaluator: "MotEvaluator") -> Dict[tuple, float]:
    """Distance of every matched (frame index, true id) pair of ``evaluator``, m.

    Frames are numbered in the order they were added, so two evaluators fed the same ground-truth
    frames give comparable keys (e.g. to score runs on the pairs all of them matched).
    """
    events = evaluator._acc.mot_events
    if events is None or not len(events):
        return {}
    matched = events[events["Type"].isin(["MATCH", "SWITCH"])]
    frames = matched.index.get_level_values(0)
    return {(int(f), int(o)): float(d) for f, o, d in zip(frames, matched["OId"], matched["D"])}


def markdown_table(rows: Dict[str, MotSummary]) -> str:
    """Markdown table with one row per named run."""
    names = [f.name for f in fields(MotSummary)]
    lines = ["| run | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for run, summary in rows.items():
        cells = []
        for name in names:
            value = getattr(summary, name)
            cells.append(f"{value:.3f}" if isinstance(value, float) else str(value))
        lines.append(f"| {run} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
