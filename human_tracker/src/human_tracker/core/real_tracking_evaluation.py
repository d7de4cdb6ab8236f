"""Tracking judged on the real recordings: leg detector + the fusion tracker replayed scan by scan
(ROS-free core of ``scripts/evaluate_tracking_real``).

The recordings carry no odometry or TF, so tracking runs in the laser frame (a moving robot makes
static objects move in it: that is part of what the tracker must survive). Per recording:

- labelled scans (positive recordings) from ``warmup`` s after the first scan on: *tracked* when
  every labelled person (:func:`~human_tracker.core.person_recall.labelled_people`) has a confirmed
  track within ``radius`` of its leg segment;
- ID switches: the confirmed track matched to the (first) labelled person changes id between two
  labelled scans in which it is matched; as in CLEAR-MOT the previous match is kept while it is
  still within ``radius`` (the positive recordings show one walking person; with two labelled
  people the one nearest the previous match is followed);
- false confirmed tracks: a confirmed track that lies within ``radius`` of a labelled person in
  fewer than half of the labelled scans in which it is reported (on the empty-room recording every
  confirmed track), counted once per track id and given per minute of recording.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from human_tracker.core.leg_detector import Scan
from human_tracker.core.person_recall import labelled_people, point_segment_distance
from human_tracker.core.tracker import Tracker
from human_tracker.core.tracker_params import TrackerParams
from human_tracker.core.types import SOURCE_LIDAR, Detection, DetectionBatch

#: A false confirmed track is on a labelled person in fewer than this fraction of its labelled scans.
TRUE_TRACK_FRACTION = 0.5


@dataclass(frozen=True)
class TrackingScores:
    """Tracking figures of one recording (see the module docstring).

    Attributes
    ----------
    recording : str
    duration : float
        s from the first to the last scan.
    scored_scans : int
        Labelled scans after the warm-up (0 on the empty-room recording).
    tracked_scans : int
    id_switches : int
    confirmed_tracks : int
        Distinct confirmed track ids.
    false_tracks : int
    """

    recording: str
    duration: float
    scored_scans: int
    tracked_scans: int
    id_switches: int
    confirmed_tracks: int
    false_tracks: int

    @property
    def tracked_fraction(self) -> float:
        return self.tracked_scans / self.scored_scans if self.scored_scans else float("nan")

    @property
    def false_tracks_per_minute(self) -> float:
        return self.false_tracks / (self.duration / 60.0) if self.duration > 0 else float("nan")


def replay(recording: str, scans: Sequence[Scan], stamps: Sequence[float],
           labels: Sequence[Optional[np.ndarray]], detect: Callable[[Scan], List[Detection]],
           params: TrackerParams, radius: float, max_leg_span: float,
           warmup: float = 1.0) -> TrackingScores:
    """Run ``detect`` + a fresh :class:`Tracker` over one recording and score the confirmed tracks.

    Parameters
    ----------
    recording : str
        Name for the result.
    scans, stamps, labels : sequences of equal length
        The scans in time order, their stamps (s) and their labelled legs ((L, 2) m, laser frame; None
        on the empty-room recording).
    detect : callable
        Scan -> person detections in the laser frame (the leg detector).
    params : TrackerParams
        Tracker parameters (``reorder_window`` is set to 0: scans come in order).
    radius : float
        m; match distance of a track to a labelled person's leg segment.
    max_leg_span : float
        m; see :func:`~human_tracker.core.person_recall.labelled_people`.
    warmup : float
        s after the first scan before labelled scans are scored (a track needs a few hits).
    """
    tracker = Tracker(dataclasses.replace(params, reorder_window=0.0))
    t0 = float(stamps[0]) if len(stamps) else 0.0
    scored = tracked = switches = 0
    last_id: Optional[int] = None
    last_xy: Optional[np.ndarray] = None
    on_person: Dict[int, List[bool]] = {}
    confirmed_ids = set()
    for scan, stamp, legs in zip(scans, stamps, labels):
        tracker.update(DetectionBatch(stamp=float(stamp), frame_id="laser", source=SOURCE_LIDAR,
                                      detections=list(detect(scan))))
        tracks = tracker.confirmed(float(stamp))
        ids = [t.track_id for t in tracks]
        xy = np.array([t.position[:2] for t in tracks], dtype=float).reshape(-1, 2)
        confirmed_ids.update(ids)
        if legs is None:            # empty room: nobody to be on
            for tid in ids:
                on_person.setdefault(tid, []).append(False)
            continue
        if len(legs) == 0:
            continue
        people = labelled_people(legs, max_leg_span)
        dist = np.array([point_segment_distance(xy, a, b) for a, b in people]).reshape(len(people), -1)
        near = dist <= radius
        for k, tid in enumerate(ids):
            on_person.setdefault(tid, []).append(bool(near[:, k].any()))
        if stamp - t0 < warmup:
            continue
        scored += 1
        tracked += int(near.any(axis=1).all()) if xy.shape[0] else 0
        # Follow one person: the labelled person nearest the previous match (else the first).
        pi = 0
        if last_xy is not None and len(people) > 1:
            pi = int(np.argmin([point_segment_distance(last_xy[None], a, b)[0] for a, b in people]))
        if xy.shape[0] and near[pi].any():
            # CLEAR-MOT: the previous match is kept while it is still within radius.
            if last_id in ids and near[pi, ids.index(last_id)]:
                k = ids.index(last_id)
            else:
                k = int(np.argmin(np.where(near[pi], dist[pi], np.inf)))
                switches += int(last_id is not None)
            last_id, last_xy = ids[k], xy[k]
    false = sum(1 for tid in confirmed_ids
                if np.mean(on_person.get(tid, [False])) < TRUE_TRACK_FRACTION)
    duration = float(stamps[-1] - stamps[0]) if len(stamps) > 1 else 0.0
    return TrackingScores(recording, duration, scored, tracked, switches, len(confirmed_ids), false)


@dataclass(frozen=True)
class PooledScores:
    """Figures of several replays together (the positive recordings, the empty-room lasers).

    Attributes
    ----------
    tracked : float
        Tracked labelled scans / scored labelled scans over the positive recordings (NaN: none).
    id_switches : int
        Over the positive recordings.
    false_per_minute_positive : float
        False confirmed tracks per minute of positive recording.
    false_per_minute_laser : float
        False confirmed tracks per minute per empty-room laser, pooled over the lasers.
    worst_laser : float
        The empty-room laser with the most false tracks per minute.
    """

    tracked: float
    id_switches: int
    false_per_minute_positive: float
    false_per_minute_laser: float
    worst_laser: float

    def cost(self, tracked_goal: float = 0.95, false_goal: float = 1.0) -> float:
        """Each goal's shortfall in units of its allowance, summed: ``(1 - tracked) / (1 - goal)
        + false tracks per minute per laser / goal`` (the model-selection cost of
        ``train_leg_classifier``); lower is better."""
        return ((1.0 - self.tracked) / max(1.0 - tracked_goal, 1e-6)
                + self.false_per_minute_laser / max(false_goal, 1e-6))


def pooled(rows: Sequence[TrackingScores]) -> PooledScores:
    """Pool per-recording scores: positive recordings (scored scans) and empty-room lasers."""
    pos = [r for r in rows if r.scored_scans]
    neg = [r for r in rows if not r.scored_scans]

    def per_minute(group):
        minutes = sum(r.duration for r in group) / 60.0
        return sum(r.false_tracks for r in group) / minutes if minutes > 0 else float("nan")

    scored = sum(r.scored_scans for r in pos)
    return PooledScores(
        tracked=sum(r.tracked_scans for r in pos) / scored if scored else float("nan"),
        id_switches=sum(r.id_switches for r in pos),
        false_per_minute_positive=per_minute(pos), false_per_minute_laser=per_minute(neg),
        worst_laser=max((r.false_tracks_per_minute for r in neg), default=float("nan")))
