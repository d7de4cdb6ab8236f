"""``fault_relay``: forwards one topic unchanged (``in`` -> ``out``, any message type, bytes untouched).

For fault injection (``social_eval faults``, ``launch/sim_demo.launch fault_injection:=true``) the
simulator's sensor topics (``/scan``, ``/odom``, ``/camera_people``) pass through one of these each, so a
"sensor driver" can be killed and restarted (roslaunch ``respawn``) without stopping the simulator, which
is also the clock. Headers (stamps) are forwarded as they are: the navigator's watchdogs see the last
message's own stamp. The publisher is created with the first message's type (rospy AnyMsg).
"""
from __future__ import annotations

import importlib
import threading
from typing import Optional

import rospy


def message_class(type_name: str):
    """``pkg/Type`` to its Python message class."""
    pkg, _, name = type_name.partition("/")
    if not pkg or not name:
        raise ValueError(f"not a message type: {type_name!r}")
    return getattr(importlib.import_module(pkg + ".msg"), name)


class Relay:
    """Subscribes ``in`` with AnyMsg and republishes every message on ``out``."""

    def __init__(self, queue_size: int = 10) -> None:
        self._pub: Optional[rospy.Publisher] = None
        self._lock = threading.Lock()
        self._queue_size = queue_size
        self._out = rospy.resolve_name("out")
        self._sub = rospy.Subscriber("in", rospy.AnyMsg, self._on_msg, queue_size=queue_size)
        rospy.loginfo("fault_relay: %s -> %s", rospy.resolve_name("in"), self._out)

    def _on_msg(self, msg: rospy.AnyMsg) -> None:
        with self._lock:
            if self._pub is None:
                type_name = msg._connection_header["type"]
                try:
                    cls = message_class(type_name)
                except (ValueError, ImportError, AttributeError) as exc:
                    rospy.logerr_throttle(5.0, f"fault_relay: cannot relay type {type_name}: {exc}")
                    return
                self._pub = rospy.Publisher(self._out, cls, queue_size=self._queue_size)
        self._pub.publish(msg)


def main() -> None:
    """Entry point of ``nodes/fault_relay``."""
    rospy.init_node("fault_relay")
    Relay(int(rospy.get_param("~queue_size", 10)))
    rospy.spin()
