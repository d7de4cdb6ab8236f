"""``start_gate``: a roslaunch ``launch-prefix`` that holds a node back until others are registered.

The simulator is the clock: once it runs, simulated time passes whether or not the navigator is up.
So that a scenario's timing (a person starting to walk at t = 5 s) means the same in every run, the
simulator is started through this gate, which waits until every named node is registered with the
master (or the timeout passes, with a warning), then ``exec``s the real command line:

    <node pkg="social_sim" type="simulator" launch-prefix="rosrun social_eval start_gate /navigator --"/>
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from typing import List, Sequence

import rosgraph
import rosnode


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    """Options and node names before ``--``, the command after it."""
    parser = argparse.ArgumentParser(
        prog="start_gate", usage="start_gate [-h] [--timeout S] [--settle S] [NODE ...] -- COMMAND ...",
        description="Wait until the named ROS nodes are registered with the master, then exec COMMAND.")
    parser.add_argument("nodes", nargs="*", help="node names to wait for (e.g. /navigator /fusion)")
    parser.add_argument("--timeout", type=float, default=60.0, help="wall s to wait before starting anyway")
    parser.add_argument("--settle", type=float, default=0.5, help="wall s to wait after they registered")
    argv = list(argv)
    if "--" not in argv:
        args = parser.parse_args(argv)  # --help exits here
        parser.error("no command to exec: give it after --")
    split = argv.index("--")
    args = parser.parse_args(argv[:split])
    args.command = argv[split + 1:]
    if not args.command:
        parser.error("no command to exec after --")
    return args


def missing_nodes(wanted: Sequence[str]) -> List[str]:
    """Names in ``wanted`` the master does not know (all of them when there is no master)."""
    try:
        known = set(rosnode.get_node_names())
    except (rosnode.ROSNodeIOException, OSError):
        return list(wanted)
    return [n for n in wanted if n not in known]


def main(argv: Sequence[str] = None) -> None:
    """Wait, then replace this process by the command."""
    args = parse_args(sys.argv[1:] if argv is None else argv)
    wanted = [rosgraph.names.script_resolve_name("start_gate", n) if not n.startswith("/") else n for n in args.nodes]
    deadline = time.monotonic() + args.timeout
    missing = missing_nodes(wanted)
    while missing and time.monotonic() < deadline:
        time.sleep(0.1)
        missing = missing_nodes(wanted)
    if missing:
        print(f"start_gate: still not registered after {args.timeout:.0f} s: {' '.join(missing)}; starting anyway",
              file=sys.stderr)
    elif wanted:
        time.sleep(args.settle)
    os.execvp(args.command[0], args.command)
