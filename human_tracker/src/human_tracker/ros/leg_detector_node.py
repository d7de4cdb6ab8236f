"""ROS glue of the leg detector: ``scan`` (sensor_msgs/LaserScan) -> ``legs`` (human_tracker/Detections)
and ``~markers`` (visualization_msgs/MarkerArray). All logic lives in human_tracker.core.leg_detector.

Parameters come from the private namespace (see config/leg_detector.yaml); a bad or unknown one is
logged by name and the node exits non-zero. A malformed scan (empty, beam count inconsistent with
its angles) or a scan without valid beams gets a throttled warning and an empty Detections message.
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import List

import numpy as np
import rospy
from geometry_msgs.msg import Point
from sensor_msgs.msg import LaserScan
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from human_tracker.core.leg_classifier import LegClassifier, LegModelError, default_model_path
from human_tracker.core.leg_detector import LegDetectionResult, LegDetector
from human_tracker.core.leg_params import LegDetectorParams
from human_tracker.core.scan import scan_from_message
from human_tracker.core.throttle import KindThrottle, counted
from human_tracker.core.types import SOURCE_LIDAR
from human_tracker.msg import Detection as DetectionMsg
from human_tracker.msg import Detections
from social_common.params import ParameterError, from_mapping, topic_name_problem

#: Seconds between repeated warnings about bad scans.
LOG_THROTTLE_S = 5.0
#: Lifetime of the markers (s), so they vanish when scans stop.
MARKER_LIFETIME_S = 0.5


def resolve_model_path(configured: str) -> Path:
    """``model_path`` parameter, or the package's models/leg_classifier.onnx when empty."""
    if configured:
        return Path(configured).expanduser()
    try:
        import rospkg  # noqa: PLC0415 - only to locate the installed package

        return Path(rospkg.RosPack().get_path("human_tracker")) / "models" / "leg_classifier.onnx"
    except Exception:  # rospkg missing or package not on ROS_PACKAGE_PATH: use the source tree
        return default_model_path()


def detections_msg(header, result: LegDetectionResult) -> Detections:
    """``human_tracker/Detections`` of the persons in ``result``, stamped and framed like the scan."""
    out = Detections(header=header)
    for person in result.people:
        out.detections.append(DetectionMsg(
            position=Point(*person.position), covariance=person.covariance.ravel().tolist(),
            confidence=person.confidence, source=SOURCE_LIDAR))
    return out


def markers_msg(header, result: LegDetectionResult) -> MarkerArray:
    """Leg clusters (points coloured by leg probability) and persons (cylinders) for rviz."""
    markers: List[Marker] = [Marker(header=header, action=Marker.DELETEALL)]
    lifetime = rospy.Duration(MARKER_LIFETIME_S)
    for i, leg in enumerate(result.legs):
        pts = result.clusters.cluster_points(leg.cluster_index)
        m = Marker(header=header, ns="leg_clusters", id=i, type=Marker.POINTS, action=Marker.ADD,
                   lifetime=lifetime)
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = 0.03
        m.color = ColorRGBA(1.0 - leg.probability, leg.probability, 0.0, 1.0)
        m.points = [Point(float(x), float(y), 0.0) for x, y in pts]
        markers.append(m)
    for i, person in enumerate(result.people):
        m = Marker(header=header, ns="people", id=i, type=Marker.CYLINDER, action=Marker.ADD,
                   lifetime=lifetime)
        m.pose.position = Point(person.position[0], person.position[1], 0.4)
        m.pose.orientation.w = 1.0
        sigma = float(np.sqrt(max(np.linalg.eigvalsh(person.covariance)[-1], 0.0)))
        m.scale.x = m.scale.y = max(0.2, 2.0 * sigma)
        m.scale.z = 0.8
        m.color = ColorRGBA(0.1, 0.4, 1.0, 0.3 + 0.6 * person.confidence)
        markers.append(m)
    return MarkerArray(markers=markers)


class LegDetectorNode:
    """Subscribes to ``scan``, publishes ``legs`` and ``~markers``."""

    def __init__(self, detector: LegDetector) -> None:
        self.detector = detector
        self._throttle = KindThrottle(LOG_THROTTLE_S)
        self.pub = rospy.Publisher("legs", Detections, queue_size=5)
        self.marker_pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.sub = rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1, buff_size=2 ** 20)

    def _warn(self, kind: str, message: str) -> None:
        """Throttled warning, one throttle per problem ``kind``, counting what it hid."""
        n = self._throttle(kind)
        if n is not None:
            rospy.logwarn(counted(message, n))

    def on_scan(self, msg: LaserScan) -> None:
        result = self.detector.detect(scan_from_message(msg), msg.header.stamp.to_sec())
        if result.problem is not None:
            self._warn("bad_scan", f"leg_detector: bad scan on {self.sub.name} "
                                   f"(frame '{msg.header.frame_id}'): {result.problem}; "
                                   "publishing no detections")
        elif result.n_valid_beams == 0:
            self._warn("no_valid_beam", f"leg_detector: scan on {self.sub.name} has no valid "
                                        f"beam among {len(msg.ranges)} (NaN/inf/out of [range_min, "
                                        "range_max]); publishing no detections")
        self.pub.publish(detections_msg(msg.header, result))
        if self.marker_pub.get_num_connections() > 0:
            self.marker_pub.publish(markers_msg(msg.header, result))


def main() -> None:
    """Entry point of the ``leg_detector`` node."""
    rospy.init_node("leg_detector")
    namespace = rospy.get_name()
    try:
        for key in ("scan", "legs"):
            problem = topic_name_problem(key, rospy.resolve_name(key), rospy.get_namespace())
            if problem:
                raise ParameterError(problem)
        params = from_mapping(LegDetectorParams, rospy.get_param("~", {}), context=namespace)
        model = resolve_model_path(params.model_path)
        classifier = LegClassifier(model, threads=params.inference_threads)
    except (ParameterError, LegModelError) as exc:
        rospy.logfatal(f"leg_detector: {exc}")
        sys.exit(1)
    LegDetectorNode(LegDetector(params, classifier))
    rospy.loginfo(f"leg_detector: model {model}, listening on {rospy.resolve_name('scan')}")
    rospy.spin()
