# gafro tests. Under catkin the GoogleTest programs are catkin gtests (run by `catkin_make run_tests`);
# standalone they are CTest tests. The compile-fail tests are CTest tests in both cases.

if(NOT GAFRO_CATKIN)
  find_package(GTest REQUIRED)
endif()

function(gafro_add_gtest name)
  if(GAFRO_CATKIN)
    catkin_add_gtest(${name} ${ARGN})
    if(NOT TARGET ${name})
      message(FATAL_ERROR "gafro: GoogleTest not found (install libgtest-dev); the test ${name} cannot be built")
    endif()
    target_link_libraries(${name} gafro::gafro GTest::gtest_main)
  else()
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} gafro::gafro GTest::gtest GTest::gtest_main)
    add_test(NAME ${name} COMMAND ${name})
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # In an optimised build the suites compile at -O1: the same arithmetic as the build's -O2/-O3 (no fast-math, no FMA
  # contraction on generic x86-64) for a quarter less compile time (53 s -> 39 s for test_versors). The code at the
  # build's own flags is what the examples' --check runs, the ROS tests and the Python tests exercise; the vectorised
  # kernels' suites, whose subject is the optimised code, keep the build's flags.
  if(NOT name MATCHES "^gafro_test_vector_kernels")
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  endif()
endfunction()

# The suites of robots and robot files link gafro::io (the readers and the writer); the algebra's link gafro::gafro
# alone, which shows that it needs neither yaml-cpp nor XML.
function(gafro_add_robot_gtest name)
  gafro_add_gtest(${name} ${ARGN})
  target_link_libraries(${name} gafro::io)
  if(TARGET gafro::urdf)
    target_link_libraries(${name} gafro::urdf)
  endif()
endfunction()

gafro_add_gtest(gafro_test_reference_algebra test_reference_algebra.cpp)
# What a multivector is (gafro::classify) against primitives built by the reference algebra.
gafro_add_gtest(gafro_test_classification test_classification.cpp)
gafro_add_gtest(gafro_test_multivector test_multivector.cpp)
gafro_add_gtest(gafro_test_primitives test_primitives.cpp)
gafro_add_gtest(gafro_test_versors test_versors.cpp)
# The facts the tutorials (gafro_examples) show, against closed forms and references computed without gafro.
gafro_add_gtest(gafro_test_algebra_closed_forms test_algebra_closed_forms.cpp)

# The vectorised kernels: two-lane at the baseline (this test as every other), four-lane where AVX is enabled
# (the second program, built for the host).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native GAFRO_COMPILER_HAS_MARCH_NATIVE)
gafro_add_gtest(gafro_test_vector_kernels test_vector_kernels.cpp)
if(GAFRO_COMPILER_HAS_MARCH_NATIVE)
  gafro_add_gtest(gafro_test_vector_kernels_native test_vector_kernels.cpp)
  target_compile_options(gafro_test_vector_kernels_native PRIVATE -march=native)
endif()

