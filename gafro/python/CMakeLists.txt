# The Python module `gafro` (pybind11): a package directory gafro/ holding __init__.py and the extension _gafro.
# Under catkin it is built into the devel space's Python directory (on PYTHONPATH after `source devel/setup.bash`);
# standalone into <build>/python (PYTHONPATH=<build>/python). Both install to the Python directory of the prefix.
#
# The bindings are split into translation units that build in parallel. The manipulators (1 to 7 joints), their
# inverse kinematics and the Panda's optimal control are plain C++: an object library that includes no pybind11 (whose
# inline core costs every unit that includes it several seconds), a few sizes per unit (most of a unit's time goes to
# the algebra they share); the optimal control, box-FDDP of every tool/target pair, is a unit of its own.

set(GAFRO_PYTHON_MODEL_SOURCES
  src/manipulator_run_time_size.cpp
  src/manipulator_ur5_panda.cpp
  src/inverse_kinematics_run_time_size.cpp
  src/inverse_kinematics_ur5_panda.cpp
  src/optimal_control_panda.cpp)
# The binding units, one area each (bindings.hpp lists them in the order module.cpp binds them).
set(GAFRO_PYTHON_BINDING_SOURCES
  src/module.cpp
  src/conversions.cpp
  src/errors.cpp
  src/algebra.cpp
  src/multivector_interface.cpp
  src/primitives.cpp
  src/versors.cpp
  src/screws.cpp
  src/incidence.cpp
  src/system_structure.cpp
  src/system_dynamics.cpp
  src/robot_files.cpp
  src/manipulator_class.cpp
  src/manipulator_kinematics.cpp
  src/manipulator_dynamics.cpp
  src/optimization.cpp
  src/optimal_control.cpp)

