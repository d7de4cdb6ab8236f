"""ROS glue of the ArUco camera-LiDAR calibration, live (node) and offline (bag). All logic lives in
human_tracker.core.calibration.

``calibrate_camera_lidar`` (installed from both nodes/ and scripts/, one entry point):

* without ``--bag`` it is a node: subscribes ``camera/color/image_raw`` + ``scan`` (paired by
  ApproximateTimeSynchronizer within ``max_pair_dt_s``) and ``camera/color/camera_info``; after
  ``frames`` usable pairs it writes ``~output_yaml`` and ``~output_launch``, logs the result and exits.
  Parameters: config/calibration.yaml (CalibrationParams) plus the two output paths and ``~force``.
* with ``--bag`` it reads a recorded bag without a ROS master, pairs every image with the scan nearest
  in time and writes the same outputs (``--help`` lists the options).

Output paths are checked before any data is read: their directory must exist and an existing file is
not replaced without ``--force`` (node: ``~force:=true``).
"""
from __future__ import annotations

import argparse
import bisect
import sys
import threading
from pathlib import Path
from typing import Any, List, Optional

import message_filters
import numpy as np
import rospy
import yaml
from sensor_msgs.msg import CameraInfo, Image, LaserScan

from human_tracker.core.calibration import (CalibrationAccumulator, CalibrationParams, CalibrationResult,
                                            MarkerDetector, OutputPathError, check_output_paths,
                                            front_distance, write_outputs)
from human_tracker.core.throttle import KindThrottle, counted
from human_tracker.ros.conversions import ImageEncodingError, image_to_numpy
from social_common.params import ParameterError, from_mapping

#: Private parameters of the node that are not calibration parameters.
OUTPUT_KEYS = {"output_yaml": "camera_lidar_calibration.yaml", "output_launch": "camera_lidar_tf.launch"}
#: Private bool parameter of the node: replace existing output files (the bag form's --force).
FORCE_KEY = "force"


def calibration_image(msg: Any) -> np.ndarray:
    """Image message to mono8 or RGB/BGR uint8 (the detector converts to grey)."""
    if msg.encoding not in ("mono8", "rgb8", "bgr8", "rgba8", "bgra8"):
        raise ImageEncodingError(f"calibration image encoding '{msg.encoding}' is not supported; "
                                 "use mono8, rgb8, bgr8, rgba8 or bgra8")
    array = image_to_numpy(msg)
    return array if array.ndim == 2 else np.ascontiguousarray(array[:, :, :3])


def add_pair(accumulator: CalibrationAccumulator, detector: MarkerDetector, image_msg: Any,
             scan_msg: Any) -> str:
    """Feed one image/scan pair; returns "" when used, else why it was skipped."""
    try:
        image = calibration_image(image_msg)
    except ImageEncodingError as exc:
        return str(exc)
    distance = front_distance(scan_msg.ranges, scan_msg.angle_min, scan_msg.angle_increment,
                              scan_msg.range_min, scan_msg.range_max, accumulator.params)
    return accumulator.add(detector.observe(image), distance)


def describe(result: CalibrationResult) -> str:
    """One line: offsets and their spread, m."""
    dx, dy, dz = result.offset_m
    sx, sy, sz = result.std_m
    return (f"camera in LiDAR frame: dx={dx:.4f}+-{sx:.4f} dy={dy:.4f}+-{sy:.4f} dz={dz:.4f}+-{sz:.4f} m "
            f"over {result.frames} frames, marker tilt {result.tilt_deg:.1f} deg")


