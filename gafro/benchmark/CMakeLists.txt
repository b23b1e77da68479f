# Google Benchmark of gafro beside its peers (Eigen, Orocos KDL, MuJoCo) in the same process. Every benchmark is
# built twice: first as a user's catkin Release package builds it (-O3 -DNDEBUG, no architecture flag: the
# baseline x86-64 instruction set, the same as Debian's prebuilt peers), then with -march=native as a bonus row.
# Each program prints the flags its gafro side had. The library itself imposes no flags on its users.
set(GAFRO_BENCHMARK_DEFAULT_FLAGS -O3 -DNDEBUG)
set(GAFRO_BENCHMARK_NATIVE_FLAGS -O3 -DNDEBUG -march=native)

# gafro_add_benchmark(<name> SOURCES <files> [OBJECTS <object libraries>] [LIBRARIES <libraries>])
# defines <name> (default flags) and <name>_native.
function(gafro_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;OBJECTS;LIBRARIES" ${ARGN})
  set(objects)
  foreach(object IN LISTS ARG_OBJECTS)
    list(APPEND objects $<TARGET_OBJECTS:${object}>)
  endforeach()
  foreach(variant default native)
    if(variant STREQUAL "default")
      set(target ${name})
      set(flags ${GAFRO_BENCHMARK_DEFAULT_FLAGS})
    else()
      set(target ${name}_native)
      set(flags ${GAFRO_BENCHMARK_NATIVE_FLAGS})
    endif()
    add_executable(${target} ${ARG_SOURCES} ${objects})
    target_link_libraries(${target} PRIVATE gafro::io ${ARG_LIBRARIES})
    target_compile_options(${target} PRIVATE ${flags})
    list(JOIN flags " " flag_text)
    target_compile_definitions(${target} PRIVATE GAFRO_BENCHMARK_FLAGS="${flag_text}")
    if(variant STREQUAL "native")
      # The robot classes instantiated in the program, at its -march=native (the default row calls gafro::io's, compiled
      # with the workspace's flags, as a user's program does).
      target_compile_definitions(${target} PRIVATE GAFRO_NO_COMPILED_ROBOTS)
    endif()
  endforeach()
endfunction()

gafro_add_benchmark(gafro_benchmark_algebra SOURCES algebra_benchmark.cpp LIBRARIES benchmark::benchmark)
# The hand-written small solvers (the inverse kinematics' Cholesky, the multivector inverse's elimination) beside
# Eigen's on the same systems.
if(GAFRO_HAS_YAML)
  gafro_add_benchmark(gafro_benchmark_linear_solve SOURCES linear_solve_benchmark.cpp LIBRARIES benchmark::benchmark)
  # The analytic derivatives of the dynamics and M^-1 beside RNEA and ABA, automatic differentiation and finite
  # differences (the Panda, fixed size and System).
  gafro_add_benchmark(gafro_benchmark_dynamics_derivatives SOURCES dynamics_derivatives_benchmark.cpp LIBRARIES benchmark::benchmark)
  # Box-FDDP on the Panda: one iteration per phase per node, reaching rates of every tool/target pair, model
  # predictive control ticks (not a Google Benchmark: phases, rates and distributions).
  gafro_add_benchmark(gafro_benchmark_optimal_control SOURCES optimal_control_benchmark.cpp)
endif()

# The robot benchmark beside Orocos KDL and MuJoCo. The peers' translation unit is built once with -O3 and no
# architecture flag (Debian's prebuilt KDL crashes in its destructors when Eigen's alignment differs); only plain
# arrays cross between the two sides.
find_package(orocos_kdl QUIET)
find_package(kdl_parser QUIET)
# Debian's mujoco::mujoco target names an include directory of qhull that its package does not bring: use the
# library and header directly.
find_library(GAFRO_MUJOCO_LIBRARY mujoco)
find_path(GAFRO_MUJOCO_INCLUDE mujoco/mujoco.h)
if(GAFRO_HAS_YAML AND orocos_kdl_FOUND AND kdl_parser_FOUND AND GAFRO_MUJOCO_LIBRARY AND GAFRO_MUJOCO_INCLUDE)
  add_library(gafro_benchmark_robot_peers OBJECT robot_benchmark_peers.cpp)
  target_include_directories(gafro_benchmark_robot_peers PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${GAFRO_MUJOCO_INCLUDE})
  target_link_libraries(gafro_benchmark_robot_peers PRIVATE benchmark::benchmark)
  target_compile_options(gafro_benchmark_robot_peers PRIVATE -O3)
  target_compile_features(gafro_benchmark_robot_peers PRIVATE cxx_std_20)
  gafro_add_benchmark(gafro_benchmark_robot SOURCES robot_benchmark.cpp OBJECTS gafro_benchmark_robot_peers
    LIBRARIES benchmark::benchmark ${GAFRO_MUJOCO_LIBRARY} ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
else()
  message(STATUS "gafro: KDL, kdl_parser or MuJoCo not found, the robot benchmark is not built")
endif()

# Inverse kinematics beside KDL's ChainIkSolverPos_LMA (not a Google Benchmark: it reports success rates and
# time distributions over many solves).
if(GAFRO_HAS_YAML AND orocos_kdl_FOUND AND kdl_parser_FOUND)
  add_library(gafro_benchmark_ik_peers OBJECT ik_benchmark_peers.cpp)
  target_include_directories(gafro_benchmark_ik_peers PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
  target_compile_options(gafro_benchmark_ik_peers PRIVATE -O3)
  target_compile_features(gafro_benchmark_ik_peers PRIVATE cxx_std_20)
  gafro_add_benchmark(gafro_benchmark_inverse_kinematics SOURCES ik_benchmark.cpp OBJECTS gafro_benchmark_ik_peers
    LIBRARIES ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
  # The run-time-size rows on the vendors' files of gafro/tests/robots/real.
  if(TARGET gafro::urdf)
    foreach(target gafro_benchmark_inverse_kinematics gafro_benchmark_inverse_kinematics_native)
      target_link_libraries(${target} PRIVATE gafro::urdf)
      target_compile_definitions(${target} PRIVATE GAFRO_BENCHMARK_HAS_URDF GAFRO_TEST_DIRECTORY="${CMAKE_CURRENT_SOURCE_DIR}/../tests")
    endforeach()
  endif()
endif()
