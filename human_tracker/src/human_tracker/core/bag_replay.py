"""Offline replay of a recorded bag: TF tree, scans, detection batches and ground truth in time order.

No ROS master is needed: the bag is read with the ``rosbag`` library (imported when a bag is opened,
so importing this module pulls in no ROS code), messages are deserialised from the bag's own message
definitions, and every message is turned into plain core types. ``/tf`` and ``/tf_static`` go into a
:class:`~human_tracker.core.transform_buffer.TransformBuffer` before replay starts, so a message can
be transformed at its own stamp with transforms recorded after it.

Events are ordered by header stamp (the measurement time the tracker runs on); messages whose header
stamp is zero (some recorders leave it unset) use their record time instead.

The converters (``detections_from_msg``, ``ground_truth_from_msg``) only read attributes, so the
fusion node uses them on live messages as well.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from human_tracker.core.scan import Scan, scan_from_message
from human_tracker.core.transform_buffer import TransformBuffer
from human_tracker.core.types import Detection, DetectionBatch

TF_TOPICS = ("/tf", "/tf_static")

#: Where ground-truth messages keep their list of people, their ids and their positions; the first
#: attribute path that exists wins. Covers human_tracker/People (social_sim's /sim/people),
#: leg_tracker's PersonArray (people[].id, people[].pose.position), spencer_tracking_msgs/
#: TrackedPersons (tracks[].track_id, tracks[].pose.pose.position) and people_msgs/People
#: (people[].name, people[].position).
_GT_LISTS = ("people", "tracks", "persons")
_GT_IDS = ("id", "track_id", "name", "object_id")
_GT_POSITIONS = ("position", "pose.position", "pose.pose.position")


class BagFormatError(ValueError):
    """A bag or one of its messages cannot be used as asked (the message says why)."""


@dataclass(frozen=True)
class ScanEvent:
    """One sensor_msgs/LaserScan of the bag: header stamp (s), frame and the scan itself."""

    stamp: float
    frame_id: str
    scan: Scan


@dataclass(frozen=True)
class DetectionsEvent:
    """One human_tracker/Detections message from ``topic``, in its own frame."""

    topic: str
    batch: DetectionBatch

    @property
    def stamp(self) -> float:
        return self.batch.stamp


@dataclass(frozen=True)
class GroundTruthEvent:
    """True people at ``stamp`` (s) in ``frame_id``: ids and positions (G, 2) in m."""

    stamp: float
    frame_id: str
    ids: Tuple[Any, ...]
    positions: np.ndarray


Event = Union[ScanEvent, DetectionsEvent, GroundTruthEvent]


def _attr(obj: Any, dotted: str) -> Any:
    for part in dotted.split("."):
        obj = getattr(obj, part)
    return obj


def _has(obj: Any, dotted: str) -> bool:
    try:
        _attr(obj, dotted)
        return True
    except AttributeError:
        return False


def _stamp(header: Any) -> float:
    return float(header.stamp.secs) + 1e-9 * float(header.stamp.nsecs)


def detections_from_msg(msg: Any, source: int, stamp: Optional[float] = None) -> DetectionBatch:
    """human_tracker/Detections (live or from a bag) to a :class:`DetectionBatch`.

    Parameters
    ----------
    msg : human_tracker/Detections
    source : int
        ``SOURCE_LIDAR`` or ``SOURCE_CAMERA``: the topic decides, so an empty batch has one too.
    stamp : float, optional
        Overrides the header stamp (s).
    """
    detections = []
    for d in msg.detections:
        detections.append(Detection(position=[d.position.x, d.position.y, d.position.z],
                                    covariance=np.asarray(d.covariance, dtype=float).reshape(2, 2),
                                    confidence=float(d.confidence), source=source))
    # ``coverage`` (COVERAGE_PARTIAL = 1) is missing from messages recorded before it existed: full.
    return DetectionBatch(stamp=_stamp(msg.header) if stamp is None else float(stamp),
                          frame_id=msg.header.frame_id.lstrip("/"), source=source,
                          detections=detections, complete=int(getattr(msg, "coverage", 0)) != 1)


def ground_truth_from_msg(msg: Any) -> Tuple[Tuple[Any, ...], np.ndarray]:
    """Ids and (x, y) positions of the people in a ground-truth message.

    Raises
    ------
    BagFormatError
        The message has no list of items carrying both an id and a position.
    """
    list_name = next((n for n in _GT_LISTS if _has(msg, n)), None)
    if list_name is None:
        raise BagFormatError(f"ground-truth message {getattr(msg, '_type', type(msg).__name__)} has "
                             f"no list field named {' or '.join(_GT_LISTS)}")
    items = list(_attr(msg, list_name))
    if not items:
        return (), np.zeros((0, 2))
    id_name = next((n for n in _GT_IDS if _has(items[0], n)), None)
    pos_name = next((n for n in _GT_POSITIONS if _has(items[0], n)), None)
    if id_name is None or pos_name is None:
        raise BagFormatError(f"items of {list_name} need an id ({'/'.join(_GT_IDS)}) and a "
                             f"position ({'/'.join(_GT_POSITIONS)})")
    ids = tuple(_attr(p, id_name) for p in items)
    xy = np.array([[_attr(p, pos_name).x, _attr(p, pos_name).y] for p in items], dtype=float)
    return ids, xy


def _scan_event(msg: Any, stamp: float) -> ScanEvent:
    return ScanEvent(stamp=stamp, frame_id=msg.header.frame_id.lstrip("/"), scan=scan_from_message(msg))


class BagReplay:
    """A bag opened for replay.

    Parameters
    ----------
    path : str or Path
        The bag file.
    scan_topics : sequence of str
        sensor_msgs/LaserScan topics to replay as :class:`ScanEvent`.
    detection_topics : dict of str to int
        human_tracker/Detections topics and the source of each.
    ground_truth_topic : str, optional
        Topic of ground-truth people (see :func:`ground_truth_from_msg`).
    max_extrapolation : float
        Tolerance of TF lookups outside the recorded interval, s.

    Raises
    ------
    BagFormatError
        The file is missing or unreadable, or a requested topic is not in it.
    """

    def __init__(self, path: Union[str, Path], scan_topics: Sequence[str] = (),
                 detection_topics: Optional[Dict[str, int]] = None,
                 ground_truth_topic: Optional[str] = None, max_extrapolation: float = 0.05) -> None:
        import rosbag  # deferred: it imports rospy; the rest of the core must not

        self.path = Path(path)
        if not self.path.is_file():
            raise BagFormatError(f"bag {self.path} does not exist")
        try:
            self._bag = rosbag.Bag(str(self.path))
        except Exception as exc:  # rosbag raises several unrelated types for corrupt files
            raise BagFormatError(f"bag {self.path} cannot be read: {exc}") from exc
        info = self._bag.get_type_and_topic_info().topics
        self.topic_types = {t: i.msg_type for t, i in info.items()}
        self.scan_topics = tuple(scan_topics)
        self.detection_topics = dict(detection_topics or {})
        self.ground_truth_topic = ground_truth_topic
        wanted = list(self.scan_topics) + list(self.detection_topics)
        wanted += [ground_truth_topic] if ground_truth_topic else []
        missing = [t for t in wanted if t not in info]
        if missing:
            raise BagFormatError(f"bag {self.path.name} has no topic {', '.join(missing)}; it has "
                                 f"{', '.join(sorted(info)) or 'none'}")
        self.transforms = TransformBuffer(max_extrapolation=max_extrapolation)
        self.tf_problems = 0
        self._load_transforms()

    def close(self) -> None:
        self._bag.close()

    def __enter__(self) -> "BagReplay":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def _load_transforms(self) -> None:
        topics = [t for t in TF_TOPICS if t in self.topic_types]
        for topic, msg, _ in self._bag.read_messages(topics=topics):
            for tf in msg.transforms:
                tr, q = tf.transform.translation, tf.transform.rotation
                try:
                    self.transforms.set_transform(tf.header.frame_id, tf.child_frame_id,
                                                  _stamp(tf.header), [tr.x, tr.y, tr.z],
                                                  [q.x, q.y, q.z, q.w], static=topic == "/tf_static")
                except ValueError:
                    self.tf_problems += 1       # a NaN transform: skipped, counted

    def events(self) -> List[Event]:
        """Every requested message as a core event, sorted by stamp (ties keep record order).

        All events are held in memory (the sort needs them); fine for evaluation bags of minutes.
        """
        topics = list(self.scan_topics) + list(self.detection_topics)
        topics += [self.ground_truth_topic] if self.ground_truth_topic else []
        events: List[Tuple[float, int, Event]] = []
        for k, (topic, msg, t_record) in enumerate(self._bag.read_messages(topics=topics)):
            stamp = _stamp(msg.header) if hasattr(msg, "header") else 0.0
            if stamp == 0.0:
                stamp = t_record.to_sec()
            if topic in self.scan_topics:
                event: Event = _scan_event(msg, stamp)
            elif topic in self.detection_topics:
                event = DetectionsEvent(topic, detections_from_msg(msg, self.detection_topics[topic],
                                                                   stamp))
            else:
                ids, xy = ground_truth_from_msg(msg)
                frame = msg.header.frame_id.lstrip("/") if hasattr(msg, "header") else ""
                event = GroundTruthEvent(stamp, frame, ids, xy)
            events.append((stamp, k, event))
        events.sort(key=lambda e: (e[0], e[1]))
        return [e for _, _, e in events]
