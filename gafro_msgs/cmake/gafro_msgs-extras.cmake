# ROS message headers as Debian ships them (std_msgs/Header.h, ros/serialization.h, ...) name
# `ContainerAllocator::template rebind<T>::other`, which libstdc++ no longer offers in C++20. Packages
# that use gafro_msgs are C++20 (gafro requires it), so this file, run by every find_package of
# gafro_msgs, writes a copy of each affected header with the equivalent
# `std::allocator_traits<ContainerAllocator>::template rebind_alloc<T>` (the same types, hence the same
# ABI) into the build tree and puts that folder before /usr/include. Set GAFRO_NO_ROS_CXX20_COMPAT to
# compile against the original headers (C++17 users).
if(GAFRO_NO_ROS_CXX20_COMPAT)
  return()
endif()

if(NOT GAFRO_ROS_CXX20_COMPAT_DIR)
  set(GAFRO_ROS_CXX20_COMPAT_DIR "${CMAKE_BINARY_DIR}/ros_cxx20_compat/include")
endif()

if(NOT EXISTS "${GAFRO_ROS_CXX20_COMPAT_DIR}/.complete")
  execute_process(
    COMMAND grep -rl --include=*.h "ContainerAllocator::template rebind<" /usr/include
    OUTPUT_VARIABLE _gafro_msgs_headers
    OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" _gafro_msgs_headers "${_gafro_msgs_headers}")
  foreach(_header IN LISTS _gafro_msgs_headers)
    file(RELATIVE_PATH _relative "/usr/include" "${_header}")
    get_filename_component(_folder "${_relative}" DIRECTORY)
    file(READ "${_header}" _text)
    string(REPLACE "typename ContainerAllocator::template rebind<"
                   "typename std::allocator_traits<ContainerAllocator>::template rebind_alloc<" _text "${_text}")
    # In these headers `::other` ends a rebind and nothing else.
    string(REPLACE ">::other" ">" _text "${_text}")
    # A quoted include resolved next to the original file must still resolve from the copy.
    string(REGEX REPLACE "#include \"([^\"/]+)\"" "#include <${_folder}/\\1>" _text "${_text}")
    file(WRITE "${GAFRO_ROS_CXX20_COMPAT_DIR}/${_relative}" "${_text}")
  endforeach()
  file(WRITE "${GAFRO_ROS_CXX20_COMPAT_DIR}/.complete" "")
endif()

include_directories(BEFORE SYSTEM "${GAFRO_ROS_CXX20_COMPAT_DIR}")
