#!/usr/bin/env python3
"""Benchmark of the camera person detector: milliseconds per 640x480 frame, split into stages.

Stages: preprocess (crop + letterbox resize + cast), inference (onnxruntime), postprocess (decode,
duplicate suppression, joint choice, depth lookup, deprojection, covariance). Models: generated ONNX
models of the MultiPose and SinglePose contracts (test/unit/movenet_fixtures.py, written to a temporary
directory) and, when ../shared/models holds them, the real MoveNet SinglePose Lightning int8 and its
dequantised fp32 build. SinglePose rows are run on the full frame alone and with two crops (as with two
LiDAR candidates). The frame is the street photo of ../shared/images resized to 640x480 when present
(else a synthetic frame); the depth is a synthetic 16UC1 image. Prints a markdown table of the median
over --frames runs (after --warmup runs).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

try:
    import human_tracker  # noqa: F401 - found through the devel space when built
except ImportError:  # run straight from the source tree
    sys.path[:0] = [str(Path(__file__).resolve().parents[2] / p / "src") for p in ("human_tracker", "social_common")]
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "test" / "unit"))

import cv2  # noqa: E402

from human_tracker.core.depth_projection import Intrinsics, localise_poses  # noqa: E402
from human_tracker.core.pose_estimator import PoseEstimator  # noqa: E402
from human_tracker.core.pose_params import PoseDetectorParams  # noqa: E402
from movenet_fixtures import draw_dot, make_multipose_model, make_singlepose_model  # noqa: E402

WIDTH, HEIGHT = 640, 480
K = Intrinsics.from_k([615.0, 0, 320.0, 0, 615.0, 240.0, 0, 0, 1], WIDTH, HEIGHT)
# Two candidate columns on the street photo scaled to 640x480 (the two standing men).
CROPS = [(86, 136, 178, 376), (189, 152, 298, 408)]
REAL_MODELS = ("movenet_singlepose_lightning_int8_4.onnx",
               "movenet_singlepose_lightning_int8_4_dequantized_fp32.onnx")


def shared_dir() -> Path:
    env = os.environ.get("SOCIAL_NAV_SHARED")
    return Path(env) if env else Path(__file__).resolve().parents[3] / "shared"


def bench_frame() -> tuple:
    """(rgb uint8 640x480, depth uint16 mm, description)."""
    photo = shared_dir() / "images" / "street_3people_usgov_pd.jpg"
    depth = np.full((HEIGHT, WIDTH), 3000, np.uint16)
    depth[::7, ::5] = 0  # some holes
    if photo.is_file():
        rgb = cv2.resize(cv2.imread(str(photo)), (WIDTH, HEIGHT), interpolation=cv2.INTER_AREA)[:, :, ::-1]
        return np.ascontiguousarray(rgb), depth, "street photo resized to 640x480"
    rgb = np.zeros((HEIGHT, WIDTH, 3), np.uint8)
    draw_dot(rgb, 130, 300, 0, 6)
    draw_dot(rgb, 240, 300, 1, 6)
    return rgb, depth, "synthetic 640x480 frame (photos absent)"


def time_model(estimator: PoseEstimator, rgb, depth, crops, params, frames: int, warmup: int) -> np.ndarray:
    """Median seconds per frame of (preprocess, inference, postprocess, total) and the passes."""
    rows = []
    for i in range(warmup + frames):
        estimate = estimator.estimate(rgb, crops)
        t0 = time.perf_counter()
        localise_poses(estimate.poses, depth, rgb.shape[:2], K, params)
        locate = time.perf_counter() - t0
        t = estimate.timing
        if i >= warmup:
            rows.append([t.preprocess_s, t.inference_s, t.postprocess_s + locate,
                         t.preprocess_s + t.inference_s + t.postprocess_s + locate, estimate.passes])
    return np.median(np.array(rows), axis=0)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--frames", type=int, default=40, help="timed frames per row (median)")
    parser.add_argument("--warmup", type=int, default=3, help="untimed frames first")
    parser.add_argument("--threads", type=int, default=1, help="onnxruntime intra-op threads (node default 1)")
    args = parser.parse_args(argv)
    params = PoseDetectorParams(intra_op_threads=args.threads)
    rgb, depth, frame_name = bench_frame()
    with tempfile.TemporaryDirectory(prefix="bench_pose_") as tmp:
        cases = [("generated MultiPose (dynamic input, 256x192)", make_multipose_model(Path(tmp) / "m.onnx"), None),
                 ("generated SinglePose 192 uint8, full frame", make_singlepose_model(Path(tmp) / "s.onnx"), None),
                 ("generated SinglePose 192 uint8, full frame + 2 crops", Path(tmp) / "s.onnx",
                  [(0, 0, WIDTH, HEIGHT)] + CROPS)]
        for name in REAL_MODELS:
            path = shared_dir() / "models" / name
            label = "real SinglePose Lightning " + ("int8" if "fp32" not in name else "fp32 (dequantised)")
            if path.is_file():
                cases += [(f"{label}, full frame", path, None),
                          (f"{label}, full frame + 2 crops", path, [(0, 0, WIDTH, HEIGHT)] + CROPS)]
            else:
                print(f"(skipped {label}: {path} not present)", file=sys.stderr)
        results = []
        for label, path, crops in tqdm(cases, desc="models", disable=None):
            estimator = PoseEstimator.from_path(str(path), params)
            results.append((label, time_model(estimator, rgb, depth, crops, params, args.frames, args.warmup)))
    print(f"\nPose detector, ms per frame ({frame_name}; median of {args.frames} frames; "
          f"onnxruntime {args.threads} thread(s); postprocess includes depth lookup and deprojection)\n")
    print("| model | passes | preprocess ms | inference ms | postprocess ms | total ms |")
    print("|---|---|---|---|---|---|")
    for label, (pre, inf, post, total, passes) in results:
        print(f"| {label} | {int(passes)} | {pre * 1e3:.2f} | {inf * 1e3:.2f} | {post * 1e3:.2f} | {total * 1e3:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
