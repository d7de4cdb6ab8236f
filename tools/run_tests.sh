#!/usr/bin/env bash
# `make test` body: every pytest (ROS-free unit tests), then every gtest and rostest through catkin.
# Prints each runner's summary line and a final "N passed, N failed, N skipped" total; exits non-zero
# when anything failed or errored (catkin's run_tests alone does not).
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
DEVEL="${DEVEL:-$ROOT/devel}"
PY="$ROOT/.venv/bin/python"
RESULTS="$BUILD/test_results"
cd "$ROOT"
# shellcheck disable=SC1091
set +u; source "$DEVEL/setup.bash"; set -u
# shellcheck source=ros_env.sh
source "$ROOT/tools/ros_env.sh"  # loopback unless ROS_IP / ROS_HOSTNAME / a remote master is set
export PATH="$ROOT/.venv/bin:/usr/bin:$PATH"
export ROS_HOME="$BUILD/ros_home" ROS_LOG_DIR="$BUILD/ros_home/log"
export MPLBACKEND=Agg
status=0

echo "=== pytest (ROS-free unit tests) ==="
mkdir -p "$RESULTS/pytest"
"$PY" -m pytest -q -p no:cacheprovider --junitxml="$RESULTS/pytest/pytest.xml" 2>&1 | tail -n 25
rc=${PIPESTATUS[0]}
if [ "$rc" -ne 0 ]; then echo "pytest: exit code $rc"; status=1; fi

echo "=== gtest + rostest (catkin run_tests) ==="
mkdir -p "$ROS_LOG_DIR"
STARTED="$(mktemp)"  # rostest logs newer than this are this run's
rm -rf "$RESULTS"/social_layer "$RESULTS"/dwa_social "$RESULTS"/human_tracker "$RESULTS"/social_sim
make --no-print-directory -C "$BUILD" -j1 run_tests > "$BUILD/run_tests.log" 2>&1
rc=$?
if [ "$rc" -ne 0 ]; then
  echo "catkin run_tests: exit code $rc (see $BUILD/run_tests.log)"; tail -n 30 "$BUILD/run_tests.log"; status=1
fi
grep -E '^\[ *(PASSED|FAILED) *\]|^\[ROSTEST\]|^SUMMARY|^ \* RESULT|^\[Testcase' "$BUILD/run_tests.log" | head -n 80
catkin_test_results --all "$RESULTS" | tail -n 15
if ! catkin_test_results "$RESULTS" > /dev/null; then status=1; fi

echo "=== smoke suite (social_eval/suites/smoke.yaml: 2 generated worlds x 2 variants, whole stack) ==="
SMOKE="$BUILD/smoke_suite"
rm -rf "$SMOKE"
rosrun social_eval run_scenarios --suite "$ROOT/social_eval/suites/smoke.yaml" --jobs 2 --out "$SMOKE" --no-plots \
  > "$BUILD/smoke_suite.log" 2>&1
rc=$?
grep -E '^\| (overall|category)|episodes recorded|FAILED' "$BUILD/smoke_suite.log" | head -n 12
if [ "$rc" -ne 0 ]; then echo "smoke suite: exit code $rc (see $BUILD/smoke_suite.log)"; fi
mkdir -p "$RESULTS/smoke"
SMOKE_SUITE_DIR="$SMOKE" "$PY" -m pytest -q -p no:cacheprovider --junitxml="$RESULTS/smoke/smoke.xml" \
  "$ROOT/social_eval/test/smoke" 2>&1 | tail -n 5
if [ "${PIPESTATUS[0]}" -ne 0 ]; then echo "smoke suite checks failed"; status=1; fi

# Whole-episode rostests may retry once (retry="1"); rostest writes that only to its own log, so say it
# here, so that a flaky test stays visible.
find "$ROS_LOG_DIR" -name 'rostest-*.log' -newer "$STARTED" -exec grep -h 'failed, retrying' {} + 2>/dev/null \
  | sed 's/^/retried: /' | head -n 10
rm -f "$STARTED"

# One total over every JUnit file (pytest, gtest, rostest, smoke suite).
"$PY" - "$RESULTS" <<'PYEOF'
import glob, sys, xml.etree.ElementTree as ET
tests = failures = errors = skipped = 0
named = []
for path in glob.glob(sys.argv[1] + "/**/*.xml", recursive=True):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:
        errors += 1
        print(f"unreadable test result: {path}")
        continue
    suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
    for s in suites:
        tests += int(s.get("tests", 0)); failures += int(s.get("failures", 0))
        errors += int(s.get("errors", 0)); skipped += int(s.get("skipped", s.get("disabled", 0)) or 0)
        # Name every failing case here, at the end, where a CI log's tail still shows it.
        for case in s.iter("testcase"):
            bad = case.find("failure")
            if bad is None:
                bad = case.find("error")
            if bad is not None:
                text = (bad.get("message") or bad.text or "").strip().splitlines()
                named.append(f"FAILED {case.get('classname', '')}.{case.get('name', '')} "
                             f"({path.split('test_results/')[-1]}): {text[0][:160] if text else ''}")
failed = failures + errors
for line in named[:20]:
    print(line)
print(f"total: {tests - failed - skipped} passed, {failed} failed, {skipped} skipped")
PYEOF
exit $status
