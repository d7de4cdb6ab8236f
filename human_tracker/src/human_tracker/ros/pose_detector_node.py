"""ROS glue of the camera person detector: colour + aligned depth + camera_info -> ``camera_people``.

Subscriptions (remap them): ``camera/color/image_raw`` (rgb8/bgr8/rgba8/bgra8/mono8),
``camera/aligned_depth_to_color/image_raw`` (16UC1 mm or 32FC1 m), ``camera/color/camera_info``,
synchronised with message_filters.ApproximateTimeSynchronizer. The callback only keeps the newest
synchronised frame; a worker thread processes it at most ``max_rate_hz`` times a second, so older frames
are dropped rather than queued. With a SinglePose model the worker also runs crops around candidate
people from ``people`` (human_tracker/People, fused tracks) and ``legs`` (human_tracker/Detections),
moved into the optical frame with tf2; without a transform it falls back to the full frame.

Publishes ``camera_people`` (human_tracker/Detections, SOURCE_CAMERA) in the colour image's optical
frame: position = the deprojected joint (x right, y down, z forward, m); covariance = row-major 2x2
over the optical frame's (x, z) (lateral, depth), m^2 -- not (x, y). An empty list means the camera
saw nobody only when ``coverage`` is COVERAGE_FULL; a frame without usable depth (the depth image
blind: fewer than ``min_valid_depth_fraction`` valid pixels, or a person seen in colour without valid
depth at the locating joint) is published with COVERAGE_PARTIAL ("no information") and a throttled
warning naming the depth topic. A depth image of another size than the colour image (same aspect) is
used rescaled, with a throttled warning. Also ``~markers`` (visualization_msgs/MarkerArray) and, with ``publish_debug_image``,
``~debug_image`` (rgb8 with keypoints, crops and joints).

A missing or wrong model, or a bad parameter, stops the node at startup (exit code 1) with the file
and the expected contract named. Bad frames are logged (throttled) and produce no output.
"""
from __future__ import annotations

import sys
import threading
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import cv2
import message_filters
import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Point
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from human_tracker.core.crop_planner import plan_crops
from human_tracker.core.depth_projection import FrameLocalisation, IntrinsicsError, localise_poses
from human_tracker.core.pose_estimator import ModelLoadError, PoseEstimate, PoseEstimator
from human_tracker.core.pose_params import PoseDetectorParams
from human_tracker.core.throttle import KindThrottle, counted
from human_tracker.core.types import SOURCE_CAMERA, DetectionBatch
from human_tracker.msg import Detections, People
from human_tracker.ros.conversions import (ImageEncodingError, camera_info_to_intrinsics, detections_to_msg,
                                           image_to_depth, image_to_rgb, numpy_to_image)
from social_common.params import ParameterError, from_mapping, topic_name_problem
from social_common.rotation import quaternion_to_matrix

#: Seconds between repeated warnings about the same problem.
LOG_THROTTLE_S = 5.0
#: Marker lifetime, s (they vanish when the camera stops).
MARKER_LIFETIME_S = 0.5
#: Colour images without a synchronised frame for this long trigger the "no camera_info" warning, s.
SYNC_WATCHDOG_S = 3.0
#: How long a TF lookup for candidates may wait, s.
TF_TIMEOUT_S = 0.02
TF_ERRORS = (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException)


def transform_to_matrix(transform: Any) -> np.ndarray:
    """geometry_msgs/Transform to a 4x4 homogeneous matrix."""
    q = transform.rotation
    t = transform.translation
    matrix = np.eye(4)
    matrix[:3, :3] = quaternion_to_matrix(np.array([q.x, q.y, q.z, q.w]))
    matrix[:3, 3] = [t.x, t.y, t.z]
    return matrix


def candidate_positions(msg: Any) -> np.ndarray:
    """(N, 3) positions of a People or Detections message, m, in its header frame."""
    items = msg.people if hasattr(msg, "people") else msg.detections
    return np.array([[p.position.x, p.position.y, p.position.z] for p in items], dtype=float).reshape(-1, 3)


