cmake_minimum_required(VERSION 3.16)
project(gafro VERSION 0.1.0 LANGUAGES CXX)

# gafro::gafro is header-only; gafro::io (robot files) is compiled. It builds standalone (cmake -S gafro -B build) and as a catkin package.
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

include(GNUInstallDirs)
# The shipped robot files are found through GAFRO_ROBOT_DIRECTORY (robotDirectory(), inline in the headers): the
# source tree when built, the install tree when installed ($<INSTALL_PREFIX> is where the package is found, so a
# prefix chosen at install time or a moved installation works; the environment variable GAFRO_ROBOT_DIRECTORY
# overrides, and without the target the headers look beside themselves).
target_compile_definitions(gafro INTERFACE
  $<BUILD_INTERFACE:GAFRO_ROBOT_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/robots">
  $<INSTALL_INTERFACE:GAFRO_ROBOT_DIRECTORY="$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/gafro/robots">)
# Only the language level is required of users; no optimisation or architecture flags.
target_compile_features(gafro INTERFACE cxx_std_20)

# Robot files: gafro::io, a compiled library (static, position-independent, so that it links into executables,
# shared libraries and the Python module alike) holding the YAML reader and writer (yaml-cpp) and, where tinyxml2 is
# found, the URDF reader (its own element readers on one tinyxml2 document). loadSystem, toRobotFile, FrankaEmikaRobot and UR5 need it; the algebra, the
# systems built in code and the algorithms (gafro::gafro) need neither yaml-cpp nor XML. gafro::urdf, kept for the
# projects that name it, is gafro::io with its URDF reader.
find_package(yaml-cpp QUIET)
find_package(tinyxml2 QUIET)
set(GAFRO_HAS_YAML ${yaml-cpp_FOUND})
if(GAFRO_HAS_YAML AND tinyxml2_FOUND)
  set(GAFRO_HAS_URDF ON)
else()
  set(GAFRO_HAS_URDF OFF)
endif()
if(GAFRO_HAS_YAML)
  # The robot files' readers and writer, and the double-precision robot classes compiled once (src/robot/), which
  # the units of its users then do not instantiate again (GAFRO_COMPILED_ROBOTS: see robot/CompiledRobots.hpp).
  add_library(gafro_io STATIC src/io/YamlReader.cpp src/io/YamlWriter.cpp $<$<BOOL:${GAFRO_HAS_URDF}>:src/io/UrdfReader.cpp>
    src/robot/System.cpp src/robot/Manipulator6.cpp src/robot/Manipulator7.cpp src/robot/ManipulatorDynamic.cpp)
  add_library(gafro::io ALIAS gafro_io)
  set_target_properties(gafro_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(gafro_io PUBLIC gafro PRIVATE yaml-cpp)
  # PUBLIC: the readers' own units take the robot classes from src/robot/ too, instead of instantiating them again.
  target_compile_definitions(gafro_io PUBLIC GAFRO_COMPILED_ROBOTS)
  # As fast as a user's own instantiation: a unit that instantiates a whole class (every member of System or of a
  # Manipulator) is large, and GCC's limit on a unit's growth by inlining then stops it inlining the small kernels the
  # algorithms are made of, which made the compiled kinematics and dynamics 1.5 to 1.9 times slower than the
  # header-only ones (gafro_benchmark_robot: forward kinematics 225 vs 130 ns, ABA 1443 vs 775 ns); with the limits
  # raised they are at par (148 ns, 931 ns in the same run as KDL's 516 ns and 3852 ns). No semantic interposition:
  # nothing interposes a static library's functions. Flags of the library's own build, not of its users'.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(gafro_io PRIVATE -fno-semantic-interposition "SHELL:--param inline-unit-growth=400"
                                            "SHELL:--param large-unit-insns=200000")
  endif()
  # The library's own build is optimised when no build type is chosen (a plain `cmake -S gafro -B build`); no flag
  # of this reaches users.
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    target_compile_options(gafro_io PRIVATE -O2)
  endif()
  message(STATUS "gafro: yaml-cpp found, gafro::io built")
else()
  message(STATUS "gafro: yaml-cpp not found (libyaml-cpp-dev), gafro::io (robot files, FrankaEmikaRobot, UR5) not built")
endif()
if(GAFRO_HAS_URDF)
  target_link_libraries(gafro_io PRIVATE tinyxml2::tinyxml2)
  add_library(gafro_urdf INTERFACE)
  add_library(gafro::urdf ALIAS gafro_urdf)
  set_target_properties(gafro_urdf PROPERTIES EXPORT_NAME urdf)
  target_link_libraries(gafro_urdf INTERFACE gafro_io)
  message(STATUS "gafro: tinyxml2 found, gafro::io reads URDF (gafro::urdf)")
else()
  message(STATUS "gafro: tinyxml2 not found (libtinyxml2-dev), gafro::io without its URDF reader")
endif()

