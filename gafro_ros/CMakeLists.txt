cmake_minimum_required(VERSION 3.16)
project(gafro_ros LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# gafro_msgs brings the extras that make Debian's ROS message headers compile as C++20.
find_package(catkin REQUIRED COMPONENTS gafro gafro_msgs roscpp roslib geometry_msgs sensor_msgs std_msgs trajectory_msgs visualization_msgs
  tf2 tf2_ros tf2_eigen interactive_markers)
if(NOT TARGET gafro::urdf)
  message(FATAL_ERROR "gafro_ros: gafro was built without its URDF loader (install libtinyxml2-dev)")
endif()

# gafro_ros is four libraries over the conversions: gafro_ros_conversions (messages, tf2, joint states, robots from
# robot_description, robots as rviz markers; all that the rviz plugins link), gafro_ros_inverse_kinematics (the solver
# and the node's class), gafro_ros_optimal_control over it (box-FDDP and model predictive control, and the node's
# class), gafro_ros_primitive_publisher. ${catkin_LIBRARIES} of a package that finds gafro_ros names all four.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gafro_ros_conversions gafro_ros_inverse_kinematics gafro_ros_optimal_control gafro_ros_primitive_publisher
  CATKIN_DEPENDS gafro gafro_msgs roscpp roslib geometry_msgs sensor_msgs std_msgs trajectory_msgs visualization_msgs tf2 tf2_ros tf2_eigen
  interactive_markers)

add_library(gafro_ros_conversions
  src/conversions.cpp
  src/primitives.cpp
  src/tf2.cpp
  src/joint_state.cpp
  src/robot_description.cpp
  src/robot_markers.cpp)
target_include_directories(gafro_ros_conversions PUBLIC include ${catkin_INCLUDE_DIRS})
# robot_description.cpp reads URDF (gafro::urdf) and resolves package:// URIs (roslib).
target_link_libraries(gafro_ros_conversions PUBLIC gafro::urdf ${roscpp_LIBRARIES} ${roslib_LIBRARIES} ${tf2_LIBRARIES})
add_dependencies(gafro_ros_conversions ${catkin_EXPORTED_TARGETS})

# reach_request.cpp, node_parameters.cpp and marker_controls.cpp: what the nodes over a robot_description share (the
# optimal-control node too).
add_library(gafro_ros_inverse_kinematics
  src/inverse_kinematics_solver.cpp
  src/inverse_kinematics_node.cpp
  src/interactive_target.cpp
  src/reach_request.cpp
  src/node_parameters.cpp
  src/marker_controls.cpp)
target_link_libraries(gafro_ros_inverse_kinematics PUBLIC gafro_ros_conversions ${tf2_ros_LIBRARIES} ${interactive_markers_LIBRARIES})
add_dependencies(gafro_ros_inverse_kinematics ${catkin_EXPORTED_TARGETS})

# The solvers' templates (the task of every tool/target pair, the shooting problem, box-FDDP and model predictive control
# on Manipulator<double, N>) are all in optimal_control.cpp, compiled once; the node's sources include none of them.
add_library(gafro_ros_optimal_control
  src/optimal_control.cpp
  src/optimal_control_node.cpp
  src/optimal_control_tracking.cpp)
target_link_libraries(gafro_ros_optimal_control PUBLIC gafro_ros_inverse_kinematics)
add_dependencies(gafro_ros_optimal_control ${catkin_EXPORTED_TARGETS})

# Each library's light sources compile as one translation unit: their shared cost (the ROS, Eigen and gafro headers)
# once, not once per source. The solvers' units, the heavy ones, stay apart and compile beside it.
# CMAKE_UNITY_BUILD, when given, decides (OFF: each source alone, as a check that each includes what it uses).
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set_target_properties(gafro_ros_conversions gafro_ros_inverse_kinematics gafro_ros_optimal_control PROPERTIES UNITY_BUILD ON)
endif()
set_source_files_properties(src/inverse_kinematics_solver.cpp src/optimal_control.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The primitive publisher reads its list as YAML text.
find_package(yaml-cpp REQUIRED)
add_library(gafro_ros_primitive_publisher src/primitive_publisher.cpp)
target_link_libraries(gafro_ros_primitive_publisher PUBLIC gafro_ros_conversions PRIVATE yaml-cpp)
add_dependencies(gafro_ros_primitive_publisher ${catkin_EXPORTED_TARGETS})

# The nodes: mains over their library (src/nodes/node_main.hpp).
add_executable(inverse_kinematics_node src/nodes/inverse_kinematics_node.cpp)
target_link_libraries(inverse_kinematics_node gafro_ros_inverse_kinematics)
add_executable(optimal_control_node src/nodes/optimal_control_node.cpp)
target_link_libraries(optimal_control_node gafro_ros_optimal_control)
add_executable(primitive_publisher src/nodes/primitive_publisher.cpp)
target_link_libraries(primitive_publisher gafro_ros_primitive_publisher)
add_executable(urdf_to_yaml src/tools/urdf_to_yaml.cpp)
target_link_libraries(urdf_to_yaml gafro::urdf)

install(TARGETS gafro_ros_conversions gafro_ros_inverse_kinematics gafro_ros_optimal_control gafro_ros_primitive_publisher
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS inverse_kinematics_node optimal_control_node primitive_publisher urdf_to_yaml RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/gafro_ros/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
  # The launch files parse and name packages and nodes that exist. inverse_kinematics.launch and optimal_control.launch
  # need their robot_description_file: each is checked as its franka_ launch includes it, and alone without it.
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/franka_inverse_kinematics.launch)
  roslaunch_add_file_check(launch/franka_optimal_control.launch)
  roslaunch_add_file_check(launch/primitive_publisher.launch)
  roslaunch_add_file_check(launch/inverse_kinematics.launch IGNORE_UNSET_ARGS)
  roslaunch_add_file_check(launch/optimal_control.launch IGNORE_UNSET_ARGS)
endif()

option(GAFRO_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
if(GAFRO_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
