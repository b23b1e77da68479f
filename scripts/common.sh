# Shared settings of the gafro scripts (sourced, not run).
set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# The catkin workspace: its src is a link to this repository, so build output stays out of the tree.
WORKSPACE="${GAFRO_WORKSPACE:-$REPO/.ws}"
JOBS="${GAFRO_JOBS:-$(nproc)}"

# Debian's ROS needs Debian's python3 (catkin_pkg, rospkg); a python3 earlier on PATH breaks catkin.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:$PATH"

# The benchmarks are built only by run_benchmarks.sh: they are no test, and their -O3 -march=native
# translation units are the slowest of the workspace to compile.
CATKIN_ARGS=(-DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
  -DGAFRO_BUILD_BENCHMARKS="${GAFRO_BUILD_BENCHMARKS:-OFF}")

# Each step's heading says how long the script has run (bash's SECONDS), so that a log shows where the time goes.
log() { printf '\n==> [%ds] %s\n' "$SECONDS" "$*"; }

# Runs every test of the workspace in the current directory, built with the given catkin arguments: the
# GoogleTest suites and rostests, then CTest (compile-fail tests, tutorial programs). Exits on any failure.
run_catkin_tests() {
  log "GoogleTest suites and rostests (catkin_make run_tests)"
  # run_tests exits 0 even when tests fail: catkin_test_results is the gate.
  catkin_make run_tests -j"$JOBS" "$@" || true
  catkin_test_results build/test_results
}

run_ctest() {
  log "CTest: compile-fail tests and tutorial programs"
  # catkin's own tests (_ctest_*: the GoogleTest suites and rostests) ran above; running them twice cost half a minute.
  (cd build && ctest --output-on-failure -j"$JOBS" -E '^_ctest_')
}

run_workspace_tests() {
  run_catkin_tests "$@"
  run_ctest
}
