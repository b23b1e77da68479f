cmake_minimum_required(VERSION 3.16)
project(gafro_rviz_plugins LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# gafro_ros is not among the components: its ${catkin_LIBRARIES} would bring the inverse-kinematics node and the
# primitive publisher too. The displays link its conversions library alone, a target of this workspace.
find_package(catkin REQUIRED COMPONENTS gafro gafro_msgs rviz pluginlib roscpp std_msgs)
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)

catkin_package(CATKIN_DEPENDS gafro gafro_msgs gafro_ros rviz pluginlib roscpp std_msgs)

# Qt's "signals"/"slots" macros clash with boost and OGRE; the displays use Qt5's functor connections.
add_definitions(-DQT_NO_KEYWORDS)

# The plain geometry and the message reading: no OGRE, unit-tested on their own.
add_library(gafro_rviz_geometry STATIC src/geometry.cpp src/primitive_shape.cpp)
set_target_properties(gafro_rviz_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(gafro_rviz_geometry PUBLIC src ${catkin_INCLUDE_DIRS})
target_link_libraries(gafro_rviz_geometry PUBLIC gafro_ros_conversions ${catkin_LIBRARIES})
add_dependencies(gafro_rviz_geometry ${catkin_EXPORTED_TARGETS})

add_library(gafro_rviz_plugins src/displays.cpp src/primitive_visual.cpp src/frame_rate_display.cpp)
# Each library compiles as one translation unit: the rviz, OGRE and Qt headers once, not once per source.
# CMAKE_UNITY_BUILD, when given, decides (OFF: each source alone, as a check that each includes what it uses).
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set_target_properties(gafro_rviz_geometry gafro_rviz_plugins PROPERTIES UNITY_BUILD ON)
endif()
target_link_libraries(gafro_rviz_plugins gafro_rviz_geometry ${catkin_LIBRARIES} Qt5::Widgets)

install(TARGETS gafro_rviz_plugins LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/headless_rviz.py scripts/showcase.py scripts/measure_frame_rate.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/conformal.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
endif()
