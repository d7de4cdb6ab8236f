"""Who is in the ROS graph: node names and pids through the master and each node's XML-RPC.
The master is asked every time (rosnode caches node URIs, so a restarted node would look dead).

``getPid`` is what ``rosnode ping`` uses: a node that does not answer counts as not alive.
"""
from __future__ import annotations

import xmlrpc.client
from typing import Dict, List, Optional

import rosgraph
import rosnode


def node_pid(name: str, caller: str) -> Optional[int]:
    """The node's pid through its XML-RPC getPid (None: not registered or not answering)."""
    try:
        api = rosnode.get_api_uri(rosgraph.Master(caller), name, skip_cache=True)
        if not api:
            return None
        code, _, pid = xmlrpc.client.ServerProxy(api).getPid(caller)
        return int(pid) if code == 1 else None
    except (OSError, xmlrpc.client.Error, rosnode.ROSNodeIOException):
        return None


def node_names(exclude: tuple = ()) -> List[str]:
    """Registered node names, without ``exclude`` (empty when the master does not answer)."""
    try:
        return [n for n in rosnode.get_node_names() if n not in exclude]
    except rosnode.ROSNodeIOException:
        return []


def node_pids(caller: str, exclude: tuple = ()) -> Dict[str, Optional[int]]:
    """pid of every registered node (None = registered but not answering)."""
    return {n: node_pid(n, caller) for n in node_names(exclude)}


def unconnected_subscribers(topic: str, publisher: str, caller: str) -> List[str]:
    """Subscribers of ``topic`` (per the master) without a live inbound connection from ``publisher``.

    Each subscriber's XML-RPC ``getBusInfo`` lists its connections (roscpp and rospy give the
    publisher's XML-RPC URI as the destination of an inbound one). A node that does not answer counts
    as unconnected. Empty when ``publisher`` is not registered.
    """
    master = rosgraph.Master(caller)
    try:
        pub_api = master.lookupNode(publisher)
        _, subs, _ = master.getSystemState()
    except (OSError, rosgraph.MasterError):
        return []
    names = next((nodes for t, nodes in subs if t == topic), [])
    missing = []
    for name in names:
        try:
            code, _, info = xmlrpc.client.ServerProxy(master.lookupNode(name)).getBusInfo(caller)
        except (OSError, xmlrpc.client.Error, rosgraph.MasterError):
            missing.append(name)
            continue
        ok = code == 1 and any(len(c) >= 6 and c[4] == topic and c[2] == "i" and c[1] == pub_api and c[5]
                               for c in info)
        if not ok:
            missing.append(name)
    return sorted(missing)
