#!/usr/bin/env bash
# env-loader of the <machine>s in launch/robot.launch. roslaunch runs "env ROS_MASTER_URI=... <this script>
# roslaunch -c ..." over ssh on the remote computer: source this workspace's devel space there and, unless
# ROS_IP or ROS_HOSTNAME is set (e.g. in ~/.ros_env, sourced first when it exists), set ROS_IP to this
# computer's own address on the route to the master, so the other computer can reach its nodes (and only
# through that interface). Then run the command.
set -eo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
# shellcheck disable=SC1091
if [ -f "$HOME/.ros_env" ]; then source "$HOME/.ros_env"; fi
# shellcheck disable=SC1091
source "$ROOT/devel/setup.bash"
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ] && [ -n "${ROS_MASTER_URI:-}" ]; then
  master_host=$(printf '%s' "$ROS_MASTER_URI" | sed -E 's#^[a-zA-Z]+://([^:/]+).*#\1#')
  master_ip=$(getent ahostsv4 "$master_host" | awk 'NR == 1 { print $1 }')
  if [ -n "$master_ip" ]; then
    src=$(ip -4 -o route get "$master_ip" 2>/dev/null | sed -n 's/.* src \([0-9.]*\).*/\1/p')
    if [ -n "$src" ]; then export ROS_IP="$src"; fi
  fi
fi
exec "$@"
