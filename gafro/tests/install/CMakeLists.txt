# A project that uses an installed gafro through find_package only (scripts/run_tests.sh configures it against
# an installation that was moved after installing): the target gafro::io must bring the include path, its library, yaml-cpp and the
# robot directory, wherever the installation is now.
cmake_minimum_required(VERSION 3.16)
project(gafro_install_consumer LANGUAGES CXX)
find_package(gafro REQUIRED)
add_executable(robot_directory_consumer robot_directory_consumer.cpp)
target_link_libraries(robot_directory_consumer PRIVATE gafro::io)
