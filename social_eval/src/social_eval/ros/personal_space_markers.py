"""``personal_space_markers``: rviz contours of every person's personal space (and velocity arrows).

Subscribes ``people`` (human_tracker/People, any frame) and publishes ``~markers``
(visualization_msgs/MarkerArray in the people's frame): per person one LINE_STRIP per cost level
(``levels``, default the intrusion threshold of config/social_eval.yaml and the layer's cutoff), traced
on a polar grid with the Python port of the social layer's formula (the parameters are the layer's:
``~social_layer_config``), and a velocity arrow. Non-finite people are skipped.
"""
from __future__ import annotations

from typing import List, Sequence

import numpy as np
import rospy
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from human_tracker.msg import People
from social_common.params import ParameterError
from social_eval.core.eval_params import EvalParams, load_eval_params
from social_eval.core.personal_space import PersonalSpaceParams, contour_polygon, load_personal_space_params

class PersonalSpaceMarkers:
    """Holds parameters and the publisher; one MarkerArray per People message."""

    def __init__(self, space: PersonalSpaceParams, levels: Sequence[float]) -> None:
        self.space = space
        self.levels = list(levels)
        self.pub = rospy.Publisher("~markers", MarkerArray, queue_size=2)
        self.sub = rospy.Subscriber("people", People, self.on_people, queue_size=2)

    def on_people(self, msg: People) -> None:
        out = MarkerArray()
        clear = Marker()
        clear.action = Marker.DELETEALL
        out.markers.append(clear)
        for person in msg.people:
            xy = np.array([person.position.x, person.position.y])
            v = np.array([person.velocity.x, person.velocity.y])
            if not (np.all(np.isfinite(xy)) and np.all(np.isfinite(v))):
                rospy.logwarn_throttle(5.0, f"personal_space_markers: person {person.id} is not finite; skipped")
                continue
            for k, level in enumerate(self.levels):
                m = self._marker(msg, person.id * 10 + k, Marker.LINE_STRIP, "personal_space")
                # Wide, opaque orange (first level) and yellow lines: they stand out against the costmaps'
                # blue-to-red gradient and the grey map at rviz's default top-down view.
                m.scale.x = 0.07 if k == 0 else 0.045
                m.color = ColorRGBA(1.0, 0.45, 0.0, 1.0) if k == 0 else ColorRGBA(1.0, 0.9, 0.1, 0.9)
                m.points = [Point(float(p[0]), float(p[1]), 0.02) for p in contour_polygon(self.space, xy, v, level)]
                out.markers.append(m)
            arrow = self._marker(msg, person.id, Marker.ARROW, "velocity")
            arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.05, 0.1, 0.1
            arrow.color = ColorRGBA(0.1, 0.8, 0.1, 1.0)
            arrow.points = [Point(xy[0], xy[1], 0.05), Point(xy[0] + v[0], xy[1] + v[1], 0.05)]
            out.markers.append(arrow)
        self.pub.publish(out)

    @staticmethod
    def _marker(msg: People, marker_id: int, kind: int, ns: str) -> Marker:
        m = Marker()
        m.header = msg.header
        m.ns, m.id, m.type, m.action = ns, int(marker_id), kind, Marker.ADD
        m.pose.orientation.w = 1.0
        m.lifetime = rospy.Duration(1.0)
        return m


def main() -> None:
    """Entry point of the ``personal_space_markers`` node."""
    rospy.init_node("personal_space_markers")
    try:
        space = load_personal_space_params(rospy.get_param("~social_layer_config"))
        eval_config = str(rospy.get_param("~eval_config", ""))
        params = load_eval_params(eval_config) if eval_config else EvalParams()
    except KeyError as exc:
        rospy.logfatal(f"personal_space_markers: missing private parameter {exc}")
        raise SystemExit(2)
    except ParameterError as exc:
        rospy.logfatal(f"personal_space_markers: {exc}")
        raise SystemExit(2)
    levels: List[float] = [float(x) for x in rospy.get_param("~levels", [params.intrusion_cost_threshold,
                                                                          space.cutoff])]
    PersonalSpaceMarkers(space, levels)
    rospy.spin()
