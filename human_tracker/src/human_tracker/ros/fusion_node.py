"""ROS glue of the fusion tracker: ``legs`` + ``camera_people`` -> ``people`` and ``~markers``.

Loads the parameters (refusing unknown keys and topics that resolve to nothing), transforms each
Detections batch into ``fixed_frame`` with TF at the batch's stamp, hands it to the ROS-free
:class:`~human_tracker.core.tracker.Tracker` and publishes the confirmed tracks. Missing or stale TF
drops the batch with a throttled warning; the node keeps running.

Bad input (each kind of problem has its own throttle; every warning names the topic and counts what
the throttle hid): a batch stamped 0 (unset header) is dropped; detections farther than
``max_detection_range`` from their sensor are dropped; a batch off the tracker's time line is not
used (logged with its own stamp); a camera frame whose ``coverage`` is ``COVERAGE_PARTIAL`` (no
usable depth) updates tracks but counts no camera misses. Once ``legs`` has been heard from, its
silence for ``legs_timeout`` (the leg detector died or hangs) stops the ``people`` output until legs
arrive again: an empty People means "nobody here", which camera frames alone cannot say outside their
narrow view; the navigator's people watchdog then stops the robot. ``people`` is never stamped 0, and while
batches arrive it is stamped on their time line (the minimum-rate timer uses ROS time only once no
batch has been applied for ``max_future_jump`` seconds).
"""
from __future__ import annotations

import dataclasses
import math
import threading
import time
from typing import Any, List, Optional

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Point, Vector3
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from human_tracker.core.bag_replay import detections_from_msg
from human_tracker.core.throttle import KindThrottle, counted
from human_tracker.core.track import TrackState
from human_tracker.core.tracker import (REJECTED_OFF_TIME_LINE, RESET_CLOCK_JUMP, CameraView, Tracker,
                                        drop_implausible)
from human_tracker.core.tracker_params import FusionNodeParams, TrackerParams
from human_tracker.core.transform_buffer import RigidTransform, transform_batch
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR
from human_tracker.msg import Detections, People, Person
from social_common.params import ParameterError, from_mapping, topic_name_problem
from social_common.rotation import quaternion_from_yaw

#: Seconds between repeats of the same warning.
WARN_PERIOD = 5.0
#: Covariance ellipse drawn at this many standard deviations.
ELLIPSE_SIGMA = 2.0


def load_params(raw: dict, context: str) -> tuple:
    """Split the private parameter dict into (TrackerParams, FusionNodeParams), both validated."""
    node_keys = {f.name for f in dataclasses.fields(FusionNodeParams)}
    tracker_keys = {f.name for f in dataclasses.fields(TrackerParams)}
    unknown = sorted(set(raw) - node_keys - tracker_keys)
    if unknown:
        raise ParameterError(f"unknown parameter(s) {', '.join(f'{context}/{k}' for k in unknown)}")
    return (from_mapping(TrackerParams, {k: v for k, v in raw.items() if k in tracker_keys}, context),
            from_mapping(FusionNodeParams, {k: v for k, v in raw.items() if k in node_keys}, context))


def rigid_transform_from_msg(msg: Any) -> RigidTransform:
    """geometry_msgs/TransformStamped to the core's RigidTransform."""
    t, q = msg.transform.translation, msg.transform.rotation
    return RigidTransform.from_quaternion([t.x, t.y, t.z], [q.x, q.y, q.z, q.w],
                                          msg.header.frame_id, msg.child_frame_id)


def people_msg(tracks: List[TrackState], stamp: rospy.Time, frame: str) -> People:
    """Confirmed tracks to human_tracker/People."""
    msg = People()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    for t in tracks:
        p = Person()
        p.id = t.track_id
        p.position = Point(float(t.state[0]), float(t.state[1]), 0.0)
        p.velocity = Vector3(float(t.state[2]), float(t.state[3]), 0.0)
        p.covariance = [float(c) for c in t.covariance.reshape(16)]
        p.confidence = float(t.confidence)
        p.sources = int(t.sources)
        p.is_static = bool(t.is_static)
        msg.people.append(p)
    return msg


