"""The real labelled leg scans: the bags of ../shared/data/leg_tracker_training read as
:class:`LabelledScan` records.

Bag files are read with Debian's ``rosbag`` Python package, imported inside :func:`read_bag_scans`
only: it pulls in rospy, which the rest of the core never needs. Labelling follows the data set's
README: in ``positive_*_extracted.bag`` the i-th ``/leg_cluster_positions`` PoseArray lists the leg
clusters of the i-th ``/training_scan``. Every cluster of ``negative_2.bag`` (an empty room) is a
negative. How the clusters get their labels: :mod:`human_tracker.core.leg_dataset`.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterator, Optional, Sequence, Tuple

import numpy as np

from human_tracker.core.leg_data_paths import leg_training_dir
from human_tracker.core.scan import Scan, scan_from_message

#: Positive bags and their topics (scan, labels), negative bag and its scan topics.
POSITIVE_BAGS: Tuple[str, ...] = tuple(f"positive_{i}_extracted.bag" for i in (1, 2, 3, 4, 6))
POSITIVE_SCAN_TOPIC = "/training_scan"
POSITIVE_LABEL_TOPIC = "/leg_cluster_positions"
NEGATIVE_BAG = "negative_2.bag"
NEGATIVE_SCAN_TOPICS: Tuple[str, ...] = ("/left_scan", "/rear_scan", "/right_scan")


def training_data_available(directory: Optional[Path] = None) -> bool:
    """True when every bag of the labelled data set is present in ``directory``."""
    directory = leg_training_dir() if directory is None else Path(directory)
    return all((directory / name).is_file() for name in POSITIVE_BAGS + (NEGATIVE_BAG,))


@dataclass(frozen=True)
class LabelledScan:
    """One scan of the data set.

    Attributes
    ----------
    scan : Scan
        The scan, laser frame.
    labels : np.ndarray or None, shape (L, 2)
        Leg positions in metres, laser frame; None for a scan of the negative (empty-room) bag.
    sequence : str
        ``"<bag file>:<topic>"``, the recording the scan belongs to.
    index : int
        Position of the scan in its sequence (0-based).
    sequence_length : int
        Number of scans in the sequence.
    stamp : float
        Header stamp of the scan (s); NaN when unknown.
    frame_id : str
        Header frame of the scan.
    """

    scan: Scan
    labels: Optional[np.ndarray]
    sequence: str
    index: int
    sequence_length: int
    stamp: float = float("nan")
    frame_id: str = ""


def read_bag_scans(path: Path, topics: Sequence[str]) -> dict:
    """Messages of ``topics`` in ``path``, in bag order, as ``{topic: [message, ...]}``."""
    import rosbag  # noqa: PLC0415 - only here: it imports rospy

    out = {topic: [] for topic in topics}
    with rosbag.Bag(str(path)) as bag:
        for topic, msg, _ in bag.read_messages(topics=list(topics)):
            out[topic].append(msg)
    return out


def _header(msg) -> Tuple[float, str]:
    """(stamp s, frame_id) of a message's header; (NaN, "") without one."""
    header = getattr(msg, "header", None)
    if header is None:
        return float("nan"), ""
    return float(header.stamp.secs + 1e-9 * header.stamp.nsecs), str(header.frame_id)


def iter_labelled_scans(directory: Optional[Path] = None, positives: bool = True,
                        negatives: bool = True) -> Iterator[LabelledScan]:
    """Every scan of the data set with its labels.

    Parameters
    ----------
    directory : Path, optional
        Data set directory; default :func:`leg_training_dir`.
    positives, negatives : bool
        Which bags to read.
    """
    directory = leg_training_dir() if directory is None else Path(directory)
    if positives:
        for name in POSITIVE_BAGS:
            msgs = read_bag_scans(directory / name, (POSITIVE_SCAN_TOPIC, POSITIVE_LABEL_TOPIC))
            scans, labels = msgs[POSITIVE_SCAN_TOPIC], msgs[POSITIVE_LABEL_TOPIC]
            n = min(len(scans), len(labels))
            for i in range(n):
                xy = np.array([[p.position.x, p.position.y] for p in labels[i].poses]).reshape(-1, 2)
                yield LabelledScan(scan_from_message(scans[i]), xy, f"{name}:{POSITIVE_SCAN_TOPIC}", i, n,
                                   *_header(scans[i]))
    if negatives:
        msgs = read_bag_scans(directory / NEGATIVE_BAG, NEGATIVE_SCAN_TOPICS)
        for topic in NEGATIVE_SCAN_TOPICS:
            n = len(msgs[topic])
            for i, msg in enumerate(msgs[topic]):
                yield LabelledScan(scan_from_message(msg), None, f"{NEGATIVE_BAG}:{topic}", i, n,
                                   *_header(msg))