class CalibrationNode:
    """Collects pairs until ``frames`` are used, then writes the outputs and signals shutdown."""

    def __init__(self, params: CalibrationParams, output_yaml: str, output_launch: str,
                 force: bool = False) -> None:
        self.params = params
        self.output_yaml, self.output_launch = output_yaml, output_launch
        self.force = force
        self.failed = False
        self.accumulator = CalibrationAccumulator(params)
        self.detector: Optional[MarkerDetector] = None
        self._lock = threading.Lock()
        self._throttle = KindThrottle(2.0)
        self.info_sub = rospy.Subscriber("camera/color/camera_info", CameraInfo, self._on_info, queue_size=1)
        image = message_filters.Subscriber("camera/color/image_raw", Image, queue_size=2, buff_size=2 ** 24)
        scan = message_filters.Subscriber("scan", LaserScan, queue_size=5)
        self.sync = message_filters.ApproximateTimeSynchronizer([image, scan], queue_size=10,
                                                                slop=params.max_pair_dt_s)
        self.sync.registerCallback(self._on_pair)
        self._subs = [image, scan]

    def _on_info(self, msg: Any) -> None:
        if self.detector is None and msg.K[0] > 0:
            self.detector = MarkerDetector(self.params, np.array(msg.K).reshape(3, 3), msg.D)
            rospy.loginfo(f"calibrate_camera_lidar: camera_info received ({msg.width}x{msg.height})")

    def _on_pair(self, image_msg: Any, scan_msg: Any) -> None:
        with self._lock:
            if self.detector is None:
                rospy.logwarn_throttle(5.0, "calibrate_camera_lidar: waiting for a calibrated camera_info on "
                                       f"{self.info_sub.name}")
                return
            if self.accumulator.done:
                return
            reason = add_pair(self.accumulator, self.detector, image_msg, scan_msg)
            if reason:
                n = self._throttle(reason.split(" (")[0].split(":")[0])   # one throttle per kind of reason
                if n is not None:
                    rospy.logwarn(counted(f"calibrate_camera_lidar: pair skipped: {reason}", n))
                return
            rospy.loginfo_throttle(2.0, f"calibrate_camera_lidar: {len(self.accumulator.offsets)}/"
                                   f"{self.params.frames} frames")
            if self.accumulator.done:
                self.finish()

    def finish(self) -> None:
        """Write the YAML and launch snippet and shut the node down."""
        result = self.accumulator.result()
        try:
            warnings = write_outputs(result, self.params, self.output_yaml, self.output_launch, self.force)
        except (OutputPathError, OSError) as exc:
            rospy.logerr(f"calibrate_camera_lidar: {describe(result)}; NOT written: {exc}")
            self.failed = True
            rospy.signal_shutdown("calibration not written")
            return
        for warning in warnings:
            rospy.logwarn(f"calibrate_camera_lidar: {warning}")
        rospy.loginfo(f"calibrate_camera_lidar: {describe(result)}; wrote {self.output_yaml} and "
                      f"{self.output_launch}")
        rospy.signal_shutdown("calibration done")


def parse_args(argv: Optional[List[str]] = None) -> argparse.Namespace:
    """Options of the offline (bag) form; without ``--bag`` the node form runs."""
    parser = argparse.ArgumentParser(
        prog="calibrate_camera_lidar", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Camera-LiDAR calibration with an ArUco marker on a box face (dx = d - z_a, dy = x_a).\n"
                    "With --bag: offline from a recorded bag (no ROS master). Without --bag: a ROS node on\n"
                    "camera/color/image_raw, camera/color/camera_info and scan, parameters from ~ (see\n"
                    "config/calibration.yaml) plus ~output_yaml and ~output_launch.")
    parser.add_argument("--bag", help="rosbag with images, camera_info and scans (offline form)")
    parser.add_argument("--image-topic", default="/camera/color/image_raw", help="colour or mono8 images")
    parser.add_argument("--info-topic", default="/camera/color/camera_info", help="camera_info of the images")
    parser.add_argument("--scan-topic", default="/scan", help="sensor_msgs/LaserScan")
    parser.add_argument("--params", help="YAML of calibration parameters (config/calibration.yaml)")
    parser.add_argument("--frames", type=int, help="override the number of frames averaged")
    parser.add_argument("--output-yaml", default=OUTPUT_KEYS["output_yaml"], help="transform YAML to write")
    parser.add_argument("--output-launch", default=OUTPUT_KEYS["output_launch"],
                        help="launch snippet to write")
    parser.add_argument("--force", action="store_true",
                        help="replace existing output files (refused otherwise)")
    return parser.parse_args(argv)