def marker_array(tracks: List[TrackState], stamp: rospy.Time, frame: str) -> MarkerArray:
    """Position, velocity arrow, id text and covariance ellipse per track (old markers cleared)."""
    out = MarkerArray()
    clear = Marker()
    clear.action = Marker.DELETEALL
    out.markers.append(clear)
    for t in tracks:
        x, y, vx, vy = (float(v) for v in t.state)
        colour = ColorRGBA(0.2, 0.4, 1.0, 0.9) if t.is_static else ColorRGBA(1.0, 0.4, 0.1, 0.9)

        def marker(ns: str, kind: int) -> Marker:
            m = Marker()
            m.header.stamp, m.header.frame_id = stamp, frame
            m.ns, m.id, m.type, m.action = ns, t.track_id, kind, Marker.ADD
            m.pose.orientation.w = 1.0
            m.color = colour
            return m

        body = marker("position", Marker.CYLINDER)
        body.pose.position = Point(x, y, 0.9)
        body.scale = Vector3(0.3, 0.3, 1.8)
        arrow = marker("velocity", Marker.ARROW)
        arrow.points = [Point(x, y, 1.0), Point(x + vx, y + vy, 1.0)]
        arrow.scale = Vector3(0.05, 0.1, 0.1)
        text = marker("id", Marker.TEXT_VIEW_FACING)
        text.pose.position = Point(x, y, 2.1)
        text.scale.z = 0.3
        text.color = ColorRGBA(1.0, 1.0, 1.0, 1.0)
        text.text = f"{t.track_id} ({t.confidence:.2f})"
        evals, evecs = np.linalg.eigh(t.covariance[:2, :2])
        yaw = math.atan2(evecs[1, 1], evecs[0, 1])              # along the major axis
        ellipse = marker("covariance", Marker.CYLINDER)
        ellipse.pose.position = Point(x, y, 0.02)
        o = ellipse.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_yaw(yaw)
        axes = 2.0 * ELLIPSE_SIGMA * np.sqrt(np.maximum(evals, 1e-6))
        ellipse.scale = Vector3(float(axes[1]), float(axes[0]), 0.02)
        ellipse.color.a = 0.4
        out.markers.extend([body, arrow, text, ellipse])
    return out


