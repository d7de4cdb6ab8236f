#!/usr/bin/env python3
"""Benchmark of the leg detector: milliseconds per real 768-beam scan, split into stages.

Replays every scan of a people bag and an empty-room bag of ../shared/data/leg_tracker_training
through the detector core (the committed ONNX model, one onnxruntime thread) and prints a markdown
table of the median time per scan (median over the scans of a recording, then over --repeats passes).
Without the data it falls back to synthetic 768-beam scans (two people and walls) and says so. It adds
a row of simulated LD19 scans (360 deg, 450 beams) of its
leg_training_clutter world.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

try:
    import tracker_tools.core  # noqa: F401 - found through the devel space when built
except ImportError:  # run straight from the source tree: the packages next to this one
    sys.path[:0] = [str(Path(__file__).resolve().parents[2] / p / "src")
                    for p in ("tracker_tools", "human_tracker", "social_sim", "social_common")]

from human_tracker.core.leg_bags import (NEGATIVE_BAG, NEGATIVE_SCAN_TOPICS, POSITIVE_BAGS,
                                         POSITIVE_SCAN_TOPIC, read_bag_scans,
                                         training_data_available)
from human_tracker.core.leg_classifier import LegClassifier, default_model_path
from human_tracker.core.leg_data_paths import leg_training_dir
from human_tracker.core.leg_detector import LegDetector
from human_tracker.core.leg_pairing import pair_legs
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.scan import scan_from_message
from human_tracker.core.synthetic_scan import render_synthetic_scan
from tracker_tools.core.sim_scans import SimRun, iter_sim_scans

STAGES = ("clustering", "features", "inference", "legs + pairing", "total")
TARGET_MS = 3.0


def real_recordings(directory: Path) -> dict:
    """{name: [Scan, ...]} of one people recording and one empty-room recording."""
    people = read_bag_scans(directory / POSITIVE_BAGS[0], [POSITIVE_SCAN_TOPIC])
    rooms = read_bag_scans(directory / NEGATIVE_BAG, [NEGATIVE_SCAN_TOPICS[0]])
    return {f"{POSITIVE_BAGS[0]} {POSITIVE_SCAN_TOPIC} (people)":
            [scan_from_message(m) for m in people[POSITIVE_SCAN_TOPIC]],
            f"{NEGATIVE_BAG} {NEGATIVE_SCAN_TOPICS[0]} (cluttered room)":
            [scan_from_message(m) for m in rooms[NEGATIVE_SCAN_TOPICS[0]]]}


def synthetic_recording(n_scans: int) -> dict:
    rng = np.random.default_rng(0)
    walls = [(4.5, -4.0, 4.5, 4.0), (-3.0, 3.0, 4.5, 3.0), (-3.0, -3.0, 4.5, -3.0)]
    scans = []
    for _ in range(n_scans):
        people = rng.uniform([0.8, -2.0], [4.0, 2.0], size=(2, 2))
        legs = [(x, y + s, 0.06) for x, y in people for s in (-0.12, 0.12)]
        scans.append(render_synthetic_scan(legs, walls, noise_std=0.005, rng=rng))
    return {"synthetic 768-beam scans (real data absent)": scans}


def sim_recording(n_scans: int) -> dict:
    """{name: scans} of ``n_scans`` LD19 scans of social_sim's cluttered office (robot standing)."""
    run = SimRun("leg_training_clutter.yaml", seed=1, lidar="ld19", duration=n_scans / 10.0)
    return {"social_sim leg_training_clutter, LD19 450 beams (6 people)":
            [item.scan for item in iter_sim_scans(run)]}


def time_scan(detector: LegDetector, scan) -> np.ndarray:
    """Seconds spent in each stage of :data:`STAGES` for one scan."""
    t0 = time.perf_counter()
    clusters = detector.cluster(scan)
    t1 = time.perf_counter()
    features = detector.features(scan, clusters)
    t2 = time.perf_counter()
    probabilities = detector.classify(features)
    t3 = time.perf_counter()
    pair_legs(detector.legs(clusters, probabilities), detector.params)
    t4 = time.perf_counter()
    return np.array([t1 - t0, t2 - t1, t3 - t2, t4 - t3, t4 - t0])


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument("--data", type=Path, default=leg_training_dir(),
                        help="directory of the leg_tracker training bags")
    parser.add_argument("--model", type=Path, default=default_model_path(), help="ONNX leg classifier")
    parser.add_argument("--repeats", type=int, default=5, help="passes over every recording")
    parser.add_argument("--synthetic-scans", type=int, default=200,
                        help="scans to generate when the real data is absent")
    parser.add_argument("--sim-scans", type=int, default=200,
                        help="social_sim LD19 scans to time (0 = none; skipped without social_sim)")
    args = parser.parse_args(argv)

    note = ""
    if training_data_available(args.data):
        recordings = real_recordings(args.data)
    else:
        recordings = synthetic_recording(args.synthetic_scans)
        note = f"NOTE: real scans not found in {args.data}; synthetic 768-beam scans used instead."
    if args.sim_scans > 0:
        recordings.update(sim_recording(args.sim_scans))
    detector = LegDetector(LegDetectorParams(), LegClassifier(args.model, threads=1))

    rows = []
    for name, scans in recordings.items():
        for scan in scans[:10]:   # warm-up (onnxruntime allocations, numpy caches)
            detector.detect(scan)
        passes = []
        for _ in tqdm(range(args.repeats), desc=name, unit="pass", file=sys.stderr):
            per_scan = np.array([time_scan(detector, s) for s in scans])
            passes.append(np.median(per_scan, axis=0))
        clusters = np.median([detector.cluster(s).n_clusters for s in scans])
        rows.append((name, len(scans), clusters, np.median(passes, axis=0) * 1e3))

    print(f"### Leg detector, ms per scan (median over scans, then over {args.repeats} passes; "
          f"1 onnxruntime thread; target total < {TARGET_MS:g} ms)\n")
    print("| recording | scans | clusters/scan | " + " | ".join(STAGES) + " |")
    print("|---|---|---|" + "---|" * len(STAGES))
    for name, n, clusters, ms in rows:
        print(f"| {name} | {n} | {clusters:.0f} | " + " | ".join(f"{v:.3f}" for v in ms) + " |")
    if note:
        print(f"\n{note}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
