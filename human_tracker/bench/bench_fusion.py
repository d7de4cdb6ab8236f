#!/usr/bin/env python3
"""Benchmark of the fusion tracker: ms per Detections batch with N people tracked.

N people walk on a grid (each at its own constant velocity); LiDAR batches at 10 Hz carry one noisy
detection per person plus one clutter detection, every other batch is followed by a camera batch
(with its camera view, so the false-positive check runs). The tracker is warmed up until all N
tracks are confirmed, then each batch is timed. Prints a markdown table with the median over
repeated runs for the numpy backend (vectorised predict/update, state kept in filterpy) and the
filterpy backend (KalmanFilter.predict/update per track).
"""
import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from human_tracker.core.tracker import CameraView, Tracker  # noqa: E402
from human_tracker.core.tracker_params import KALMAN_BACKENDS, TrackerParams  # noqa: E402
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch  # noqa: E402

TARGET_MS = 0.2


def scenario(n_people, n_batches, seed):
    """List of (batch, view) in stamp order.

    People walk back and forth (amplitude 1.5 m, speed up to ~0.9 m/s) in lanes 1.2 m apart, so
    the tracker holds exactly ``n_people`` confirmed tracks; one clutter detection per scan
    starts short-lived tentative tracks.
    """
    rng = np.random.default_rng(seed)
    lanes = np.arange(n_people, dtype=float) * 1.2
    phase = rng.uniform(0.0, 2.0 * math.pi, n_people)
    omega = rng.uniform(0.3, 0.6, n_people)
    view = CameraView(origin=(-4.0, 0.5 * lanes[-1]), yaw=0.0, half_fov=math.radians(30.0),
                      min_range=0.5, max_range=8.0)
    cov = np.eye(2) * 0.01
    out = []
    for k in range(n_batches):
        t = 0.1 * k
        truth = np.column_stack([1.5 * np.sin(omega * t + phase), lanes])
        noisy = truth + rng.normal(0.0, 0.05, truth.shape)
        clutter = rng.uniform([-3.0, -2.0], [3.0, lanes[-1] + 2.0])
        dets = [Detection(position=[p[0], p[1], 0.0], covariance=cov, confidence=0.8,
                          source=SOURCE_LIDAR) for p in np.vstack([noisy, clutter])]
        out.append((DetectionBatch(t, "odom", SOURCE_LIDAR, dets), None))
        if k % 2 == 0:
            seen = noisy[view.contains(noisy)]
            cam = [Detection(position=[p[0], p[1], 0.0], covariance=cov, confidence=0.9,
                             source=SOURCE_CAMERA) for p in seen]
            out.append((DetectionBatch(t + 0.03, "odom", SOURCE_CAMERA, cam), view))
    return out


def run_once(backend, batches, warmup):
    tracker = Tracker(TrackerParams(kalman_backend=backend, reorder_window=0.0))
    for batch, view in batches[:warmup]:
        tracker.update(batch, view)
    timed = batches[warmup:]
    t0 = time.perf_counter()
    for batch, view in timed:
        tracker.update(batch, view)
    elapsed = time.perf_counter() - t0
    return 1e3 * elapsed / len(timed), len(tracker.confirmed())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--people", type=int, default=20, help="people tracked (default 20)")
    parser.add_argument("--batches", type=int, default=300,
                        help="LiDAR batches per run after warm-up (default 300)")
    parser.add_argument("--repeats", type=int, default=7, help="runs per backend (default 7)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)

    warmup = 20          # LiDAR + camera batches until every track is confirmed
    batches = scenario(args.people, args.batches + warmup, args.seed)
    warmup_batches = sum(1 for b, _ in batches if b.stamp < 0.1 * warmup - 1e-9)
    rows = []
    with tqdm(total=args.repeats * len(KALMAN_BACKENDS), desc="bench_fusion", file=sys.stderr) as bar:
        for backend in KALMAN_BACKENDS:
            times, confirmed = [], 0
            for _ in range(args.repeats):
                ms, confirmed = run_once(backend, batches, warmup_batches)
                times.append(ms)
                bar.update()
            rows.append((backend, confirmed, statistics.median(times), min(times), max(times)))
    print(f"Fusion tracker, {args.people} people (+1 clutter detection), LiDAR 10 Hz + camera 5 Hz, "
          f"median of {args.repeats} runs x {len(batches) - warmup_batches} batches")
    print()
    print("| backend | confirmed tracks | ms per batch (median) | min | max | target |")
    print("|---|---|---|---|---|---|")
    for backend, confirmed, med, lo, hi in rows:
        ok = "met" if med < TARGET_MS else "missed"
        print(f"| {backend} | {confirmed} | {med:.3f} | {lo:.3f} | {hi:.3f} | "
              f"< {TARGET_MS} ms ({ok}) |")


if __name__ == "__main__":
    main()
