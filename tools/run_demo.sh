#!/usr/bin/env bash
# `make demo` body. Headless (default): the paper's two scenarios (a standing person beside a corridor,
# a person crossing the robot's path) with the whole stack in social_sim, each with and without the
# social layer; prints the metrics table and writes plots to out/demo/. GUI=1: the crossing scenario
# live in rviz (needs a display). DEMO=costmap: only the social layer's costmap demo (out/costmap_demo.png).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
set +u; source "$DEVEL/setup.bash"; set -u
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH" ROS_HOME="$BUILD/ros_home" MPLBACKEND=Agg
mkdir -p "$ROOT/out"
if [ "${DEMO:-scenarios}" = "costmap" ]; then
  roslaunch "$ROOT/launch/costmap_demo.launch" 2>&1 | grep -E '^\||costmap_demo:|ERROR|FATAL' || true
  echo "demo: see $ROOT/out/costmap_demo.png"
elif [ "${GUI:-0}" = "1" ]; then
  roslaunch "$ROOT/launch/sim_demo.launch" rviz:=true \
    scenario:="$ROOT/social_sim/worlds/crossing_person.yaml"
else
  rosrun social_eval run_scenarios corridor_standing_person crossing_person --seeds 1 \
    --real-time-factor 2 --out "$ROOT/out/demo"
  echo "demo: table, results.json and PNGs in $ROOT/out/demo (GUI=1 for rviz, DEMO=costmap for the costmap demo)"
fi