add_library(_gafro_models OBJECT ${GAFRO_PYTHON_MODEL_SOURCES})
target_link_libraries(_gafro_models PRIVATE gafro::io)
set_target_properties(_gafro_models PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_precompile_headers(_gafro_models PRIVATE <gafro/optimization.hpp>)

add_library(_gafro_bindings OBJECT ${GAFRO_PYTHON_BINDING_SOURCES})
target_link_libraries(_gafro_bindings PRIVATE pybind11::module gafro::io)
if(GAFRO_HAS_URDF)
  target_link_libraries(_gafro_bindings PRIVATE gafro::urdf)
  target_compile_definitions(_gafro_bindings PRIVATE GAFRO_PYTHON_HAS_URDF)
endif()
set_target_properties(_gafro_bindings PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The binding files are one area each for the reader; the compiler gets them as two units (the algebra's, the
# robots'), one per core of a small machine: each unit pays pybind11's and gafro's templates once, not per file.
set_target_properties(_gafro_bindings PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(src/module.cpp src/conversions.cpp src/errors.cpp src/algebra.cpp src/multivector_interface.cpp
  src/primitives.cpp src/versors.cpp src/screws.cpp src/incidence.cpp PROPERTIES UNITY_GROUP algebra)
set_source_files_properties(src/system_structure.cpp src/system_dynamics.cpp src/robot_files.cpp src/manipulator_class.cpp
  src/manipulator_kinematics.cpp src/manipulator_dynamics.cpp src/optimization.cpp src/optimal_control.cpp PROPERTIES UNITY_GROUP robots)
# The headers of pybind11 and gafro are parsed once for all binding units.
target_precompile_headers(_gafro_bindings PRIVATE <pybind11/eigen.h> <pybind11/numpy.h> <pybind11/pybind11.h> <pybind11/stl.h> <gafro/optimization.hpp>)

# The computations' objects come first on the link line: a template function that both they (-O3) and the glue (-Os)
# instantiate is then linked from them (the linker keeps the first copy), and the kinematics run at C++ speed.
pybind11_add_module(_gafro MODULE NO_EXTRAS $<TARGET_OBJECTS:_gafro_models> $<TARGET_OBJECTS:_gafro_bindings>)
target_link_libraries(_gafro PRIVATE gafro::io)
if(GAFRO_HAS_URDF)
  target_link_libraries(_gafro PRIVATE gafro::urdf)
endif()

# The bindings' benchmark (benchmark/benchmark_bindings.py) times the same computations in plain C++: the extension
# gafro._gafro_benchmark, built beside the module with the benchmarks (GAFRO_BUILD_BENCHMARKS, as run_benchmarks.sh
# builds) and not installed, so that the shipped module holds no benchmark code and the test build does not compile
# the Panda's timings once more. Its timings have the computations' flags, its glue the bindings' (below).
set(GAFRO_PYTHON_BENCHMARK ${GAFRO_BUILD_BENCHMARKS})
set(GAFRO_PYTHON_COMPUTATION_TARGETS _gafro_models)
set(GAFRO_PYTHON_GLUE_TARGETS _gafro_bindings)
if(GAFRO_PYTHON_BENCHMARK)
  add_library(_gafro_benchmark_timings OBJECT src/benchmark_timings.cpp)
  target_link_libraries(_gafro_benchmark_timings PRIVATE gafro::io)
  add_library(_gafro_benchmark_bindings OBJECT src/benchmark_module.cpp)
  target_link_libraries(_gafro_benchmark_bindings PRIVATE pybind11::module gafro::io)
  set_target_properties(_gafro_benchmark_timings _gafro_benchmark_bindings PROPERTIES
    POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  pybind11_add_module(_gafro_benchmark MODULE NO_EXTRAS $<TARGET_OBJECTS:_gafro_benchmark_timings> $<TARGET_OBJECTS:_gafro_benchmark_bindings>)
  target_link_libraries(_gafro_benchmark PRIVATE gafro::io)
  list(APPEND GAFRO_PYTHON_COMPUTATION_TARGETS _gafro_benchmark_timings)
  list(APPEND GAFRO_PYTHON_GLUE_TARGETS _gafro_benchmark_bindings)
endif()

# Flags. The computations (manipulators, inverse kinematics) have the build type's flags, and -O3 -DNDEBUG when no build
# type is chosen (a plain `cmake -S gafro -B build`). The binding units hold glue code, where size matters more than
# speed: -Os except in Debug builds (pybind11's OPT_SIZE). The benchmark's timings are computations, its module glue.
# The flags are recorded for the benchmark (gafro._gafro_benchmark.flags).
get_property(GAFRO_PYTHON_MULTI_CONFIG GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
string(TOUPPER "${CMAKE_BUILD_TYPE}" GAFRO_PYTHON_BUILD_TYPE)
if(NOT GAFRO_PYTHON_MULTI_CONFIG AND NOT CMAKE_BUILD_TYPE)
  foreach(target IN LISTS GAFRO_PYTHON_COMPUTATION_TARGETS)
    target_compile_options(${target} PRIVATE -O3 -DNDEBUG)
  endforeach()
  foreach(target IN LISTS GAFRO_PYTHON_GLUE_TARGETS)
    target_compile_options(${target} PRIVATE -Os -DNDEBUG)
  endforeach()
  set(GAFRO_PYTHON_MODEL_FLAGS "${CMAKE_CXX_FLAGS} -O3 -DNDEBUG (no build type: the module's default)")
  set(GAFRO_PYTHON_GLUE_FLAGS "${CMAKE_CXX_FLAGS} -Os -DNDEBUG")
else()
  foreach(target IN LISTS GAFRO_PYTHON_GLUE_TARGETS)
    target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-Os>)
  endforeach()
  set(GAFRO_PYTHON_MODEL_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GAFRO_PYTHON_BUILD_TYPE}} (build type ${CMAKE_BUILD_TYPE})")
  if(GAFRO_PYTHON_BUILD_TYPE STREQUAL "DEBUG")
    set(GAFRO_PYTHON_GLUE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_DEBUG}")
  else()
    set(GAFRO_PYTHON_GLUE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GAFRO_PYTHON_BUILD_TYPE}} -Os")
  endif()
endif()
string(STRIP "${GAFRO_PYTHON_MODEL_FLAGS}" GAFRO_PYTHON_MODEL_FLAGS)
string(STRIP "${GAFRO_PYTHON_GLUE_FLAGS}" GAFRO_PYTHON_GLUE_FLAGS)
set(GAFRO_PYTHON_FLAG_TEXT "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}; computations: ${GAFRO_PYTHON_MODEL_FLAGS}; bindings: ${GAFRO_PYTHON_GLUE_FLAGS}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/generated/gafro_python_flags.hpp"
  "// Written at configure time: the flags the module was built with.\n#define GAFRO_PYTHON_FLAGS \"${GAFRO_PYTHON_FLAG_TEXT}\"\n")
if(GAFRO_PYTHON_BENCHMARK)
  target_include_directories(_gafro_benchmark_bindings PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" GAFRO_PYTHON_BUILD_TYPE_UPPER)
if(NOT GAFRO_PYTHON_BUILD_TYPE_UPPER MATCHES "DEBUG|RELWITHDEBINFO")
  pybind11_strip(_gafro)
  if(GAFRO_PYTHON_BENCHMARK)
    pybind11_strip(_gafro_benchmark)
  endif()
endif()

# Where the package directory is built and installed.
if(GAFRO_CATKIN)
  set(GAFRO_PYTHON_PATH "${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION}")
  set(GAFRO_PYTHON_INSTALL_DIR "${CATKIN_GLOBAL_PYTHON_DESTINATION}")
else()
  set(GAFRO_PYTHON_PATH "${CMAKE_CURRENT_BINARY_DIR}")
  set(GAFRO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python package gafro, relative to the prefix")
endif()
set(GAFRO_PYTHON_PACKAGE_DIR "${GAFRO_PYTHON_PATH}/gafro")
set_target_properties(_gafro PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${GAFRO_PYTHON_PACKAGE_DIR}")
if(GAFRO_PYTHON_BENCHMARK)
  set_target_properties(_gafro_benchmark PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${GAFRO_PYTHON_PACKAGE_DIR}")
endif()
configure_file(gafro/__init__.py "${GAFRO_PYTHON_PACKAGE_DIR}/__init__.py" COPYONLY)

# Installed, the package finds the installed robot files relative to itself.
file(RELATIVE_PATH GAFRO_PYTHON_ROBOT_DIRECTORY "/prefix/${GAFRO_PYTHON_INSTALL_DIR}/gafro" "/prefix/${CMAKE_INSTALL_DATADIR}/gafro/robots")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/installation/_installation.py"
  "# Written at configure time for the installed package: the robot files relative to this directory.\n"
  "robot_directory = \"${GAFRO_PYTHON_ROBOT_DIRECTORY}\"\n")
# OPTIONAL: an installation of the headers alone (cmake --install before any build) does not need the module built.
# The benchmark's module _gafro_benchmark stays in the build tree.
install(TARGETS _gafro LIBRARY DESTINATION "${GAFRO_PYTHON_INSTALL_DIR}/gafro" OPTIONAL)
install(FILES gafro/__init__.py "${CMAKE_CURRENT_BINARY_DIR}/installation/_installation.py" DESTINATION "${GAFRO_PYTHON_INSTALL_DIR}/gafro")

# The pytest suite, a CTest test in both builds; it runs the module just built (and fails when it cannot import it).
if(GAFRO_BUILD_TESTS AND (NOT GAFRO_CATKIN OR CATKIN_ENABLE_TESTING))
  if(GAFRO_PYTHON_BENCHMARK)
    set(GAFRO_PYTHON_BENCHMARK_BUILT 1)
  else()
    set(GAFRO_PYTHON_BENCHMARK_BUILT 0)
  endif()
  set(GAFRO_PYTHON_TEST_ENVIRONMENT
    "PYTHONPATH=${GAFRO_PYTHON_PATH}" "PYTHONDONTWRITEBYTECODE=1" "GAFRO_PYTHON_MODULE_DIRECTORY=${GAFRO_PYTHON_PACKAGE_DIR}"
    "GAFRO_PYTHON_BENCHMARK_BUILT=${GAFRO_PYTHON_BENCHMARK_BUILT}")
  # A module built with AddressSanitizer (scripts/run_sanitizers.sh) loads into the uninstrumented interpreter only
  # with the sanitizer's runtime preloaded, and libstdc++ with it (the runtime finds the C++ exceptions' entry points
  # there); the interpreter's own allocations at exit are no leaks of the module.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so OUTPUT_VARIABLE GAFRO_PYTHON_ASAN_RUNTIME
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so OUTPUT_VARIABLE GAFRO_PYTHON_CXX_RUNTIME
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND GAFRO_PYTHON_TEST_ENVIRONMENT "LD_PRELOAD=${GAFRO_PYTHON_ASAN_RUNTIME}:${GAFRO_PYTHON_CXX_RUNTIME}"
      "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1")
  endif()
  add_test(NAME gafro_python_tests
    COMMAND "${PYTHON_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(gafro_python_tests PROPERTIES ENVIRONMENT "${GAFRO_PYTHON_TEST_ENVIRONMENT}")
endif()
