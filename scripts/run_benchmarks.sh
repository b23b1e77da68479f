#!/usr/bin/env bash
# Builds and runs the benchmarks; each row is printed beside its peer with the ratio.
export GAFRO_BUILD_BENCHMARKS=ON
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

"$REPO/scripts/install_dependencies.sh"
"$REPO/scripts/build.sh"
# Each benchmark twice: as a user's catkin Release package builds gafro (no architecture flag), then with
# -march=native. The peers are Debian's generic x86-64 builds in both.
for build in "" _native; do
  log "gafro benchmarks${build:+ (-march=native)}"
  "$WORKSPACE/devel/lib/gafro/gafro_benchmark_algebra$build" "$@"
  "$WORKSPACE/devel/lib/gafro/gafro_benchmark_robot$build" "$@"
  "$WORKSPACE/devel/lib/gafro/gafro_benchmark_dynamics_derivatives$build" "$@"
  "$WORKSPACE/devel/lib/gafro/gafro_benchmark_inverse_kinematics$build"
  "$WORKSPACE/devel/lib/gafro/gafro_benchmark_optimal_control$build"
done

log "gafro_ros: conversions and URDF loading (catkin Release flags)"
"$WORKSPACE/devel/lib/gafro_ros/gafro_ros_benchmark_conversions" "$@"

log "gafro_ros: the inverse-kinematics service on loopback"
set +u
source "$WORKSPACE/devel/setup.bash"
set -u
export ROS_MASTER_URI="http://127.0.0.1:${GAFRO_BENCHMARK_ROS_PORT:-11399}"
export ROS_HOSTNAME=127.0.0.1
roslaunch gafro_ros franka_inverse_kinematics.launch --port "${GAFRO_BENCHMARK_ROS_PORT:-11399}" > "$WORKSPACE/benchmark_roslaunch.log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null' EXIT
"$WORKSPACE/devel/lib/gafro_ros/gafro_ros_benchmark_service"
