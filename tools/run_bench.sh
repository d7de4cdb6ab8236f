#!/usr/bin/env bash
# `make bench` body: every benchmark of the workspace, each printing a markdown table (median of
# repeated runs). C++ benchmarks are the devel-space executables bench_*; Python ones */bench/bench_*.py.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
set +u; source "$DEVEL/setup.bash"; set -u
# shellcheck source=ros_env.sh
source "$ROOT/tools/ros_env.sh"  # loopback unless ROS_IP / ROS_HOSTNAME / a remote master is set
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH" MPLBACKEND=Agg
cd "$ROOT"
for exe in "$DEVEL"/lib/*/bench_*; do
  [ -x "$exe" ] || continue
  echo; echo "### $(basename "$(dirname "$exe")")/$(basename "$exe")"; echo
  taskset -c 0 "$exe"
done
for script in */bench/bench_*.py; do
  [ -f "$script" ] || continue
  echo; echo "### $script"; echo
  taskset -c 0 "$ROOT/.venv/bin/python" "$script"
done
