"""Leg-classifier data: the real labelled scans of ../shared/data/leg_tracker_training, the held-out
split, and synthetic scans (circles and walls) for tests and benchmarks.

Bag files are read with Debian's ``rosbag`` Python package, imported inside :func:`read_bag_scans`
only: it pulls in rospy, which the rest of the core never needs. Labelling follows the data set's
README: in ``positive_*_extracted.bag`` the i-th ``/leg_cluster_positions`` PoseArray lists the leg
clusters of the i-th ``/training_scan``; a cluster (Euclidean gap clustering, >= 3 points) whose
centroid lies within ``match_tolerance`` of a label is a positive. Unmatched clusters of the positive
bags are left out (the labels only promise which clusters are legs, not that all legs are labelled).
Every cluster of ``negative_2.bag`` (an empty room) is a negative.

Simulated scans come from social_sim (optional; imported inside the functions that need it) through
``social_sim.core.training_data.leg_training_samples``, which gives the true leg circles with every
scan. A simulated cluster is a leg when at least :data:`SIM_MIN_LEG_FRACTION` of its points lie on the
circle of one single leg (within ``on_leg_tolerance``), not a leg when at most
:data:`SIM_MAX_LEG_FRACTION` of its points lie on any leg, and left out otherwise (two legs merged
into one cluster, a leg touching a chair).
"""
from __future__ import annotations

import dataclasses
import importlib.util
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Iterator, List, Optional, Sequence, Tuple

import numpy as np

from human_tracker.core.leg_detector import Scan
from human_tracker.core.leg_features import FEATURE_NAMES, scan_features
from human_tracker.core.scan_clustering import ScanClusters, cluster_scan

#: Positive bags and their topics (scan, labels), negative bag and its scan topics.
POSITIVE_BAGS: Tuple[str, ...] = tuple(f"positive_{i}_extracted.bag" for i in (1, 2, 3, 4, 6))
POSITIVE_SCAN_TOPIC = "/training_scan"
POSITIVE_LABEL_TOPIC = "/leg_cluster_positions"
NEGATIVE_BAG = "negative_2.bag"
NEGATIVE_SCAN_TOPICS: Tuple[str, ...] = ("/left_scan", "/rear_scan", "/right_scan")


def shared_dir() -> Path:
    """The shared data directory: ``$SOCIAL_NAV_SHARED`` or ``<repo root>/../shared``."""
    env = os.environ.get("SOCIAL_NAV_SHARED")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[4].parent / "shared"


def leg_training_dir() -> Path:
    """``<shared>/data/leg_tracker_training`` (may not exist)."""
    return shared_dir() / "data" / "leg_tracker_training"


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


def scan_from_message(msg) -> Scan:
    """:class:`Scan` from a ``sensor_msgs/LaserScan`` (or any object with its fields)."""
    return Scan(np.asarray(msg.ranges, dtype=float), msg.angle_min, msg.angle_max,
                msg.angle_increment, msg.range_min, msg.range_max)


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


@dataclass
class ClusterDataset:
    """Features and labels of labelled clusters.

    Attributes
    ----------
    features : np.ndarray, shape (n, len(FEATURE_NAMES))
    labels : np.ndarray, shape (n,), int (1 = leg, 0 = not a leg)
    sequences : np.ndarray, shape (n,), str
        Recording of each cluster (see :class:`LabelledScan`).
    held_out : np.ndarray, shape (n,), bool
        True for clusters of the held-out block (the last scans of each recording).
    """

    features: np.ndarray
    labels: np.ndarray
    sequences: np.ndarray
    held_out: np.ndarray

    @property
    def train(self) -> Tuple[np.ndarray, np.ndarray]:
        """(features, labels) of the training split."""
        return self.features[~self.held_out], self.labels[~self.held_out]

    @property
    def test(self) -> Tuple[np.ndarray, np.ndarray]:
        """(features, labels) of the held-out split."""
        return self.features[self.held_out], self.labels[self.held_out]


def is_held_out(index: int, sequence_length: int, test_fraction: float) -> bool:
    """Whether scan ``index`` of a recording is in its held-out final block of ``test_fraction``."""
    return index >= math.ceil((1.0 - test_fraction) * sequence_length)


def label_clusters(item: LabelledScan, gap: float = 0.13, min_points: int = 3,
                   match_tolerance: float = 0.05) -> Tuple[np.ndarray, np.ndarray]:
    """Features and labels of the usable clusters of one labelled scan.

    Returns
    -------
    features : np.ndarray, shape (k, len(FEATURE_NAMES))
    labels : np.ndarray, shape (k,), int
        Negative-bag scans: all clusters, label 0. Positive-bag scans: only the clusters whose
        centroid is within ``match_tolerance`` (m) of a label, label 1.
    """
    s = item.scan
    clusters = cluster_scan(s.ranges, s.angle_min, s.angle_increment, s.range_min, s.range_max,
                            gap=gap, min_points=min_points)
    features = scan_features(clusters, s.ranges, s.range_min, s.range_max, s.angle_increment)
    labels = cluster_labels(clusters, item.labels, match_tolerance)
    usable = labels >= 0
    return features[usable], labels[usable]


