#!/usr/bin/env bash
# `make demo` body: headless by default (writes out/*.png and prints a table); GUI=1 adds rviz.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
# shellcheck disable=SC1091
set +u; source "$DEVEL/setup.bash"; set -u
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH" ROS_HOME="$BUILD/ros_home" MPLBACKEND=Agg
mkdir -p "$ROOT/out"
if [ "${GUI:-0}" = "1" ]; then
  roslaunch "$ROOT/launch/costmap_demo.launch" rviz:=true
else
  roslaunch "$ROOT/launch/costmap_demo.launch" 2>&1 | grep -v -E '^\s*$|^\.\.\. |SUMMARY|PARAMETERS|NODES|auto-starting|process\[|setting /run_id|ROS_MASTER_URI|^ \* /|started roslaunch|logging to|Checking log|Press Ctrl|Done checking|^  /|^=+$|core service'
  echo "demo: see $ROOT/out/costmap_demo.png (GUI=1 for rviz)"
fi
