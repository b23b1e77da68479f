#!/usr/bin/env bash
# Installs the Debian packages gafro needs; does nothing when all are present.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

PACKAGES=(
  g++ cmake make pkgconf
  catkin ros-core-dev python3-rostest
  libeigen3-dev libyaml-cpp-dev
  libgtest-dev libbenchmark-dev
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev libtinyxml2-dev libmujoco-dev
  # gafro_msgs, gafro_ros and the commands the README gives (rosrun, roslaunch, robot_state_publisher, rviz, tf_echo; the
  # rostests' tf static_transform_publisher); trajectory_msgs (the plans'
  # trajectories): its definitions ros-trajectory-msgs, C++ headers libtrajectory-msgs-dev, Python python3-trajectory-msgs
  ros-trajectory-msgs libtf2-ros-dev libtf2-eigen-dev libsensor-msgs-dev libgeometry-msgs-dev libtrajectory-msgs-dev rosbash ros-robot-state-publisher rviz tf-tools libinteractive-markers-dev
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-visualization-msgs python3-trajectory-msgs
  # gafro_rviz_plugins and the ROS example; headless rviz (tests, screenshots): Xvfb, Mesa's software GL, ImageMagick
  librviz-dev libvisualization-msgs-dev python3-rospy python3-numpy xvfb libgl1-mesa-dri imagemagick
  # the Python module gafro and its tests; the optimal-control plot (scripts/plot_optimal_control.py)
  pybind11-dev python3-dev python3-pytest python3-matplotlib
  # the house rules: the format check of the lines a change touches (git clang-format), the API reference
  clang-format doxygen
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  log "all Debian packages present"
  exit 0
fi

log "installing: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