#: :func:`cluster_labels` value of a positive-bag cluster that matches no label (not used).
UNLABELLED = -1


def cluster_labels(clusters: ScanClusters, labels: Optional[np.ndarray],
                   match_tolerance: float = 0.05) -> np.ndarray:
    """Label of every cluster of a scan: 1 leg, 0 not a leg, :data:`UNLABELLED` unknown.

    ``labels`` None (a negative-bag scan): every cluster is 0. Otherwise a cluster whose centroid
    lies within ``match_tolerance`` (m) of a labelled leg is 1 and the others are unknown.
    """
    k = clusters.n_clusters
    if labels is None:
        return np.zeros(k, dtype=int)
    if labels.shape[0] == 0 or k == 0:
        return np.full(k, UNLABELLED, dtype=int)
    d = np.linalg.norm(clusters.centroids()[:, None, :] - labels[None, :, :], axis=2)
    return np.where(d.min(axis=1) <= match_tolerance, 1, UNLABELLED).astype(int)


def build_dataset(items: Iterable[LabelledScan], test_fraction: float = 0.2, gap: float = 0.13,
                  min_points: int = 3, match_tolerance: float = 0.05) -> ClusterDataset:
    """Label the clusters of ``items`` and mark the held-out block of every recording.

    The split is by scan-index blocks, not by random clusters: consecutive scans of a recording are
    nearly identical, so a random split would leak them between train and test.
    """
    feats: List[np.ndarray] = []
    labels: List[np.ndarray] = []
    seqs: List[str] = []
    held: List[bool] = []
    for item in items:
        f, y = label_clusters(item, gap=gap, min_points=min_points, match_tolerance=match_tolerance)
        feats.append(f)
        labels.append(y)
        seqs.extend([item.sequence] * y.size)
        held.extend([is_held_out(item.index, item.sequence_length, test_fraction)] * y.size)
    if not feats:
        return ClusterDataset(np.zeros((0, len(FEATURE_NAMES))), np.zeros(0, dtype=int),
                              np.zeros(0, dtype=str), np.zeros(0, dtype=bool))
    return ClusterDataset(np.vstack(feats), np.concatenate(labels), np.array(seqs),
                          np.array(held, dtype=bool))


#: LiDAR layouts of the simulated scans: name -> (field of view rad, beams). "ld19" is social_sim's
#: default LDROBOT LD19 (0.8 deg); "768x270" is the real training data's laser (0.35 deg).
SIM_LIDARS = {"ld19": (2.0 * math.pi, 450), "768x270": (4.712389, 768)}

#: A simulated cluster is a leg when at least this fraction of its points lie on one leg's circle.
SIM_MIN_LEG_FRACTION = 0.8
#: ... and certainly not a leg when at most this fraction of its points lie on any leg.
SIM_MAX_LEG_FRACTION = 0.2


def social_sim_available() -> bool:
    """Whether the optional ``social_sim`` package can be imported."""
    return importlib.util.find_spec("social_sim") is not None


def social_sim_worlds_dir() -> Path:
    """``social_sim/worlds`` of the importable social_sim package (raises ImportError without it)."""
    import social_sim.core  # noqa: PLC0415 - optional dependency

    # social_sim.core, not social_sim: through a catkin devel space the top-level package is a relay
    # __init__.py in devel/lib/python3/dist-packages, while its subpackages load from the source tree.
    return Path(social_sim.core.__file__).resolve().parents[3] / "worlds"


@dataclass(frozen=True)
class SimRun:
    """One simulated recording.

    Attributes
    ----------
    world : str
        Scenario file in ``social_sim/worlds`` (e.g. ``"leg_training_clutter.yaml"``).
    seed : int
        Overrides the scenario's seed (people's gait, start jitter, sensor noise).
    lidar : str
        Key of :data:`SIM_LIDARS`.
    drive : bool
        The robot drives a circle (0.4 m/s, turning left on even seeds, right on odd ones) instead of
        standing at its start.
    duration : float
        Simulated seconds.
    """

    world: str
    seed: int
    lidar: str = "ld19"
    drive: bool = False
    duration: float = 20.0

    @property
    def name(self) -> str:
        """Sequence name, e.g. ``social_sim:crowd_hall:ld19:standing:seed3``."""
        motion = "driving" if self.drive else "standing"
        return f"social_sim:{Path(self.world).stem}:{self.lidar}:{motion}:seed{self.seed}"


