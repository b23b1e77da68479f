cmake_minimum_required(VERSION 3.16)
project(gafro VERSION 0.1.0 LANGUAGES CXX)

# gafro is header-only. It builds standalone (cmake -S gafro -B build) and as a catkin package.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Inside a catkin workspace the toplevel has defined CATKIN_DEVEL_PREFIX before this file runs; test
# it before find_package(catkin), which defines it too.
if(DEFINED CATKIN_DEVEL_PREFIX)
  set(GAFRO_CATKIN ON)
  find_package(catkin REQUIRED)
else()
  set(GAFRO_CATKIN OFF)
endif()

add_library(gafro INTERFACE)
add_library(gafro::gafro ALIAS gafro)
target_include_directories(gafro INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gafro INTERFACE Eigen3::Eigen)

# Robot files (YAML, with yaml-cpp): loadSystem, FrankaEmikaRobot, UR5. The shipped files are found through
# GAFRO_ROBOT_DIRECTORY, the source tree when built, the install tree when installed ($<INSTALL_PREFIX> is where
# the package is found, so a prefix chosen at install time or a moved installation works; the environment
# variable GAFRO_ROBOT_DIRECTORY overrides, and without the target the headers look beside themselves).
find_package(yaml-cpp QUIET)
if(yaml-cpp_FOUND)
  target_link_libraries(gafro INTERFACE yaml-cpp)
  set(GAFRO_HAS_YAML ON)
endif()
include(GNUInstallDirs)
target_compile_definitions(gafro INTERFACE
  $<BUILD_INTERFACE:GAFRO_ROBOT_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/robots">
  $<INSTALL_INTERFACE:GAFRO_ROBOT_DIRECTORY="$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/gafro/robots">)
# Only the language level is required of users; no optimisation or architecture flags.
target_compile_features(gafro INTERFACE cxx_std_20)

# URDF robot descriptions (with urdfdom): gafro::urdf, <gafro/urdf.hpp>, loadSystemFromUrdf.
find_package(urdfdom QUIET)
find_package(tinyxml2 QUIET)
if(urdfdom_FOUND AND tinyxml2_FOUND AND yaml-cpp_FOUND)
  set(GAFRO_HAS_URDF ON)
  add_library(gafro_urdf INTERFACE)
  add_library(gafro::urdf ALIAS gafro_urdf)
  set_target_properties(gafro_urdf PROPERTIES EXPORT_NAME urdf)
  target_link_libraries(gafro_urdf INTERFACE gafro urdfdom::urdfdom_model tinyxml2::tinyxml2)
  message(STATUS "gafro: urdfdom found, gafro::urdf built")
else()
  set(GAFRO_HAS_URDF OFF)
  message(STATUS "gafro: urdfdom or tinyxml2 not found (liburdfdom-dev, libtinyxml2-dev), gafro::urdf not built")
endif()

if(GAFRO_CATKIN)
  catkin_package(INCLUDE_DIRS include DEPENDS EIGEN3)
endif()

include(CMakePackageConfigHelpers)
install(TARGETS gafro EXPORT gafroTargets)
if(GAFRO_HAS_URDF)
  install(TARGETS gafro_urdf EXPORT gafroTargets)
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gafro/robots)
install(EXPORT gafroTargets NAMESPACE gafro:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gafro)
configure_package_config_file(cmake/gafroConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/gafroConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gafro)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gafroConfigVersion.cmake COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gafroConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/gafroConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gafro)
configure_file(cmake/gafro.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gafro.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gafro.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

option(GAFRO_BUILD_TESTS "Build the gafro tests" ON)
# The benchmarks are built only on request (scripts/run_benchmarks.sh asks): they are no test.
option(GAFRO_BUILD_BENCHMARKS "Build the gafro benchmarks (needs Google Benchmark)" OFF)

if(GAFRO_BUILD_TESTS AND (NOT GAFRO_CATKIN OR CATKIN_ENABLE_TESTING))
  if(NOT GAFRO_CATKIN)
    enable_testing()
  endif()
  add_subdirectory(tests)
endif()

if(GAFRO_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmark)
  else()
    message(STATUS "gafro: Google Benchmark not found, benchmarks not built")
  endif()
endif()
