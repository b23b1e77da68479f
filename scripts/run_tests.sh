#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test; exits non-zero on any failure.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"

log "house rules: the lines the last change touches are formatted (.clang-format); no function over 80 lines; the API reference builds"
"$REPO/scripts/format.sh" --check
python3 "$REPO/scripts/function_lengths.py"
"$REPO/scripts/make_docs.sh" "$WORKSPACE/docs" >/dev/null
# Everything and the test programs in one make: the two cores stay busy across the end of the libraries' build.
"$REPO/scripts/build.sh" all tests
cd "$WORKSPACE"

run_catkin_tests "${CATKIN_ARGS[@]}"

# The README's ROS commands mostly wait (for masters, launches, rviz): they run beside the CPU-bound checks below,
# and their result is awaited at the end.
log "the README's ROS commands, as written (in the background; the result at the end)"
readme_log="$WORKSPACE/readme_commands.log"
(set +u; source "$WORKSPACE/devel/setup.bash"; set -u; python3 "$REPO/scripts/test_readme_ros_commands.py" "$REPO/README.md") \
  >"$readme_log" 2>&1 &
readme_pid=$!
trap 'kill "$readme_pid" 2>/dev/null || true' EXIT

run_ctest

log "the optimal-control plot: the tutorial's problem solved from Python, plotted, and its panels checked"
(set +u; source "$WORKSPACE/devel/setup.bash"; set -u
  python3 "$REPO/scripts/plot_optimal_control.py" "$WORKSPACE/optimal_control_plot.png" --check)

log "standalone CMake package: install with --prefix, move the installation, find it with find_package and pkg-config"
rm -rf "$WORKSPACE/standalone"
mkdir -p "$WORKSPACE/standalone"
# The README's commands: configure with the default prefix, choose the prefix at install time.
# The library is built unoptimised (build type None: no flags): this checks the installation, and the robot file
# it loads reads as fast either way.
cmake -S "$REPO/gafro" -B "$WORKSPACE/standalone/gafro" -DGAFRO_BUILD_TESTS=OFF -DGAFRO_BUILD_PYTHON=OFF -DCMAKE_BUILD_TYPE=None >/dev/null
cmake --build "$WORKSPACE/standalone/gafro" -j"$JOBS" >/dev/null
cmake --install "$WORKSPACE/standalone/gafro" --prefix "$WORKSPACE/standalone/installed" >/dev/null
# A moved installation must still find its robot files.
mv "$WORKSPACE/standalone/installed" "$WORKSPACE/standalone/prefix"
# With find_package and the gafro::io target.
cmake -S "$REPO/gafro/tests/install" -B "$WORKSPACE/standalone/consumer_cmake" -DCMAKE_PREFIX_PATH="$WORKSPACE/standalone/prefix" >/dev/null
cmake --build "$WORKSPACE/standalone/consumer_cmake" -j"$JOBS" >/dev/null
"$WORKSPACE/standalone/consumer_cmake/robot_directory_consumer"
# The tutorials configure against the installed package too (building them is the catkin build's part).
cmake -S "$REPO/gafro_examples" -B "$WORKSPACE/standalone/examples" -DCMAKE_PREFIX_PATH="$WORKSPACE/standalone/prefix" \
  -DCATKIN_ENABLE_TESTING=OFF >/dev/null
# Without CMake: pkg-config's flags only.
export PKG_CONFIG_PATH="$WORKSPACE/standalone/prefix/share/pkgconfig"
# shellcheck disable=SC2046
c++ -std=c++20 -O1 $(pkg-config --cflags gafro) "$REPO/gafro/tests/install/robot_directory_consumer.cpp" \
  -o "$WORKSPACE/standalone/consumer" $(pkg-config --libs gafro)
"$WORKSPACE/standalone/consumer"
# GAFRO_ROBOT_DIRECTORY overrides, and a wrong one is an error that names it.
GAFRO_ROBOT_DIRECTORY="$REPO/gafro/robots" "$WORKSPACE/standalone/consumer"
if GAFRO_ROBOT_DIRECTORY=/nonexistent "$WORKSPACE/standalone/consumer" 2>"$WORKSPACE/standalone/error.txt"; then
  echo "a wrong GAFRO_ROBOT_DIRECTORY was accepted" >&2
  exit 1
fi
grep -q "GAFRO_ROBOT_DIRECTORY is '/nonexistent'" "$WORKSPACE/standalone/error.txt"

log "standalone configure with a foreign python3 first on PATH (as pyenv or conda put it)"
# A python3 that cannot see Debian's modules (no site-packages), first on PATH.
mkdir -p "$WORKSPACE/standalone/foreign_python"
printf '#!/bin/sh\nexec /usr/bin/python3 -S "$@"\n' >"$WORKSPACE/standalone/foreign_python/python3"
chmod +x "$WORKSPACE/standalone/foreign_python/python3"
PATH="$WORKSPACE/standalone/foreign_python:$PATH" cmake -S "$REPO/gafro" -B "$WORKSPACE/standalone/foreign" >/dev/null
echo "configured with python3 = $(PATH="$WORKSPACE/standalone/foreign_python:$PATH" command -v python3)"

log "the README's ROS commands"
if ! wait "$readme_pid"; then
  cat "$readme_log"
  exit 1
fi
tail -4 "$readme_log"