def gather_candidates(buffer: Any, messages: Sequence[Any], target_frame: str, stamp: rospy.Time,
                      max_age_s: float) -> Tuple[List[Tuple[np.ndarray, np.ndarray]], List[str]]:
    """Candidate positions grouped with their transform into ``target_frame`` at ``stamp``.

    Parameters
    ----------
    buffer : tf2_ros.Buffer-like
        ``lookup_transform(target, source, time, timeout)``.
    messages : sequence of People / Detections (None entries are skipped)
    target_frame : str
        The colour optical frame.
    stamp : rospy.Time
        Image time; messages further than ``max_age_s`` from it are ignored.

    Returns
    -------
    groups : list of (positions (N, 3), camera_from_frame (4, 4))
    problems : list of str
        One line per message whose transform is missing (the caller falls back to the full frame).
    """
    groups, problems = [], []
    for msg in messages:
        if msg is None or abs((msg.header.stamp - stamp).to_sec()) > max_age_s:
            continue
        positions = candidate_positions(msg)
        if positions.size == 0:
            continue
        source = msg.header.frame_id
        try:
            tf = buffer.lookup_transform(target_frame, source, stamp, rospy.Duration(TF_TIMEOUT_S))
        except TF_ERRORS:
            try:  # robot-fixed frames: the latest transform is as good
                tf = buffer.lookup_transform(target_frame, source, rospy.Time(0), rospy.Duration(0))
            except TF_ERRORS as exc:
                problems.append(f"no TF {source} -> {target_frame} ({type(exc).__name__}: {exc})")
                continue
        groups.append((positions, transform_to_matrix(tf.transform)))
    return groups, problems


def markers_msg(header: Any, frame: FrameLocalisation) -> MarkerArray:
    """Spheres at the located people and the name of the joint used, for rviz."""
    markers: List[Marker] = [Marker(header=header, action=Marker.DELETEALL)]
    lifetime = rospy.Duration(MARKER_LIFETIME_S)
    located = [r for r in frame.results if r.detection is not None]
    for i, result in enumerate(located):
        position = Point(*(float(c) for c in result.detection.position))
        sphere = Marker(header=header, ns="camera_people", id=i, type=Marker.SPHERE, action=Marker.ADD,
                        lifetime=lifetime)
        sphere.pose.position = position
        sphere.pose.orientation.w = 1.0
        sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.25
        sphere.color = ColorRGBA(1.0, 0.5, 0.0, 0.4 + 0.6 * result.detection.confidence)
        text = Marker(header=header, ns="camera_people_joint", id=i, type=Marker.TEXT_VIEW_FACING,
                      action=Marker.ADD, lifetime=lifetime, text=result.joint.name)
        text.pose.position = Point(position.x, position.y - 0.3, position.z)
        text.pose.orientation.w = 1.0
        text.scale.z = 0.15
        text.color = ColorRGBA(1.0, 1.0, 1.0, 1.0)
        markers += [sphere, text]
    return MarkerArray(markers=markers)


def debug_image(rgb: np.ndarray, crops: Optional[Sequence[Tuple[int, int, int, int]]],
                frame: FrameLocalisation, keypoint_threshold: float) -> np.ndarray:
    """Copy of ``rgb`` with crops (blue), keypoints (green/red by threshold) and joints (yellow)."""
    out = rgb.copy()
    for u0, v0, u1, v1 in crops or []:
        cv2.rectangle(out, (u0, v0), (u1 - 1, v1 - 1), (0, 128, 255), 1)
    for result in frame.results:
        for (u, v), s in zip(result.pose.keypoints, result.pose.scores):
            if np.isfinite(u) and np.isfinite(v):
                colour = (0, 255, 0) if s >= keypoint_threshold else (255, 0, 0)
                cv2.circle(out, (int(round(u)), int(round(v))), 3, colour, -1)
        if result.joint is not None:
            u, v = (int(round(c)) for c in result.joint.uv)
            cv2.circle(out, (u, v), 7, (255, 255, 0), 2)
    return out