@dataclass(frozen=True)
class SimScan:
    """One simulated scan with the true legs.

    Attributes
    ----------
    scan : Scan
        Laser frame.
    legs : np.ndarray, shape (K, 2)
        True leg centres, m, laser frame (all people, visible or not).
    leg_radius : np.ndarray, shape (K,)
        m.
    visible : np.ndarray, shape (K,), bool
        Some beam hits the leg.
    person_ids : np.ndarray, shape (K,)
        Owner of each leg.
    sequence : str
        :attr:`SimRun.name`.
    """

    scan: Scan
    legs: np.ndarray
    leg_radius: np.ndarray
    visible: np.ndarray
    person_ids: np.ndarray
    sequence: str


def circle_controller(turn_left: bool) -> Callable:
    """social_sim controller: drive a 1.1 m-radius circle at 0.4 m/s (social_sim stops the robot at
    contact, so a blocked robot simply stands)."""
    w = 0.35 if turn_left else -0.35
    return lambda sim: (0.4, w)


def load_sim_scenario(world: str, lidar: str = "ld19"):
    """social_sim scenario ``world`` (file name in its worlds directory or a path) with the LiDAR
    layout ``lidar`` (key of :data:`SIM_LIDARS`); the other LiDAR parameters stay the scenario's."""
    from social_sim.core.scenario import load_scenario  # noqa: PLC0415 - optional dependency

    path = Path(world)
    if not path.is_file():
        path = social_sim_worlds_dir() / world
    scenario = load_scenario(path)
    fov, beams = SIM_LIDARS[lidar]
    return dataclasses.replace(scenario, lidar=dataclasses.replace(scenario.lidar, fov=fov,
                                                                   num_beams=beams))


def iter_sim_scans(run: SimRun, stride: int = 1, scenario=None,
                   controller: Optional[Callable] = None) -> Iterator[SimScan]:
    """Scans of one simulated recording (every ``stride``-th), with their true legs.

    ``scenario`` replaces the one :func:`load_sim_scenario` would load for ``run`` (e.g. a scenario
    with another robot start; its LiDAR layout is used as it is), and ``controller`` (a social_sim
    controller) replaces the one ``run.drive`` selects.
    """
    from social_sim.core.training_data import leg_training_samples  # noqa: PLC0415 - optional

    scenario = load_sim_scenario(run.world, run.lidar) if scenario is None else scenario
    lidar = scenario.lidar
    if controller is None and run.drive:
        controller = circle_controller(run.seed % 2 == 0)
    samples = leg_training_samples(scenario, duration=run.duration, seed=run.seed, controller=controller)
    for i, sample in enumerate(samples):
        if i % stride:
            continue
        n = sample.ranges.size
        scan = Scan(np.asarray(sample.ranges, dtype=float), sample.angle_min,
                    sample.angle_min + sample.angle_increment * (n - 1), sample.angle_increment,
                    lidar.range_min, lidar.range_max)
        yield SimScan(scan, np.asarray(sample.legs, float).reshape(-1, 2),
                      np.asarray(sample.leg_radius, float), np.asarray(sample.visible, bool),
                      np.asarray(sample.person_ids), run.name)


def label_sim_clusters(item: SimScan, gap: float = 0.13, min_points: int = 3,
                       on_leg_tolerance: float = 0.03) -> Tuple[np.ndarray, np.ndarray, ScanClusters,
                                                                np.ndarray]:
    """Features and labels of the unambiguous clusters of one simulated scan.

    Parameters
    ----------
    item : SimScan
    gap, min_points : float, int
        Clustering (m, points).
    on_leg_tolerance : float
        m; a point is on a leg when its distance to the leg's circle is at most this.

    Returns
    -------
    features : np.ndarray, shape (k, len(FEATURE_NAMES))
    labels : np.ndarray, shape (k,), int
        1 = leg (>= :data:`SIM_MIN_LEG_FRACTION` of the points on one leg), 0 = not a leg
        (<= :data:`SIM_MAX_LEG_FRACTION` on legs); the ambiguous clusters in between are left out.
    clusters : ScanClusters
        All clusters of the scan.
    kept : np.ndarray, shape (k,)
        Index into ``clusters`` of each returned row.
    """
    s = item.scan
    clusters = cluster_scan(s.ranges, s.angle_min, s.angle_increment, s.range_min, s.range_max,
                            gap=gap, min_points=min_points)
    nc = clusters.n_clusters
    if nc == 0:
        return np.zeros((0, len(FEATURE_NAMES))), np.zeros(0, dtype=int), clusters, np.zeros(0, int)
    ids = clusters.cluster_ids
    counts = clusters.counts.astype(float)
    if item.legs.shape[0]:
        off = np.abs(np.linalg.norm(clusters.points[:, None, :] - item.legs[None, :, :], axis=2)
                     - item.leg_radius[None, :])
        nearest = np.argmin(off, axis=1)
        on_leg = off[np.arange(off.shape[0]), nearest] <= on_leg_tolerance
        per_leg = np.bincount(ids[on_leg] * item.legs.shape[0] + nearest[on_leg],
                              minlength=nc * item.legs.shape[0]).reshape(nc, -1)
        any_fraction = per_leg.sum(axis=1) / counts
        one_fraction = per_leg.max(axis=1) / counts
    else:
        any_fraction = one_fraction = np.zeros(nc)
    positive = one_fraction >= SIM_MIN_LEG_FRACTION
    negative = any_fraction <= SIM_MAX_LEG_FRACTION
    kept = np.flatnonzero(positive | negative)
    features = scan_features(clusters, s.ranges, s.range_min, s.range_max, s.angle_increment)[kept]
    return features, positive[kept].astype(int), clusters, kept


