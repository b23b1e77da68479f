cmake_minimum_required(VERSION 3.16)
project(gafro_ros LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# gafro_msgs brings the extras that make Debian's ROS message headers compile as C++20.
find_package(catkin REQUIRED COMPONENTS gafro gafro_msgs roscpp roslib geometry_msgs sensor_msgs std_msgs visualization_msgs tf2 tf2_ros
  tf2_eigen interactive_markers)
if(NOT TARGET gafro::urdf)
  message(FATAL_ERROR "gafro_ros: gafro was built without its URDF loader (install liburdfdom-dev and libtinyxml2-dev)")
endif()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gafro_ros
  CATKIN_DEPENDS gafro gafro_msgs roscpp roslib geometry_msgs sensor_msgs std_msgs visualization_msgs tf2 tf2_ros tf2_eigen interactive_markers)

add_library(gafro_ros
  src/conversions.cpp
  src/primitives.cpp
  src/tf2.cpp
  src/joint_state.cpp
  src/robot_description.cpp
  src/inverse_kinematics_solver.cpp
  src/inverse_kinematics_node.cpp
  src/interactive_target.cpp
  src/primitive_publisher.cpp)
target_include_directories(gafro_ros PUBLIC include ${catkin_INCLUDE_DIRS} PRIVATE src)
# The primitive publisher reads its list as YAML text.
find_package(yaml-cpp REQUIRED)
target_link_libraries(gafro_ros PUBLIC gafro::urdf ${catkin_LIBRARIES} PRIVATE yaml-cpp)

add_dependencies(gafro_ros ${catkin_EXPORTED_TARGETS})

add_executable(inverse_kinematics_node src/nodes/inverse_kinematics_node.cpp)
target_link_libraries(inverse_kinematics_node gafro_ros)
add_executable(primitive_publisher src/nodes/primitive_publisher.cpp)
target_link_libraries(primitive_publisher gafro_ros)
add_executable(urdf_to_yaml src/tools/urdf_to_yaml.cpp)
target_link_libraries(urdf_to_yaml gafro::urdf)

install(TARGETS gafro_ros LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(TARGETS inverse_kinematics_node primitive_publisher urdf_to_yaml RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/gafro_ros/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
  # The launch files parse and name packages and nodes that exist. inverse_kinematics.launch needs its
  # robot_description_file: it is checked as franka_inverse_kinematics.launch includes it, and alone without it.
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/franka_inverse_kinematics.launch)
  roslaunch_add_file_check(launch/primitive_publisher.launch)
  roslaunch_add_file_check(launch/inverse_kinematics.launch IGNORE_UNSET_ARGS)
endif()

option(GAFRO_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" OFF)
if(GAFRO_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
