# Unit tests of the geometry and of reading messages (no OGRE, no display), and the headless rviz test.
catkin_add_gtest(gafro_rviz_test_geometry test_geometry.cpp)
target_link_libraries(gafro_rviz_test_geometry gafro_rviz_geometry gtest_main)
catkin_add_gtest(gafro_rviz_test_primitive_shape test_primitive_shape.cpp)
target_link_libraries(gafro_rviz_test_primitive_shape gafro_rviz_geometry gtest_main)
# The fuzz target rviz_messages' corpus and regression inputs (../../fuzz) are replayed by this suite.
target_compile_definitions(gafro_rviz_test_primitive_shape PRIVATE GAFRO_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz")

# rviz under Xvfb with Mesa's software GL: every display loads, draws where its primitive projects, and
# survives invalid messages.
# Off in the sanitizer build (scripts/run_sanitizers.sh): Debian's rviz cannot load a sanitized plugin.
option(GAFRO_RVIZ_HEADLESS_TEST "Run rviz headless with the gafro displays as a rostest" ON)
if(GAFRO_RVIZ_HEADLESS_TEST)
  find_package(rostest REQUIRED)
  add_rostest(rviz_displays.test DEPENDENCIES gafro_rviz_plugins)
endif()
