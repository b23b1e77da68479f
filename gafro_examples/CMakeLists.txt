cmake_minimum_required(VERSION 3.16)
project(gafro_examples LANGUAGES CXX)

# The tutorial programs of the paper, built by catkin (or standalone against an installed gafro).
# Inside a catkin workspace the toplevel has defined CATKIN_DEVEL_PREFIX before this file runs.
# The ROS example (visualizing_geometric_primitives) is built when the workspace also has gafro_ros.
if(DEFINED CATKIN_DEVEL_PREFIX)
  find_package(catkin REQUIRED COMPONENTS gafro)
  find_package(catkin QUIET COMPONENTS gafro gafro_msgs gafro_ros roscpp sensor_msgs visualization_msgs)
  set(GAFRO_EXAMPLES_ROS ${gafro_ros_FOUND})
  catkin_package(CATKIN_DEPENDS gafro)
endif()
if(NOT TARGET gafro::gafro)
  find_package(gafro REQUIRED)
endif()

set(GAFRO_EXAMPLES
  demo
  multivector
  geometric_primitives
  geometric_primitives_incidence
  versor_log_exp_map
  versors_transforming_geometric_primitives
  create_system_from_code
  create_system_from_file
  create_manipulator_from_code
  create_manipulator_from_file
  franka_emika_kinematics_and_dynamics
  franka_emika_geometric_primitives
  inverse_kinematics
  inverse_kinematics_point_point
  inverse_kinematics_point_line
  inverse_kinematics_point_pointpair
  inverse_kinematics_point_circle
  inverse_kinematics_point_plane
  inverse_kinematics_point_sphere
  inverse_kinematics_line_point
  inverse_kinematics_line_line)

foreach(example IN LISTS GAFRO_EXAMPLES)
  add_executable(${example} src/${example}.cpp)
  target_link_libraries(${example} PRIVATE gafro::gafro)
  install(TARGETS ${example} RUNTIME DESTINATION lib/gafro_examples)
endforeach()

if(GAFRO_EXAMPLES_ROS)
  set(CMAKE_CXX_STANDARD 20)
  add_executable(visualizing_geometric_primitives src/ros/visualizing_geometric_primitives.cpp)
  target_include_directories(visualizing_geometric_primitives PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(visualizing_geometric_primitives PRIVATE gafro::gafro ${catkin_LIBRARIES})
  add_dependencies(visualizing_geometric_primitives ${catkin_EXPORTED_TARGETS})
  install(TARGETS visualizing_geometric_primitives RUNTIME DESTINATION lib/gafro_examples)
  install(DIRECTORY launch config DESTINATION share/gafro_examples)
endif()

# Each example is run by a test that requires exit code 0 and its closing check line.
if(NOT DEFINED CATKIN_ENABLE_TESTING OR CATKIN_ENABLE_TESTING)
  enable_testing()
  foreach(example IN LISTS GAFRO_EXAMPLES)
    add_test(NAME gafro_example_${example}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${example}> "-DEXPECT=check ${example}: max error"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_output.cmake)
  endforeach()
  if(GAFRO_EXAMPLES_ROS)
    # Without ROS: the six solves and their independent check.
    add_test(NAME gafro_example_visualizing_geometric_primitives
      COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:visualizing_geometric_primitives>;--check"
              "-DEXPECT=check visualizing_geometric_primitives: max error" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_output.cmake)
    find_package(roslaunch REQUIRED)
    roslaunch_add_file_check(launch)
  endif()
endif()