class FusionNode:
    """The ``fusion`` node; see the module docstring."""

    def __init__(self) -> None:
        name = rospy.get_name()
        raw = rospy.get_param("~", {})
        self.params, self.node_params = load_params(raw, name)
        self.frame = self.node_params.fixed_frame.lstrip("/")
        self.tracker = Tracker(self.params)
        self._lock = threading.Lock()
        self._last_published: Optional[float] = None
        self._last_publish_time = 0.0
        self._last_applied_wall = -math.inf              # time.monotonic() of the last applied batch
        self._last_legs: Optional[float] = None            # ROS time the last legs message arrived
        self.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self._throttle = KindThrottle(WARN_PERIOD)
        self.topics = {SOURCE_LIDAR: rospy.resolve_name("legs"),
                       SOURCE_CAMERA: rospy.resolve_name("camera_people")}
        self.pub_people = rospy.Publisher("people", People, queue_size=10)
        self.pub_markers = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.subs = [rospy.Subscriber("legs", Detections, self._on_batch, SOURCE_LIDAR, queue_size=10),
                     rospy.Subscriber("camera_people", Detections, self._on_batch, SOURCE_CAMERA,
                                      queue_size=10)]
        period = 1.0 / self.node_params.min_publish_rate_hz
        self.timer = rospy.Timer(rospy.Duration(period), self._on_timer, reset=True)
        rospy.loginfo("%s: tracking in %s (gate p=%.3f, confirm after %d hits, reorder window %.2f s)",
                      name, self.frame, self.params.gate_probability, self.params.confirm_hits,
                      self.params.reorder_window)

    # --- callbacks -----------------------------------------------------------------------------
    def _warn(self, kind: Any, message: str, count: int = 1) -> None:
        """Throttled warning, one throttle per ``kind``, counting what it hid."""
        n = self._throttle(kind, count)
        if n is not None:
            rospy.logwarn(counted(message, n))

    def _on_batch(self, msg: Detections, source: int) -> None:
        topic = self.topics[source]
        if source == SOURCE_LIDAR:
            self._last_legs = rospy.get_time()           # alive, whatever the batch holds
        batch = detections_from_msg(msg, source)
        if not batch.frame_id:
            self._warn(("empty_frame", source), f"{topic} batch has an empty frame_id: dropped")
            return
        if msg.header.stamp.is_zero():
            self._warn(("zero_stamp", source), f"{topic} batch stamped 0 (header.stamp unset): dropped")
            return
        batch, far = drop_implausible(batch, self.params.max_detection_range)
        if far:
            self._warn(("implausible_range", source),
                       f"{topic} batch at {batch.stamp:.3f}: {far} detection(s) farther than "
                       f"max_detection_range {self.params.max_detection_range} m from the sensor "
                       "dropped", far)
        try:
            tf_msg = self.tf_buffer.lookup_transform(self.frame, batch.frame_id, msg.header.stamp,
                                                     rospy.Duration(self.node_params.tf_timeout))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException,
                tf2_ros.ExtrapolationException, tf2_ros.TransformException) as exc:
            self._warn(("no_tf", source), f"{topic} batch at {batch.stamp:.3f} dropped: no TF "
                                          f"{batch.frame_id} -> {self.frame} ({exc})")
            return
        transform = rigid_transform_from_msg(tf_msg)
        fixed = transform_batch(batch, transform, self.frame)
        # D1: a frame that could not have seen every person (batch.complete False, from the message's
        # coverage) is no evidence that nobody is there: the tracker counts no misses for it.
        view = (CameraView.from_optical_frame(transform.rotation, transform.translation, self.params)
                if source == SOURCE_CAMERA else None)
        with self._lock:
            results = self.tracker.submit(fixed, view)
            self._after_update(results)

    def _on_timer(self, _event: Any) -> None:
        now = rospy.Time.now().to_sec()
        with self._lock:
            if self.tracker.time is not None and now < self.tracker.time - self.params.clock_jump_back:
                rospy.logwarn("ROS time jumped back to %.3f (tracker at %.3f): tracker reset",
                              now, self.tracker.time)
                self.tracker.reset("ros_time_jump")
                self._last_published = None
            results = self.tracker.flush(now - self.params.reorder_window)
            self._after_update(results)
            period = 1.0 / self.node_params.min_publish_rate_hz
            if not results and rospy.get_time() - self._last_publish_time >= 0.9 * period:
                stamp = max(now - self.params.reorder_window, self.tracker.time or 0.0)
                if (self.tracker.time is not None
                        and stamp > self.tracker.time + self.params.max_future_jump
                        and time.monotonic() - self._last_applied_wall < self.params.max_future_jump):
                    # Batches still arrive, on a time line far from ROS time's (a bag played without
                    # /clock, a clock jump being confirmed): stay on the tracker's. (Sensors silent
                    # for longer: ROS time, an empty list once the tracks are older than max_age.)
                    stamp = self.tracker.time
                self._publish(stamp)

    # --- helpers (called with the lock held) ---------------------------------------------------
    def _after_update(self, results: list) -> None:
        p = self.params
        for r in results:
            topic = self.topics.get(r.source, f"source {r.source}")
            if r.status == REJECTED_OFF_TIME_LINE:
                ahead = r.stamp - r.tracker_time
                where = (f"{ahead:.3f} s ahead of (max_future_jump {p.max_future_jump} s)" if ahead > 0
                         else f"{-ahead:.3f} s behind (clock_jump_back {p.clock_jump_back} s)")
                self._warn((r.status, r.source, ahead > 0),
                           f"{topic} batch stamped {r.stamp:.3f} not used: {where} the tracker's time "
                           f"{r.tracker_time:.3f}; {r.evidence} of {p.clock_jump_confirm} consecutive "
                           "agreeing batches needed to accept a clock jump")
            elif not r.applied:
                self._warn((r.status, r.source), f"{topic} batch stamped {r.stamp:.3f} rejected: "
                                                 f"{r.status} (totals: {dict(self.tracker.stats)})")
            elif r.status == RESET_CLOCK_JUMP:
                rospy.logwarn("tracker reset: clock jump to %.3f (%s) confirmed by %d consecutive "
                              "batches; tracking restarts", r.stamp, topic, r.evidence)
                self._last_published = None
            if r.ignored_detections:
                self._warn(("non_finite", r.source), f"{topic} batch stamped {r.stamp:.3f}: "
                                                     f"{r.ignored_detections} non-finite detection(s) "
                                                     "ignored", r.ignored_detections)
        if any(r.applied for r in results):
            self._last_applied_wall = time.monotonic()
            self._publish(self.tracker.time)

    def _legs_silent(self) -> bool:
        """The leg detector was heard from and has been silent for longer than legs_timeout (warned)."""
        timeout, last = self.node_params.legs_timeout, self._last_legs
        if timeout <= 0.0 or last is None:
            return False
        silent = rospy.get_time() - last
        if silent < 0.0:                                   # ROS time went back: start the count again
            self._last_legs = rospy.get_time()
            return False
        if silent > timeout:
            self._warn("legs_silent", f"no {self.topics[SOURCE_LIDAR]} for {silent:.2f} s (legs_timeout "
                                      f"{timeout} s): people not published until the leg detector is back")
            return True
        return False

    def _publish(self, stamp: float) -> None:
        if self._legs_silent():
            return
        if self._last_published is not None and stamp < self._last_published:
            if self._last_published - stamp > self.params.clock_jump_back:
                self._last_published = None                    # clock jumped back: start over
            else:
                stamp = self._last_published                   # keep output stamps monotonic
        if stamp is None or not stamp > 0.0:
            return                                             # never stamp People at 0 / unset
        clamped = self.tracker.stats["clamped_speed"]
        tracks = self.tracker.confirmed(stamp)
        clamped = self.tracker.stats["clamped_speed"] - clamped
        if clamped:
            self._warn("implausible_speed", f"{clamped} person(s) faster than max_speed "
                                            f"{self.params.max_speed} m/s: speed limited to it",
                       clamped)
        ros_stamp = rospy.Time.from_sec(stamp)
        self.pub_people.publish(people_msg(tracks, ros_stamp, self.frame))
        if self.pub_markers.get_num_connections():
            self.pub_markers.publish(marker_array(tracks, ros_stamp, self.frame))
        self._last_published = stamp
        self._last_publish_time = rospy.get_time()


def main() -> None:
    """Entry point of ``nodes/fusion``."""
    rospy.init_node("fusion")
    try:
        for key in ("legs", "camera_people", "people"):
            problem = topic_name_problem(key, rospy.resolve_name(key), rospy.get_namespace())
            if problem:
                raise ParameterError(problem)
        FusionNode()
    except ParameterError as exc:
        rospy.logfatal("fusion: %s", exc)
        raise SystemExit(1)
    rospy.spin()
