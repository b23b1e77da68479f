# The fuzz targets (libFuzzer, clang) and their replay programs (any compiler). Built by scripts/run_fuzzers.sh;
# the test command replays the corpora and regression inputs through the test suites instead (see README.md).
#   cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DGAFRO_WORKSPACE_DEVEL=<ws>/devel
cmake_minimum_required(VERSION 3.16)
project(gafro_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
option(GAFRO_FUZZ_LIBFUZZER "libFuzzer targets with ASan and UBSan (clang); OFF: replay programs" ON)
set(GAFRO_WORKSPACE_DEVEL "" CACHE PATH "a built catkin workspace's devel directory (the gafro_msgs headers)")

set(GAFRO_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(GAFRO_BUILD_PYTHON OFF CACHE BOOL "" FORCE)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../gafro gafro)

if(GAFRO_FUZZ_LIBFUZZER)
  set(flags -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
else()
  set(flags -g -O1)
endif()

# The readers under test are compiled in gafro::io: instrumented like the harnesses (coverage, sanitizers).
if(GAFRO_FUZZ_LIBFUZZER)
  target_compile_options(gafro_io PRIVATE -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
else()
  target_compile_options(gafro_io PRIVATE ${flags})
endif()

function(gafro_fuzz_target name)
  if(GAFRO_FUZZ_LIBFUZZER)
    add_executable(fuzz_${name} harnesses/${name}.cpp ${ARGN})
  else()
    add_executable(fuzz_${name} harnesses/${name}.cpp harnesses/replay_main.cpp ${ARGN})
  endif()
  target_compile_options(fuzz_${name} PRIVATE ${flags})
  target_link_options(fuzz_${name} PRIVATE ${flags})
  target_include_directories(fuzz_${name} PRIVATE harnesses)
endfunction()

gafro_fuzz_target(yaml_loader)
target_link_libraries(fuzz_yaml_loader PRIVATE gafro::io)
gafro_fuzz_target(urdf_loader)
target_link_libraries(fuzz_urdf_loader PRIVATE gafro::urdf)

# The ROS ones: gafro_ros's conversions and list reader, the rviz displays' reading (no OGRE), compiled here with
# the same flags; Debian's ROS headers and libraries, gafro_msgs' generated headers from the workspace.
if(GAFRO_WORKSPACE_DEVEL)
  find_package(roscpp REQUIRED)
  find_package(roscpp_serialization REQUIRED)
  find_package(tf2 REQUIRED)
  set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
  include(${root}/gafro_msgs/cmake/gafro_msgs-extras.cmake OPTIONAL)
  set(ros_includes ${GAFRO_WORKSPACE_DEVEL}/include ${root}/gafro_ros/include ${roscpp_INCLUDE_DIRS} ${roscpp_serialization_INCLUDE_DIRS})
  set(ros_libraries gafro::urdf ${roscpp_LIBRARIES} ${roscpp_serialization_LIBRARIES} ${tf2_LIBRARIES})

  gafro_fuzz_target(ros_messages ${root}/gafro_ros/src/conversions.cpp ${root}/gafro_ros/src/joint_state.cpp)
  gafro_fuzz_target(primitive_list ${root}/gafro_ros/src/primitive_publisher.cpp ${root}/gafro_ros/src/conversions.cpp
    ${root}/gafro_ros/src/primitives.cpp)
  # The publisher parses its list with yaml-cpp.
  find_package(yaml-cpp REQUIRED)
  target_link_libraries(fuzz_primitive_list PRIVATE yaml-cpp)
  gafro_fuzz_target(rviz_messages ${root}/gafro_rviz_plugins/src/primitive_shape.cpp ${root}/gafro_rviz_plugins/src/geometry.cpp
    ${root}/gafro_ros/src/conversions.cpp ${root}/gafro_ros/src/primitives.cpp)
  foreach(t ros_messages primitive_list rviz_messages)
    target_include_directories(fuzz_${t} PRIVATE ${ros_includes} ${root}/gafro_rviz_plugins/src)
    target_link_libraries(fuzz_${t} PRIVATE ${ros_libraries})
  endforeach()
endif()
