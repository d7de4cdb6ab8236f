#!/usr/bin/env bash
# `make demo` body. Headless (default): the paper's two scenarios (a standing person beside a corridor,
# a person crossing the robot's path) with the whole stack in social_sim, each with and without the
# social layer; prints the metrics table and writes plots to out/demo/. GUI=1: the crossing scenario
# live in rviz (needs a display); its person waits until the user gives the goal. DEMO=costmap: only the social layer's costmap demo (out/costmap_demo.png).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
set +u; source "$DEVEL/setup.bash"; set -u
# shellcheck source=ros_env.sh
source "$ROOT/tools/ros_env.sh"  # loopback unless ROS_IP / ROS_HOSTNAME / a remote master is set
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH" ROS_HOME="$BUILD/ros_home" MPLBACKEND=Agg
mkdir -p "$ROOT/out"
if [ "${DEMO:-scenarios}" = "costmap" ]; then
  roslaunch "$ROOT/launch/costmap_demo.launch" 2>&1 | grep -E '^\||costmap_demo:|ERROR|FATAL' || true
  echo "demo: see $ROOT/out/costmap_demo.png"
elif [ "${GUI:-0}" = "1" ]; then
  # The people stand still until the goal is given (hold_people_until_goal), so the person crosses in
  # front of the robot however long the user takes.
  scenario="$ROOT/social_sim/worlds/crossing_person.yaml"
  goal=$(python -c 'import math, sys, yaml; x, y, yaw = yaml.safe_load(open(sys.argv[1]))["robot"]["goal"]
print("{header: {frame_id: map}, pose: {position: {x: %g, y: %g}, orientation: {z: %g, w: %g}}}"
      % (x, y, math.sin(yaw / 2), math.cos(yaw / 2)))' "$scenario")
  echo "demo: give a 2D Nav Goal in rviz (toolbar, click and drag), or send the scenario's goal from another shell" \
       "(source devel/setup.bash; rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped '$goal');" \
       "the people start walking when the goal is given"
  roslaunch "$ROOT/launch/sim_demo.launch" rviz:=true hold_people_until_goal:=true scenario:="$scenario"
else
  rosrun social_eval run_scenarios corridor_standing_person crossing_person --seeds 1 \
    --real-time-factor 2 --out "$ROOT/out/demo"
  echo "demo: table, results.json and PNGs in $ROOT/out/demo (GUI=1 for rviz, DEMO=costmap for the costmap demo)"
fi
