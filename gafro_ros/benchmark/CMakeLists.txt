# Benchmarks of gafro_ros, at the flags the workspace builds with (catkin Release: -O3 -DNDEBUG, no -march).
find_package(benchmark REQUIRED)
add_executable(gafro_ros_benchmark_conversions conversions_benchmark.cpp)
target_link_libraries(gafro_ros_benchmark_conversions gafro_ros_conversions benchmark::benchmark)
target_compile_definitions(gafro_ros_benchmark_conversions PRIVATE GAFRO_ROBOT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/../../gafro/robots/panda.urdf")

# The service round trip against a running inverse_kinematics_node (scripts/run_benchmarks.sh starts one).
add_executable(gafro_ros_benchmark_service service_benchmark.cpp)
target_link_libraries(gafro_ros_benchmark_service gafro_ros_inverse_kinematics)
