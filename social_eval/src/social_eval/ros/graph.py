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
