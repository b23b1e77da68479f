cmake_minimum_required(VERSION 3.16)
project(gafro_examples LANGUAGES CXX)

# The tutorial programs of the paper, built by catkin (or standalone against an installed gafro).
# Inside a catkin workspace the toplevel has defined CATKIN_DEVEL_PREFIX before this file runs.
if(DEFINED CATKIN_DEVEL_PREFIX)
  find_package(catkin REQUIRED COMPONENTS gafro)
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

# Each example is run by a test that requires exit code 0 and its closing check line.
if(NOT DEFINED CATKIN_ENABLE_TESTING OR CATKIN_ENABLE_TESTING)
  enable_testing()
  foreach(example IN LISTS GAFRO_EXAMPLES)
    add_test(NAME gafro_example_${example}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${example}> "-DEXPECT=check ${example}: max error"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_output.cmake)
  endforeach()
endif()