def build_sim_dataset(runs: Iterable[SimRun], held_out: bool, stride: int = 1, gap: float = 0.13,
                      min_points: int = 3, on_leg_tolerance: float = 0.03,
                      progress: Optional[Callable[[Iterable], Iterable]] = None) -> ClusterDataset:
    """Labelled clusters of simulated recordings (see :func:`label_sim_clusters`), every cluster
    marked ``held_out``; ``progress`` wraps the scan iterator (e.g. tqdm)."""
    def scans() -> Iterator[SimScan]:
        for run in runs:
            yield from iter_sim_scans(run, stride)

    items = scans() if progress is None else progress(scans())
    feats: List[np.ndarray] = []
    labels: List[np.ndarray] = []
    seqs: List[str] = []
    for item in items:
        f, y, _, _ = label_sim_clusters(item, gap, min_points, on_leg_tolerance)
        feats.append(f)
        labels.append(y)
        seqs.extend([item.sequence] * y.size)
    if not feats:
        return ClusterDataset(np.zeros((0, len(FEATURE_NAMES))), np.zeros(0, dtype=int),
                              np.zeros(0, dtype=str), np.zeros(0, dtype=bool))
    y = np.concatenate(labels)
    return ClusterDataset(np.vstack(feats), y, np.array(seqs), np.full(y.size, held_out))


def render_synthetic_scan(circles: Sequence[Tuple[float, float, float]] = (),
                          segments: Sequence[Tuple[float, float, float, float]] = (),
                          n_beams: int = 768, angle_min: float = -2.356194490,
                          angle_increment: float = 0.006135923, range_min: float = 0.03,
                          range_max: float = 11.0, noise_std: float = 0.0,
                          rng: Optional[np.random.Generator] = None) -> Scan:
    """Ray-cast a scan of circles (legs, posts) and line segments (walls) around the laser.

    Parameters
    ----------
    circles : sequence of (cx, cy, radius)
        Metres, laser frame.
    segments : sequence of (x0, y0, x1, y1)
        Metres, laser frame.
    n_beams, angle_min, angle_increment : int, float, float
        Beam layout (radians); the defaults are the data set's 768-beam, 270-degree laser.
    range_min, range_max : float
        Metres; beams without a hit get ``inf``.
    noise_std : float
        Standard deviation of Gaussian range noise (m), needs ``rng``.
    rng : numpy Generator, optional
    """
    ang = angle_min + angle_increment * np.arange(n_beams)
    d = np.column_stack((np.cos(ang), np.sin(ang)))
    best = np.full(n_beams, np.inf)
    for cx, cy, r in circles:
        b = d @ np.array([cx, cy])
        disc = b ** 2 - (cx ** 2 + cy ** 2 - r ** 2)
        with np.errstate(invalid="ignore"):
            t = b - np.sqrt(disc)
        hit = (disc >= 0) & (t > 0)
        best = np.where(hit, np.minimum(best, t), best)
    for x0, y0, x1, y1 in segments:
        e = np.array([x1 - x0, y1 - y0])
        # Solve t d = p0 + u e for (t, u): Cramer's rule on the 2x2 system [d, -e].
        den = d[:, 0] * (-e[1]) - d[:, 1] * (-e[0])
        ok = np.abs(den) > 1e-12
        safe = np.where(ok, den, 1.0)
        t = (x0 * (-e[1]) - y0 * (-e[0])) / safe
        u = (d[:, 0] * y0 - d[:, 1] * x0) / safe
        hit = ok & (t > 0) & (u >= 0) & (u <= 1)
        best = np.where(hit, np.minimum(best, t), best)
    if noise_std > 0:
        rng = np.random.default_rng(0) if rng is None else rng
        best = best + rng.normal(0.0, noise_std, n_beams)
    best = np.where(best <= range_max, best, np.inf)
    return Scan(best, angle_min, angle_min + angle_increment * (n_beams - 1), angle_increment,
                range_min, range_max)