# Robots against Orocos KDL, built from the same URDF files. This test must not be compiled with
# -march=native: the prebuilt KDL then crashes in its destructors (Eigen alignment mismatch).
# kdl_parser's configuration pulls in pluginlib and ament, which run a Python interpreter that must import
# the ROS modules (ament_package): pick one that can, before they take the first python3 on PATH (a pyenv or
# conda interpreter there lacks them).
if(NOT TARGET Python3::Interpreter AND NOT DEFINED Python3_EXECUTABLE)
  find_program(GAFRO_PATH_PYTHON3 python3)
  foreach(candidate IN ITEMS ${GAFRO_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import ament_package" RESULT_VARIABLE imports OUTPUT_QUIET ERROR_QUIET)
      if(imports EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python interpreter of the ROS CMake modules")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(orocos_kdl QUIET)
find_package(kdl_parser QUIET)
if(GAFRO_HAS_YAML)
  gafro_add_robot_gtest(gafro_test_robot_model test_robot_model.cpp)
  gafro_add_robot_gtest(gafro_test_robot_files test_robot_files.cpp)
  # The fuzz targets' corpora and regression inputs (../../fuzz) are replayed by the loaders' suites.
  target_compile_definitions(gafro_test_robot_files PRIVATE GAFRO_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz")
  # It reads the shipped files with yaml-cpp too, to compare them key by key.
  target_link_libraries(gafro_test_robot_files yaml-cpp)
  gafro_add_robot_gtest(gafro_test_inverse_kinematics test_inverse_kinematics.cpp)
  # Optimal control of the Panda: the integrator's Jacobians and the costs' gradients against finite differences,
  # box-FDDP reaching every tool/target pair within the limits, an infeasible warm start, model predictive control.
  gafro_add_robot_gtest(gafro_test_optimal_control test_optimal_control.cpp)
  # The facts the tutorials about robots show, against closed forms and references computed without gafro.
  gafro_add_robot_gtest(gafro_test_closed_form_arm test_closed_form_arm.cpp)
  gafro_add_robot_gtest(gafro_test_robot_file_references test_robot_file_references.cpp)
  gafro_add_robot_gtest(gafro_test_panda_references test_panda_references.cpp)
  if(orocos_kdl_FOUND AND kdl_parser_FOUND)
    gafro_add_robot_gtest(gafro_test_robot_kdl test_robot_kdl.cpp)
    target_include_directories(gafro_test_robot_kdl PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
    target_link_libraries(gafro_test_robot_kdl ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
    if(GAFRO_HAS_URDF)
      gafro_add_robot_gtest(gafro_test_urdf test_urdf.cpp)
      target_include_directories(gafro_test_urdf PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
      # urdfdom (what robot_state_publisher and kdl_parser read URDF with) is the independent reader it is compared with.
      find_package(urdfdom REQUIRED)
      target_link_libraries(gafro_test_urdf ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES} urdfdom::urdfdom_model)
      target_compile_definitions(gafro_test_urdf PRIVATE GAFRO_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}"
                                                     GAFRO_FUZZ_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../../fuzz")
      # The real vendors' files of robots/real (SOURCES.md) and edge cases of real files against KDL's tree.
      gafro_add_robot_gtest(gafro_test_real_robots test_real_robots.cpp)
      target_include_directories(gafro_test_real_robots PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
      target_link_libraries(gafro_test_real_robots ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
      target_compile_definitions(gafro_test_real_robots PRIVATE GAFRO_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}")
      # Manipulator<T, Eigen::Dynamic> against the fixed-size Panda and the real robots' chains against KDL.
      gafro_add_robot_gtest(gafro_test_dynamic_manipulator test_dynamic_manipulator.cpp)
      target_include_directories(gafro_test_dynamic_manipulator PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
      target_link_libraries(gafro_test_dynamic_manipulator ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
      target_compile_definitions(gafro_test_dynamic_manipulator PRIVATE GAFRO_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}")
      # The analytic derivatives of the dynamics and M^-1 against finite differences, automatic differentiation and
      # the mass matrix, on the shipped robots and the real ones of robots/real.
      gafro_add_robot_gtest(gafro_test_dynamics_derivatives test_dynamics_derivatives.cpp)
      target_compile_definitions(gafro_test_dynamics_derivatives PRIVATE GAFRO_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
  else()
    message(FATAL_ERROR "gafro: Orocos KDL and kdl_parser are needed for the robot tests (liborocos-kdl-dev, libkdl-parser-dev)")
  endif()
endif()

# The README's C++ blocks compile as written (the ROS one is compiled by gafro_ros' tests).
set(GAFRO_README ${CMAKE_CURRENT_SOURCE_DIR}/../../README.md)
if(GAFRO_HAS_YAML AND EXISTS ${GAFRO_README})
  include(${CMAKE_CURRENT_SOURCE_DIR}/../cmake/gafroReadmeSnippets.cmake)
  gafro_readme_snippets(${GAFRO_README} ${CMAKE_CURRENT_BINARY_DIR} GAFRO_README_SNIPPETS "#include <gafro/" "gafro_ros")
  add_library(gafro_readme_snippets OBJECT ${GAFRO_README_SNIPPETS})
  target_link_libraries(gafro_readme_snippets PRIVATE gafro::io)
  # Compiled, never run: unoptimised (the back end's time is most of the unit's at -O3).
  target_compile_options(gafro_readme_snippets PRIVATE -O0)
endif()

# Compile-fail tests: each source must fail to compile with the stated diagnostic when
# GAFRO_EXPECT_COMPILE_ERROR is defined, and compile cleanly without it (the control, which shows the
# failure comes from the checked line and not from something else in the file).
function(gafro_add_compile_fail_test name source regex)
  add_library(${name}_control OBJECT EXCLUDE_FROM_ALL compile_fail/${source})
  target_link_libraries(${name}_control PRIVATE gafro::gafro)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL compile_fail/${source})
  target_link_libraries(${name} PRIVATE gafro::gafro)
  target_compile_definitions(${name} PRIVATE GAFRO_EXPECT_COMPILE_ERROR)
  add_test(NAME ${name}_control COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name}_control)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()

gafro_add_compile_fail_test(gafro_compile_fail_missing_blade missing_blade.cpp "has\\(blade\\)")
gafro_add_compile_fail_test(gafro_compile_fail_bivector_to_point bivector_to_point.cpp "conversion from .+gafro::Product<.+ProductKind::outer>.+ to non-scalar type .+gafro::Point<double>.+ requested")
gafro_add_compile_fail_test(gafro_compile_fail_unordered_blades unordered_blades.cpp "blades must be listed in strictly ascending order")
gafro_add_compile_fail_test(gafro_compile_fail_motor_product_to_rotor motor_product_to_rotor.cpp
                            "conversion from .+gafro::Motor<double>.+ to non-scalar type .+gafro::Rotor<double>.+ requested")