def run_bag(args: argparse.Namespace) -> int:
    """Offline form: calibrate from ``args.bag``; returns the exit code (0 ok, 1 no data, 2 bad input)."""
    import rosbag
    from tqdm import tqdm

    try:
        values = yaml.safe_load(Path(args.params).read_text()) if args.params else {}
        if args.frames is not None:
            values["frames"] = args.frames
        params = from_mapping(CalibrationParams, values, context=args.params or "")
    except (OSError, ParameterError, yaml.YAMLError) as exc:
        print(f"calibrate_camera_lidar: bad parameters: {exc}", file=sys.stderr)
        return 2
    try:
        check_output_paths([args.output_yaml, args.output_launch], args.force)
    except OutputPathError as exc:
        print(f"calibrate_camera_lidar: {exc}", file=sys.stderr)
        return 2
    if not Path(args.bag).is_file():
        print(f"calibrate_camera_lidar: bag {args.bag} not found", file=sys.stderr)
        return 2
    with rosbag.Bag(args.bag) as bag:
        scans = sorted(((m.header.stamp.to_sec(), m) for _, m, _ in bag.read_messages([args.scan_topic])),
                       key=lambda s: s[0])
        info = next((m for _, m, _ in bag.read_messages([args.info_topic])), None)
        n_images = bag.get_message_count(args.image_topic)
        if not scans or info is None or n_images == 0:
            print(f"calibrate_camera_lidar: bag needs {args.image_topic} ({n_images}), {args.info_topic} "
                  f"({'found' if info else 'none'}) and {args.scan_topic} ({len(scans)})", file=sys.stderr)
            return 1
        stamps = [s[0] for s in scans]
        detector = MarkerDetector(params, np.array(info.K).reshape(3, 3), info.D)
        acc = CalibrationAccumulator(params)
        skipped: dict = {}
        for _, image, _ in tqdm(bag.read_messages([args.image_topic]), total=n_images, desc="pairs",
                                disable=None):
            t = image.header.stamp.to_sec()
            i = bisect.bisect_left(stamps, t)
            near = min((j for j in (i - 1, i) if 0 <= j < len(stamps)), key=lambda j: abs(stamps[j] - t))
            if abs(stamps[near] - t) > params.max_pair_dt_s:
                reason = f"no scan within {params.max_pair_dt_s} s"
            else:
                reason = add_pair(acc, detector, image, scans[near][1])
            if reason:
                skipped[reason] = skipped.get(reason, 0) + 1
            if acc.done:
                break
    for reason, count in skipped.items():
        print(f"calibrate_camera_lidar: {count} image(s) skipped: {reason}", file=sys.stderr)
    result = acc.result()
    if result is None:
        print("calibrate_camera_lidar: no usable image/scan pair", file=sys.stderr)
        return 1
    if not acc.done:
        print(f"calibrate_camera_lidar: only {result.frames} of {params.frames} frames usable",
              file=sys.stderr)
    try:
        warnings = write_outputs(result, params, args.output_yaml, args.output_launch, args.force)
    except (OutputPathError, OSError) as exc:
        print(f"calibrate_camera_lidar: {describe(result)}; NOT written: {exc}", file=sys.stderr)
        return 2
    for warning in warnings:
        print(f"calibrate_camera_lidar: warning: {warning}", file=sys.stderr)
    print(f"{describe(result)}\nwrote {args.output_yaml} and {args.output_launch}")
    return 0


def run_node() -> None:
    """Live form: the ROS node (parameters from ~)."""
    rospy.init_node("calibrate_camera_lidar")
    values = dict(rospy.get_param("~", {}))
    outputs = {key: str(values.pop(key, default)) for key, default in OUTPUT_KEYS.items()}
    force = values.pop(FORCE_KEY, False)
    try:
        if not isinstance(force, bool):
            raise ParameterError(f"parameter {rospy.get_name()}/{FORCE_KEY} must be a bool, got {force!r}")
        params = from_mapping(CalibrationParams, values, context=rospy.get_name())
        check_output_paths([outputs["output_yaml"], outputs["output_launch"]], force)
    except (ParameterError, OutputPathError) as exc:
        rospy.logfatal(f"calibrate_camera_lidar: {exc}")
        sys.exit(1)
    node = CalibrationNode(params, outputs["output_yaml"], outputs["output_launch"], force)
    rospy.spin()
    if node.failed:
        sys.exit(1)


def main(argv: Optional[List[str]] = None) -> None:
    """Entry point of ``calibrate_camera_lidar``: the bag form with --bag or --help, else the node."""
    argv = rospy.myargv(sys.argv)[1:] if argv is None else argv
    if any(a in ("--bag", "-h", "--help") or a.startswith("--bag=") for a in argv):
        sys.exit(run_bag(parse_args(argv)))  # --help prints and exits inside parse_args
    run_node()
