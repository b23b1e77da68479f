# gafro_ros tests: two gtest programs that need no ROS master, and rostests of the nodes.
find_package(rostest REQUIRED)
find_package(kdl_parser REQUIRED)
find_package(orocos_kdl REQUIRED)

catkin_add_gtest(gafro_ros_test_conversions test_conversions.cpp)
# tf2_ros's Buffer transforms the Stamped primitives in the test.
target_link_libraries(gafro_ros_test_conversions gafro_ros_conversions ${catkin_LIBRARIES})
# The fuzz targets' corpora and regression inputs (../../fuzz) are replayed by these suites.
target_compile_definitions(gafro_ros_test_conversions PRIVATE GAFRO_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz")

catkin_add_gtest(gafro_ros_test_robots_and_nodes test_robots_and_nodes.cpp)
target_link_libraries(gafro_ros_test_robots_and_nodes gafro_ros_inverse_kinematics gafro_ros_primitive_publisher ${kdl_parser_LIBRARIES}
  ${orocos_kdl_LIBRARIES})
target_include_directories(gafro_ros_test_robots_and_nodes PRIVATE ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(gafro_ros_test_robots_and_nodes PRIVATE
  URDF_TO_YAML="$<TARGET_FILE:urdf_to_yaml>" GAFRO_ROS_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}"
  GAFRO_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz")
add_dependencies(gafro_ros_test_robots_and_nodes urdf_to_yaml)

add_rostest_gtest(gafro_ros_test_inverse_kinematics_node inverse_kinematics_node.test test_inverse_kinematics_node.cpp)
target_link_libraries(gafro_ros_test_inverse_kinematics_node ${catkin_LIBRARIES} ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(gafro_ros_test_inverse_kinematics_node PRIVATE ${catkin_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(gafro_ros_test_inverse_kinematics_node ${catkin_EXPORTED_TARGETS} inverse_kinematics_node)

# The node served with five vendors' URDF files (gafro/tests/robots/real), checked by KDL; urdfdom reads the limits.
add_rostest_gtest(gafro_ros_test_node_on_real_robots node_on_real_robots.test test_node_on_real_robots.cpp)
target_link_libraries(gafro_ros_test_node_on_real_robots gafro::urdf ${catkin_LIBRARIES} ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(gafro_ros_test_node_on_real_robots PRIVATE ${catkin_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(gafro_ros_test_node_on_real_robots ${catkin_EXPORTED_TARGETS} inverse_kinematics_node)

# The optimal-control node on the Panda: plans checked by KDL and urdfdom, targets in another tf frame, refusals, and the
# simulated robot under model predictive control.
add_rostest_gtest(gafro_ros_test_optimal_control_node optimal_control_node.test test_optimal_control_node.cpp)
target_link_libraries(gafro_ros_test_optimal_control_node ${catkin_LIBRARIES} ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(gafro_ros_test_optimal_control_node PRIVATE ${catkin_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(gafro_ros_test_optimal_control_node ${catkin_EXPORTED_TARGETS} optimal_control_node)

# The README's gafro_ros block compiles as written (the core's blocks are compiled by gafro's tests).
set(GAFRO_ROS_README ${CMAKE_CURRENT_SOURCE_DIR}/../../README.md)
set(GAFRO_SNIPPETS_CMAKE ${CMAKE_CURRENT_SOURCE_DIR}/../../gafro/cmake/gafroReadmeSnippets.cmake)
if(EXISTS ${GAFRO_ROS_README} AND EXISTS ${GAFRO_SNIPPETS_CMAKE})
  include(${GAFRO_SNIPPETS_CMAKE})
  gafro_readme_snippets(${GAFRO_ROS_README} ${CMAKE_CURRENT_BINARY_DIR} GAFRO_ROS_README_SNIPPETS "#include <gafro_ros/" "^$")
  add_library(gafro_ros_readme_snippets OBJECT ${GAFRO_ROS_README_SNIPPETS})
  target_link_libraries(gafro_ros_readme_snippets PRIVATE gafro_ros_conversions gafro_ros_inverse_kinematics gafro_ros_primitive_publisher)
endif()

# The headline launches end to end: tf from the start, the interactive marker dragged (the Panda, and the UR5
# through the general launch); one client program, two robots.
add_rostest_gtest(gafro_ros_test_interactive_target franka_interactive_target.test test_interactive_target.cpp)
add_rostest(ur5_interactive_target.test DEPENDENCIES gafro_ros_test_interactive_target)
target_link_libraries(gafro_ros_test_interactive_target gafro::urdf ${catkin_LIBRARIES} ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_include_directories(gafro_ros_test_interactive_target PRIVATE ${catkin_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
add_dependencies(gafro_ros_test_interactive_target ${catkin_EXPORTED_TARGETS} inverse_kinematics_node)
