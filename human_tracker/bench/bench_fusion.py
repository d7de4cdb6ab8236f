#!/usr/bin/env python3
"""Benchmark of the fusion tracker: ms per Detections batch with N people tracked.

N people walk on a grid (each at its own constant velocity); LiDAR batches at 10 Hz carry one noisy
detection per person plus one clutter detection, every other batch is followed by a camera batch
(with its camera view, so the false-positive check runs). The tracker is warmed up until all N
tracks are confirmed, then each batch is timed. Prints a markdown table with the median over
repeated runs for the numpy backend (vectorised predict/update, state kept in filterpy) and the
filterpy backend (KalmanFilter.predict/update per track). ``--stages`` adds a table of where the
time of a numpy-backend batch goes (each stage timed with perf_counter around the tracker's own
functions; the wrappers add ~0.3 us per call, so the instrumented total exceeds the plain figure).
"""
import argparse
import contextlib
import math
import statistics
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np
from tqdm import tqdm

sys.path[:0] = [str(Path(__file__).resolve().parents[2] / p / "src") for p in ("human_tracker", "social_common")]

import human_tracker.core.tracker as tracker_module  # noqa: E402
from human_tracker.core.track import Track  # noqa: E402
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


def _load_average():
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "unknown"


def run_once(backend, batches, warmup):
    """(wall ms, CPU ms) per timed batch and the number of confirmed tracks at the end."""
    tracker = Tracker(TrackerParams(kalman_backend=backend, reorder_window=0.0))
    for batch, view in batches[:warmup]:
        tracker.update(batch, view)
    timed = batches[warmup:]
    t0, c0 = time.perf_counter(), time.process_time()
    for batch, view in timed:
        tracker.update(batch, view)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return 1e3 * wall / len(timed), 1e3 * cpu / len(timed), len(tracker.confirmed())


#: (stage, owner, attribute) timed by --stages; owner = class or module whose attribute is wrapped.
STAGES = [
    ("convert detections", Tracker, "_valid_detections"),
    ("predict all tracks", Tracker, "_predict"),
    ("deletion check", Tracker, "_delete_dead"),
    ("gate (S^-1, Mahalanobis)", tracker_module, "inverse_2x2"),
    ("gate (S^-1, Mahalanobis)", tracker_module, "mahalanobis_squared_inv"),
    ("gate (S^-1, Mahalanobis)", tracker_module, "mahalanobis_squared"),
    ("assignment", tracker_module, "assign"),
    ("KF update (matched)", Tracker, "_update"),
    ("hit bookkeeping", Track, "record_hit"),
    ("misses / camera FP check", Tracker, "_record_misses"),
    ("new tracks", tracker_module, "Track"),
    ("new tracks", Tracker, "_append"),
    ("total per batch", Tracker, "_apply"),
]


@contextlib.contextmanager
def stage_timers(acc):
    """Wrap every STAGES function so that its wall time is added to ``acc[stage]`` (s)."""
    originals = []

    def timed(stage, fn):
        def wrapper(*args, **kwargs):
            t0 = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                acc[stage] += time.perf_counter() - t0
        return wrapper

    try:
        for stage, owner, name in STAGES:
            fn = getattr(owner, name)
            originals.append((owner, name, fn))
            setattr(owner, name, timed(stage, fn))
        yield acc
    finally:
        for owner, name, fn in reversed(originals):
            setattr(owner, name, fn)


def stage_table(batches, warmup, repeats):
    """Median us per batch of every stage (numpy backend), as markdown lines."""
    per_run = []
    timed = batches[warmup:]
    for _ in range(repeats):
        tracker = Tracker(TrackerParams(reorder_window=0.0))
        for batch, view in batches[:warmup]:
            tracker.update(batch, view)
        acc = Counter()
        with stage_timers(acc):
            for batch, view in timed:
                tracker.update(batch, view)
        per_run.append({k: 1e6 * v / len(timed) for k, v in acc.items()})
    stages = list(dict.fromkeys(stage for stage, _, _ in STAGES))
    med = {k: statistics.median(r.get(k, 0.0) for r in per_run) for k in stages}
    lines = ["| stage (numpy backend) | us per batch (median) |", "|---|---|"]
    for k in stages[:-1]:
        lines.append(f"| {k} | {med[k]:.1f} |")
    other = med[stages[-1]] - sum(med[k] for k in stages[:-1])
    lines.append(f"| rest of the batch (result, stats, loop) | {other:.1f} |")
    lines.append(f"| **{stages[-1]}** (instrumented) | **{med[stages[-1]]:.1f}** |")
    return lines


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--people", type=int, default=20, help="people tracked (default 20)")
    parser.add_argument("--batches", type=int, default=300,
                        help="LiDAR batches per run after warm-up (default 300)")
    parser.add_argument("--repeats", type=int, default=7, help="runs per backend (default 7)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--stages", action="store_true",
                        help="also time each stage of a batch (numpy backend)")
    args = parser.parse_args(argv)

    warmup = 20          # LiDAR + camera batches until every track is confirmed
    batches = scenario(args.people, args.batches + warmup, args.seed)
    warmup_batches = sum(1 for b, _ in batches if b.stamp < 0.1 * warmup - 1e-9)
    rows = []
    with tqdm(total=args.repeats * len(KALMAN_BACKENDS), desc="bench_fusion", file=sys.stderr) as bar:
        for backend in KALMAN_BACKENDS:
            times, cpu_times, confirmed = [], [], 0
            for _ in range(args.repeats):
                ms, cpu_ms, confirmed = run_once(backend, batches, warmup_batches)
                times.append(ms)
                cpu_times.append(cpu_ms)
                bar.update()
            rows.append((backend, confirmed, statistics.median(times), min(times), max(times),
                         statistics.median(cpu_times)))
    print(f"Fusion tracker, {args.people} people (+1 clutter detection), LiDAR 10 Hz + camera 5 Hz, "
          f"median of {args.repeats} runs x {len(batches) - warmup_batches} batches")
    print()
    print("| backend | confirmed tracks | ms per batch (median, wall) | min | max | "
          "CPU ms per batch (median) | target |")
    print("|---|---|---|---|---|---|---|")
    for backend, confirmed, med, lo, hi, cpu in rows:
        ok = "met" if med < TARGET_MS else "missed"
        ok_cpu = "met" if cpu < TARGET_MS else "missed"
        print(f"| {backend} | {confirmed} | {med:.3f} | {lo:.3f} | {hi:.3f} | {cpu:.3f} | "
              f"< {TARGET_MS} ms (wall: {ok}, CPU: {ok_cpu}) |")
    print(f"\nload average while running: {_load_average()} (2-core VM shared with other jobs: "
          "wall time grows with load, the process's CPU time much less)")
    if args.stages:
        print()
        print("\n".join(stage_table(batches, warmup_batches, args.repeats)))


if __name__ == "__main__":
    main()
