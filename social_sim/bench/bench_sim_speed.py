#!/usr/bin/env python3
"""Benchmark: simulated seconds per wall second of the social_sim core on one core (markdown table).

Default: the crowd world (10 social-force walkers, LD19 scan 450 beams at 10 Hz, camera at 10 Hz,
dt = 0.05 s), plus the same world with a 768-beam 270 deg scanner and the cluttered training world;
median of repeated runs, then a per-component cost table. Target: >= 10x real time.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")     # one core, before numpy is imported

import dataclasses  # noqa: E402
import math  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from tqdm import tqdm  # noqa: E402

PKG = Path(__file__).resolve().parents[1]
ROOT = PKG.parent
sys.path[:0] = [str(PKG / "src"), str(ROOT / "human_tracker" / "src"), str(ROOT / "social_common" / "src")]

from social_sim.core.scenario import load_scenario  # noqa: E402
from social_sim.core.simulation import Simulation  # noqa: E402


def sim_speed(scenario, duration: float) -> float:
    """Simulated seconds per wall second of one run with the robot driving a slow curve."""
    sim = Simulation(scenario)
    t0 = time.perf_counter()
    for _ in sim.run(duration, controller=lambda s: (0.4, 0.1)):
        pass
    return duration / (time.perf_counter() - t0)


def component_costs(scenario, calls: int) -> list[tuple[str, float, float]]:
    """(component, median microseconds per call, calls per simulated second)."""
    sim = Simulation(scenario)
    for _ in sim.run(2.0):
        pass
    cam = sim.camera
    parts = {
        "robot step": (lambda: sim.robot.step(sim.time, sim.dt, sim.world, sim.crowd.positions, sim.crowd.ids),
                       1.0 / sim.dt),
        "pedestrians step (social force + gait)": (
            lambda: sim.crowd.step(sim.time, sim.dt, np.array([sim.robot.state.x, sim.robot.state.y]),
                                   sim.robot.velocity_map, 0.2), 1.0 / sim.dt),
        f"LiDAR scan ({scenario.lidar.num_beams} beams)": (lambda: sim._scan(sim.time), scenario.lidar.rate_hz),
        "camera frame": (lambda: cam.capture(sim.time, sim.camera_pose(), sim.crowd.positions, sim.crowd.ids,
                                             *sim._cam_segs, sim._cam_circles), scenario.camera.rate_hz),
    }
    rows = []
    for name, (fn, per_s) in parts.items():
        samples = []
        for _ in range(calls):
            t0 = time.perf_counter()
            fn()
            samples.append(time.perf_counter() - t0)
        rows.append((name, statistics.median(samples) * 1e6, per_s))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--scenario", type=Path, default=PKG / "worlds" / "crowd_hall.yaml",
                        help="main scenario YAML (default: worlds/crowd_hall.yaml)")
    parser.add_argument("--duration", type=float, default=15.0, help="simulated seconds per run (default 15)")
    parser.add_argument("--repeats", type=int, default=5, help="runs per configuration (default 5)")
    parser.add_argument("--calls", type=int, default=200, help="calls per component timing (default 200)")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})

    base = load_scenario(args.scenario)
    wide = dataclasses.replace(base, lidar=dataclasses.replace(base.lidar, fov=math.radians(270.0), num_beams=768))
    clutter = load_scenario(PKG / "worlds" / "leg_training_clutter.yaml")
    configs = [(f"{base.name}: {len(base.pedestrians)} people, LD19 450 beams, camera", base),
               (f"{base.name}: {len(base.pedestrians)} people, 768 beams / 270 deg, camera", wide),
               (f"{clutter.name}: {len(clutter.pedestrians)} people, {len(clutter.world.circles)} clutter circles, "
                "LD19, camera", clutter)]
    results = []
    with tqdm(total=len(configs) * args.repeats, desc="runs", file=sys.stderr) as bar:
        for name, scenario in configs:
            speeds = []
            for _ in range(args.repeats):
                speeds.append(sim_speed(scenario, args.duration))
                bar.update()
            results.append((name, speeds))

    print(f"### social_sim speed (one core, dt = {base.dt} s, {args.duration:g} simulated s per run, "
          f"median of {args.repeats})\n")
    print("| configuration | sim s / wall s (median) | min | max | >= 10x |")
    print("|---|---|---|---|---|")
    for name, speeds in results:
        med = statistics.median(speeds)
        print(f"| {name} | {med:.1f} | {min(speeds):.1f} | {max(speeds):.1f} | {'yes' if med >= 10 else 'NO'} |")
    print(f"\n### Per-component cost ({base.name}, median of {args.calls} calls)\n")
    print("| component | us per call | calls per sim s | share of one wall s at 1x |")
    print("|---|---|---|---|")
    for name, us, per_s in component_costs(base, args.calls):
        print(f"| {name} | {us:.0f} | {per_s:g} | {us * per_s / 1e6 * 100:.1f} % |")


if __name__ == "__main__":
    main()