if(GAFRO_CATKIN)
  if(GAFRO_HAS_YAML)
    # gafro_io is static: a catkin package built against this one links what it links, by absolute path.
    find_library(GAFRO_YAML_CPP_LIBRARY NAMES yaml-cpp REQUIRED)
    set(GAFRO_CATKIN_LIBRARIES gafro_io ${GAFRO_YAML_CPP_LIBRARY})
    if(GAFRO_HAS_URDF)
      find_library(GAFRO_TINYXML2_LIBRARY NAMES tinyxml2 REQUIRED)
      list(APPEND GAFRO_CATKIN_LIBRARIES ${GAFRO_TINYXML2_LIBRARY})
    endif()
    catkin_package(INCLUDE_DIRS include LIBRARIES ${GAFRO_CATKIN_LIBRARIES} DEPENDS EIGEN3)
  else()
    catkin_package(INCLUDE_DIRS include DEPENDS EIGEN3)
  endif()
endif()

include(CMakePackageConfigHelpers)
install(TARGETS gafro EXPORT gafroTargets)
if(GAFRO_HAS_YAML)
  install(TARGETS gafro_io EXPORT gafroTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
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
if(GAFRO_HAS_YAML)
  set(GAFRO_PC_LIBS "-L\${libdir} -lgafro_io")
  # The robot classes gafro_io holds compiled (robot/CompiledRobots.hpp).
  set(GAFRO_PC_CFLAGS " -DGAFRO_COMPILED_ROBOTS")
  set(GAFRO_PC_REQUIRES "yaml-cpp")
  if(GAFRO_HAS_URDF)
    set(GAFRO_PC_REQUIRES "yaml-cpp tinyxml2")
  endif()
endif()
configure_file(cmake/gafro.pc.in ${CMAKE_CURRENT_BINARY_DIR}/gafro.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gafro.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# Python bindings (pybind11; Debian: pybind11-dev, python3-dev, python3-numpy): the module `gafro`, built when pybind11
# and the interpreter's headers are found. The interpreter is the one given (PYTHON_EXECUTABLE, as catkin sets it), else
# the first python3 that can import numpy: one first on PATH without it (a pyenv or conda interpreter) is passed over.
if(NOT DEFINED PYTHON_EXECUTABLE)
  if(DEFINED Python3_EXECUTABLE)
    set(PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH "The Python interpreter of the gafro module")
  else()
    find_program(GAFRO_PATH_PYTHON3 python3)
    foreach(candidate IN ITEMS ${GAFRO_PATH_PYTHON3} /usr/bin/python3)
      if(EXISTS "${candidate}")
        execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE imports OUTPUT_QUIET ERROR_QUIET)
        if(imports EQUAL 0)
          set(PYTHON_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python interpreter of the gafro module")
          break()
        endif()
      endif()
    endforeach()
  endif()
endif()
set(GAFRO_PYTHON_HEADERS_FOUND OFF)
if(DEFINED PYTHON_EXECUTABLE)
  execute_process(COMMAND "${PYTHON_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_paths()['include'])"
    OUTPUT_VARIABLE GAFRO_PYTHON_INCLUDE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(GAFRO_PYTHON_INCLUDE AND EXISTS "${GAFRO_PYTHON_INCLUDE}/Python.h")
    set(GAFRO_PYTHON_HEADERS_FOUND ON)
  endif()
endif()
if(GAFRO_PYTHON_HEADERS_FOUND)
  # catkin defines PYTHON_VERSION (the version it asks for); pybind11 reads its own variable.
  if(DEFINED PYTHON_VERSION AND NOT DEFINED PYBIND11_PYTHON_VERSION)
    set(PYBIND11_PYTHON_VERSION "${PYTHON_VERSION}")
  endif()
  find_package(pybind11 CONFIG QUIET)
endif()
# The module reads robot files: it needs gafro::io (yaml-cpp).
if(pybind11_FOUND AND GAFRO_HAS_YAML)
  set(GAFRO_PYTHON_DEFAULT ON)
else()
  set(GAFRO_PYTHON_DEFAULT OFF)
endif()
option(GAFRO_BUILD_PYTHON "Build the Python module gafro (needs pybind11 and the Python headers)" ${GAFRO_PYTHON_DEFAULT})
if(GAFRO_BUILD_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "gafro: GAFRO_BUILD_PYTHON is ON but pybind11 or the headers of ${PYTHON_EXECUTABLE} were not found "
                      "(pybind11-dev, python3-dev)")
elseif(GAFRO_BUILD_PYTHON AND NOT GAFRO_HAS_YAML)
  message(FATAL_ERROR "gafro: GAFRO_BUILD_PYTHON is ON but yaml-cpp was not found (libyaml-cpp-dev): the module needs gafro::io")
elseif(GAFRO_BUILD_PYTHON)
  message(STATUS "gafro: pybind11 found, the Python module gafro is built for ${PYTHON_EXECUTABLE}")
else()
  message(STATUS "gafro: the Python module is not built (pybind11-dev, python3-dev, python3-numpy)")
endif()

option(GAFRO_BUILD_TESTS "Build the gafro tests" ON)
# The benchmarks are built only on request (scripts/run_benchmarks.sh asks): they are no test.
option(GAFRO_BUILD_BENCHMARKS "Build the gafro benchmarks (needs Google Benchmark)" OFF)

if(GAFRO_BUILD_TESTS AND (NOT GAFRO_CATKIN OR CATKIN_ENABLE_TESTING))
  if(NOT GAFRO_CATKIN)
    enable_testing()
  endif()
  add_subdirectory(tests)
endif()

# After the tests: the module's pytest suite joins them.
if(GAFRO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GAFRO_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmark)
  else()
    message(STATUS "gafro: Google Benchmark not found, benchmarks not built")
  endif()
endif()
