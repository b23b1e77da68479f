#!/usr/bin/env bash
# Builds the whole workspace with AddressSanitizer and UndefinedBehaviorSanitizer in its own workspace
# ($GAFRO_SANITIZER_WORKSPACE, default .ws-sanitizers) and runs every test there: the GoogleTest suites of all
# packages, the rostests (the nodes run sanitized), the compile-fail tests and the tutorial programs (the Python
# ones too: the sanitized module with the sanitizer's runtime preloaded, as the pytest suite runs it). Any
# report fails the run (UBSan does not recover; ASan stops at the first error).
#
# Not covered: the headless rviz test. rviz is Debian's binary, not built with ASan, and a sanitized plugin
# cannot be loaded into it; the plugins' geometry and message reading are covered by their unit tests here.
#
# -O1 -g1: the sanitizers' instrumentation of the template-heavy tests needs several GB per compiler at -O2
# and above; -O1 keeps the build within this machine's memory and time, -g1 keeps line numbers in reports.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"

SANITIZER_WORKSPACE="${GAFRO_SANITIZER_WORKSPACE:-$REPO/.ws-sanitizers}"
mkdir -p "$SANITIZER_WORKSPACE"
if [ ! -e "$SANITIZER_WORKSPACE/src" ]; then
  ln -s "$REPO" "$SANITIZER_WORKSPACE/src"
fi
cd "$SANITIZER_WORKSPACE"

FLAGS="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
# Eigen 3.4 switches its malloc-is-aligned assumption off under ASan and then frees memory that the prebuilt
# (uninstrumented) KDL allocated with its own aligned allocator through the wrong path: the KDL tests and
# every program that shares Eigen objects with KDL need the assumption back, and it is true on x86-64 glibc.
FLAGS="$FLAGS -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
SANITIZER_ARGS=(-DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=$FLAGS" "-DCMAKE_C_FLAGS=$FLAGS"
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined"
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DGAFRO_BUILD_BENCHMARKS=OFF
  -DGAFRO_RVIZ_HEADLESS_TEST=OFF)

# Leaks are reported too, except those of the ROS client library's process-lifetime singletons.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$REPO/scripts/sanitizers.supp}"

log "catkin_make with $FLAGS in $SANITIZER_WORKSPACE"
catkin_make -j"$JOBS" "${SANITIZER_ARGS[@]}"

run_workspace_tests "${SANITIZER_ARGS[@]}"

log "sanitizers: every test passed"
