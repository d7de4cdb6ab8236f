#!/usr/bin/env bash
# ThreadSanitizer run of social_layer's CostmapHost stress test (test/ros/test_costmap_host_stress.cpp:
# one thread in updateOnce(), three reading lastUpdateTime(), newestObservationStamp(), staleReason() and
# the grid under mutex()). Builds the test with CostmapHost and the social_layer core compiled in under
# -fsanitize=thread (no layer plugins, so no uninstrumented copy of the glue is loaded), starts a private
# roscore on a free port, runs it and fails on any ThreadSanitizer report outside the uninstrumented ROS
# libraries (roscpp, rosconsole, log4cxx: suppressed, counted in the output).
#   --control  build with lastUpdateTime's atomic replaced by a plain double (the race commit ea7d65f
#              fixed): ThreadSanitizer must report it, so the run proves the check can fail.
# Needs a configured workspace (`make build`: the include and link flags come from build/).
set -euo pipefail
if [ "${1:-}" = "--help" ] || [ "${1:-}" = "-h" ]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  echo "usage: tools/run_tsan_stress.sh [--control]"
  exit 0
fi
CONTROL=0
[ "${1:-}" = "--control" ] && CONTROL=1
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
OUT="$BUILD/tsan"
mkdir -p "$OUT/inc/social_layer/ros"
set +u; source "$DEVEL/setup.bash"; set -u
# shellcheck source=ros_env.sh
source "$ROOT/tools/ros_env.sh"
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH" ROS_HOME="$BUILD/ros_home"

INCLUDES=$(sed -n 's/^CXX_INCLUDES = //p' "$BUILD/social_layer/CMakeFiles/social_layer_ros.dir/flags.make")
LIBS=$(sed 's/.*libsocial_layer_ros\.so//; s|[^ ]*libsocial_layer_core\.so||' \
  "$BUILD/social_layer/CMakeFiles/social_layer_costmap_host_stress.dir/link.txt")
EXTRA=()
if [ "$CONTROL" = 1 ]; then
  python3 - "$ROOT/social_layer/include/social_layer/ros/costmap_host.h" "$OUT/inc/social_layer/ros/costmap_host.h" <<'EOF'
import sys
s = open(sys.argv[1]).read()
old = "  std::atomic<double> last_update_time_{ 0.0 };"
assert old in s, "costmap_host.h changed: update the control"
s = s.replace(old, """  struct PlainDouble
  {
    double v = 0.0;
    double load() const { return v; }
    operator double() const { return v; }
    PlainDouble& operator=(double x) { v = x; return *this; }
  } last_update_time_;""")
open(sys.argv[2], "w").write(s)
EOF
  EXTRA=(-I"$OUT/inc")
fi
BIN="$OUT/costmap_host_stress_tsan$([ "$CONTROL" = 1 ] && echo _control || true)"
echo "tsan: building $BIN"
# shellcheck disable=SC2086
g++ -std=gnu++17 -O1 -g -fsanitize=thread "${EXTRA[@]}" $INCLUDES -DROSCONSOLE_BACKEND_LOG4CXX \
  "$ROOT/social_layer/test/ros/test_costmap_host_stress.cpp" "$ROOT/social_layer/src/ros/costmap_host.cpp" \
  "$ROOT/social_layer/src/ros/parameters.cpp" "$ROOT"/social_layer/src/core/*.cpp -o "$BIN" $LIBS -lpthread

PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$PORT"
roscore -p "$PORT" > "$OUT/roscore.log" 2>&1 &
CORE=$!
trap 'kill -INT $CORE 2>/dev/null || true; wait $CORE 2>/dev/null || true' EXIT
for _ in $(seq 50); do rosparam list > /dev/null 2>&1 && break; sleep 0.2; done
NS=/costmap_host_stress/stress_costmap
rosparam set $NS/global_frame odom
rosparam set $NS/robot_base_frame base_link
rosparam set $NS/rolling_window true
rosparam set $NS/width 4.0
rosparam set $NS/height 4.0
rosparam set $NS/resolution 0.05
rosparam set $NS/update_frequency 0.0
rosparam set $NS/robot_radius 0.2
# roscpp, rosconsole and log4cxx are not instrumented: their own synchronisation (e.g. the rosout thread
# serialising a log message the main thread then frees) is invisible to TSan and shows as races inside
# those libraries. Only reports with a frame in them are suppressed; CostmapHost's and the core's are not.
printf 'race:libroscpp.so\nrace:librosconsole\nrace:liblog4cxx.so\n' > "$OUT/suppressions.txt"
set +e
TSAN_OPTIONS="halt_on_error=0 exitcode=66 print_suppressions=1 suppressions=$OUT/suppressions.txt" \
  "$BIN" __name:=costmap_host_stress > "$OUT/run.log" 2>&1
RC=$?
set -e
RACES=$(grep -c "WARNING: ThreadSanitizer" "$OUT/run.log" || true)
grep -E "^\[  (PASSED|FAILED)" "$OUT/run.log" || true
grep "SUMMARY: ThreadSanitizer" "$OUT/run.log" | sort | uniq -c || true
grep -A4 "Matched.*suppressions" "$OUT/run.log" || true
echo "tsan: $RACES report(s), exit $RC (log $OUT/run.log)"
if [ "$CONTROL" = 1 ]; then
  [ "$RACES" -gt 0 ] || { echo "tsan: the control race was NOT reported"; exit 1; }
  echo "tsan: control race reported, as it must be"
else
  [ "$RACES" -eq 0 ] && [ "$RC" -eq 0 ] || exit 1
fi
