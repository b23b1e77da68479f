# Google Benchmark of the algebra beside Eigen. Only this target uses -O3 -march=native; the library
# imposes no flags on its users.
add_executable(gafro_benchmark_algebra algebra_benchmark.cpp)
target_link_libraries(gafro_benchmark_algebra PRIVATE gafro::gafro benchmark::benchmark)
target_compile_options(gafro_benchmark_algebra PRIVATE -O3 -march=native -ffp-contract=fast)

# The robot benchmark beside Orocos KDL and MuJoCo. The peers' translation unit is built without
# -march=native (Debian's prebuilt KDL crashes in its destructors otherwise); only plain arrays cross.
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

  add_executable(gafro_benchmark_robot robot_benchmark.cpp $<TARGET_OBJECTS:gafro_benchmark_robot_peers>)
  target_link_libraries(gafro_benchmark_robot PRIVATE gafro::gafro benchmark::benchmark ${GAFRO_MUJOCO_LIBRARY} ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
  target_compile_options(gafro_benchmark_robot PRIVATE -O3 -march=native -ffp-contract=fast)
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
  add_executable(gafro_benchmark_inverse_kinematics ik_benchmark.cpp $<TARGET_OBJECTS:gafro_benchmark_ik_peers>)
  target_link_libraries(gafro_benchmark_inverse_kinematics PRIVATE gafro::gafro ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES})
  target_compile_options(gafro_benchmark_inverse_kinematics PRIVATE -O3 -march=native -ffp-contract=fast)
endif()
