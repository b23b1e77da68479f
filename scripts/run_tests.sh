#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test; exits non-zero on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"
"$REPO/scripts/build.sh"
cd "$WORKSPACE"

log "GoogleTest suites (catkin_make run_tests)"
# run_tests exits 0 even when tests fail: catkin_test_results is the gate.
catkin_make run_tests -j"$JOBS" "${CATKIN_ARGS[@]}" || true
catkin_test_results build/test_results

log "CTest: compile-fail tests and tutorial programs"
(cd build && ctest --output-on-failure -j"$JOBS")

log "standalone CMake package: install gafro and build a consumer with find_package(gafro)"
rm -rf "$WORKSPACE/standalone"
cmake -S "$REPO/gafro" -B "$WORKSPACE/standalone/gafro" -DGAFRO_BUILD_TESTS=OFF -DGAFRO_BUILD_BENCHMARKS=OFF \
  -DCMAKE_INSTALL_PREFIX="$WORKSPACE/standalone/prefix" >/dev/null
cmake --install "$WORKSPACE/standalone/gafro" >/dev/null
cmake -S "$REPO/gafro_examples" -B "$WORKSPACE/standalone/examples" -DCMAKE_PREFIX_PATH="$WORKSPACE/standalone/prefix" \
  -DCATKIN_ENABLE_TESTING=OFF >/dev/null
cmake --build "$WORKSPACE/standalone/examples" --target demo -j"$JOBS" >/dev/null
"$WORKSPACE/standalone/examples/demo" | tail -n 1