class PoseDetectorNode:
    """Wires the synchronised camera streams to the pose estimator, depth lookup and publishers."""

    def __init__(self, params: PoseDetectorParams, estimator: PoseEstimator) -> None:
        self.params = params
        self.estimator = estimator
        self._lock = threading.Lock()
        self._wake = threading.Condition(self._lock)
        self._latest: Optional[Tuple[Image, Image, CameraInfo]] = None
        self._started_wall = time.monotonic()
        self._last_colour_wall: Optional[float] = None
        self._last_sync_wall: Optional[float] = None
        self._last_stamp: Optional[rospy.Time] = None
        self._candidates: Dict[str, Any] = {"people": None, "legs": None}
        self._throttle = KindThrottle(LOG_THROTTLE_S)
        self.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

        self.pub = rospy.Publisher("camera_people", Detections, queue_size=5)
        self.marker_pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.debug_pub = (rospy.Publisher("~debug_image", Image, queue_size=1)
                          if params.publish_debug_image else None)
        colour = message_filters.Subscriber("camera/color/image_raw", Image, queue_size=2, buff_size=2 ** 24)
        depth = message_filters.Subscriber("camera/aligned_depth_to_color/image_raw", Image, queue_size=2,
                                           buff_size=2 ** 24)
        info = message_filters.Subscriber("camera/color/camera_info", CameraInfo, queue_size=2)
        self._topics = (colour.name, depth.name, info.name)
        colour.registerCallback(self._on_colour)
        self._sync = message_filters.ApproximateTimeSynchronizer([colour, depth, info], queue_size=5,
                                                                 slop=params.sync_slop_s)
        self._sync.registerCallback(self._on_frame)
        self._subs = [colour, depth, info]
        if estimator.needs_crops:
            if params.use_people:
                self._subs.append(rospy.Subscriber("people", People, self._on_candidates, "people",
                                                   queue_size=1))
            if params.use_legs:
                self._subs.append(rospy.Subscriber("legs", Detections, self._on_candidates, "legs",
                                                   queue_size=1))
        self._watchdog = rospy.Timer(rospy.Duration(1.0), self._check_sync)
        self._worker = threading.Thread(target=self._run, name="pose_detector_worker", daemon=True)
        self._worker.start()

    def _warn(self, kind: Any, message: str) -> None:
        """Throttled warning, one throttle per problem ``kind``, counting what it hid."""
        n = self._throttle(kind)
        if n is not None:
            rospy.logwarn(counted(message, n))

    # --- callbacks (cheap: store and return) ---------------------------------------------------------
    def _on_colour(self, _msg: Image) -> None:
        self._last_colour_wall = time.monotonic()

    def _on_frame(self, colour: Image, depth: Image, info: CameraInfo) -> None:
        with self._wake:
            self._latest = (colour, depth, info)  # an unprocessed older frame is dropped here
            self._last_sync_wall = time.monotonic()
            self._wake.notify()

    def _on_candidates(self, msg: Any, key: str) -> None:
        self._candidates[key] = msg

    def _check_sync(self, _event: Any) -> None:
        now = time.monotonic()
        colour_recent = self._last_colour_wall is not None and now - self._last_colour_wall < SYNC_WATCHDOG_S
        last_sync = self._last_sync_wall if self._last_sync_wall is not None else self._started_wall
        if colour_recent and now - last_sync > SYNC_WATCHDOG_S:
            rospy.logwarn_throttle(LOG_THROTTLE_S, "pose_detector: colour images arrive on "
                                   f"{self._topics[0]} but no synchronised depth ({self._topics[1]}) and "
                                   f"camera_info ({self._topics[2]}) for {SYNC_WATCHDOG_S:.0f} s: no output "
                                   "(is camera_info published? stamps within sync_slop_s?)")

    # --- worker ---------------------------------------------------------------------------------------
    def _run(self) -> None:
        period = 1.0 / self.params.max_rate_hz
        while not rospy.is_shutdown():
            with self._wake:
                while self._latest is None and not rospy.is_shutdown():
                    self._wake.wait(timeout=0.5)
                frame, self._latest = self._latest, None
            if frame is None:
                continue
            started = time.monotonic()
            try:
                self.process(*frame)
            except Exception as exc:  # a bug must not kill the worker silently
                n = self._throttle(("frame_failed", type(exc).__name__))
                if n is not None:
                    rospy.logerr(counted(f"pose_detector: frame failed: {type(exc).__name__}: {exc}", n))
            rest = period - (time.monotonic() - started)
            if rest > 0:
                time.sleep(rest)

    def process(self, colour: Image, depth: Image, info: CameraInfo) -> None:
        """Detect, locate and publish the people of one synchronised frame."""
        stamp = colour.header.stamp
        if self._last_stamp is not None and stamp < self._last_stamp:
            rospy.logwarn(f"pose_detector: image time went backwards ({self._last_stamp.to_sec():.3f} -> "
                          f"{stamp.to_sec():.3f} s): clearing TF buffer and candidates")
            self.tf_buffer.clear()
            self._candidates = {"people": None, "legs": None}
        self._last_stamp = stamp
        try:
            rgb = image_to_rgb(colour)
            depth_array = image_to_depth(depth)
            intrinsics = camera_info_to_intrinsics(info)
        except (ImageEncodingError, IntrinsicsError) as exc:
            self._warn(type(exc).__name__, f"pose_detector: frame skipped, no output: {exc}")
            return
        if depth_array.shape[:2] != rgb.shape[:2]:
            self._warn("depth_size", f"pose_detector: depth image {depth_array.shape[1]}x"
                                     f"{depth_array.shape[0]} on {self._topics[1]} differs from the colour "
                                     f"image {rgb.shape[1]}x{rgb.shape[0]} on {self._topics[0]}: depth "
                                     "pixels looked up rescaled (is the depth aligned to colour?)")
        crops = None
        if self.estimator.needs_crops:
            groups, problems = gather_candidates(self.tf_buffer, list(self._candidates.values()),
                                                 colour.header.frame_id, stamp,
                                                 self.params.candidate_max_age_s)
            for problem in problems:
                self._warn(("candidates", problem.split(" (")[0]), f"pose_detector: {problem}; full frame only")
            crops = plan_crops(groups, intrinsics, rgb.shape[1], rgb.shape[0], self.params)
        estimate: PoseEstimate = self.estimator.estimate(rgb, crops)
        frame = localise_poses(estimate.poses, depth_array, rgb.shape[:2], intrinsics, self.params)
        if frame.error:
            self._warn("frame_refused", f"pose_detector: frame refused, no output: {frame.error}")
            return
        if not frame.complete:
            kind = "depth_blind" if frame.depth_blind else "unlocated"
            self._warn(kind, f"pose_detector: no usable depth on {self._topics[1]}: "
                             f"{frame.incomplete_reason()}; publishing the frame as coverage PARTIAL "
                             "(no information, not 'nobody')")
        for result in frame.results:
            if result.detection is None:
                rospy.logdebug(f"pose_detector: person (score {result.pose.score:.2f}) dropped: "
                               f"{result.reason}")
        batch = DetectionBatch(stamp.to_sec(), colour.header.frame_id, SOURCE_CAMERA, frame.detections,
                               complete=frame.complete)
        self.pub.publish(detections_to_msg(batch, stamp))
        if self.marker_pub.get_num_connections() > 0:
            self.marker_pub.publish(markers_msg(colour.header, frame))
        if self.debug_pub is not None and self.debug_pub.get_num_connections() > 0:
            drawn = debug_image(rgb, crops, frame, self.params.keypoint_threshold)
            self.debug_pub.publish(numpy_to_image(drawn, "rgb8", colour.header.frame_id, stamp))


def main() -> None:
    """Entry point of the ``pose_detector`` node."""
    rospy.init_node("pose_detector")
    try:
        for key in ("camera/color/image_raw", "camera/aligned_depth_to_color/image_raw",
                    "camera/color/camera_info", "camera_people", "people", "legs"):
            problem = topic_name_problem(key, rospy.resolve_name(key), rospy.get_namespace())
            if problem:
                raise ParameterError(problem)
        params = from_mapping(PoseDetectorParams, rospy.get_param("~", {}), context=rospy.get_name())
        estimator = PoseEstimator.from_path(params.model_path, params)
    except (ParameterError, ModelLoadError) as exc:
        rospy.logfatal(f"pose_detector: {exc}")
        sys.exit(1)
    PoseDetectorNode(params, estimator)
    rospy.loginfo(f"pose_detector: {estimator.spec.kind} model {params.model_path} "
                  f"({estimator.spec.input_height or 'dynamic'}x{estimator.spec.input_width or 'dynamic'}), "
                  f"{'crops + full frame' if estimator.needs_crops else 'one pass per frame'}")
    rospy.spin()
