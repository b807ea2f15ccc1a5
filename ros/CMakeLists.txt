# vtr's ROS 1 edges (docs/ros.md): the vtr_ros node on the session, the simulator as a ROS
# robot (vtr_sim_ros), rosbag input for the CLI (bag/), the demo client. Built when Debian's
# ROS 1 development packages are installed (scripts/setup.sh installs them); the library in
# src/vtr knows nothing of ROS.
# Debian's ROS CMake code runs Python steps (pluginlib's ament templates, genmsg): they need
# Debian's Python, not a python3 that happens to be first on PATH (pyenv, a venv).
set(VTR_ROS_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with Debian's ROS modules")
set(Python3_EXECUTABLE "${VTR_ROS_PYTHON}")
# roscpp, rosbag, image_transport, cv_bridge and message_filters come with package configs
# that plain CMake reads; actionlib's and tf2_ros's pull in catkin (which wants catkin_pkg
# and sets up a devel space), so those two are found as a header and a library instead.
set(VTR_ROS_PACKAGES roscpp rosbag image_transport cv_bridge message_filters)
set(VTR_ROS_MISSING "")
foreach(pkg IN LISTS VTR_ROS_PACKAGES)
  find_package(${pkg} QUIET)
  if(NOT ${pkg}_FOUND)
    list(APPEND VTR_ROS_MISSING ${pkg})
  endif()
endforeach()
find_library(VTR_ACTIONLIB_LIBRARY actionlib)
find_library(VTR_TF2_ROS_LIBRARY tf2_ros)
find_library(VTR_TF2_LIBRARY tf2)
find_path(VTR_ACTIONLIB_INCLUDE actionlib/server/simple_action_server.h)
find_path(VTR_TF2_ROS_INCLUDE tf2_ros/transform_broadcaster.h)
find_path(VTR_ACTIONLIB_MSGS_INCLUDE actionlib_msgs/GoalStatus.h)
foreach(v VTR_ACTIONLIB_LIBRARY VTR_TF2_ROS_LIBRARY VTR_TF2_LIBRARY VTR_ACTIONLIB_INCLUDE
          VTR_TF2_ROS_INCLUDE VTR_ACTIONLIB_MSGS_INCLUDE)
  if(NOT ${v})
    list(APPEND VTR_ROS_MISSING ${v})
  endif()
endforeach()
foreach(dir std_msgs actionlib_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs tf2_msgs)
  if(NOT EXISTS /usr/share/${dir}/msg)
    list(APPEND VTR_ROS_MISSING "${dir} message definitions")
  endif()
endforeach()
if(VTR_ROS_MISSING)
  message(STATUS "vtr: ROS 1 parts missing (${VTR_ROS_MISSING}): the ROS node, vtr_sim_ros "
                 "and --bag are not built (bash scripts/setup.sh installs them)")
  return()
endif()
message(STATUS "vtr: building the ROS 1 node, vtr_sim_ros and --bag input")

# Package configs give include dirs and libraries, not targets: one interface target for
# all of them, their headers marked SYSTEM (their warnings are not ours).
add_library(vtr_ros_deps INTERFACE)
foreach(pkg IN LISTS VTR_ROS_PACKAGES)
  target_include_directories(vtr_ros_deps SYSTEM INTERFACE ${${pkg}_INCLUDE_DIRS})
  target_link_libraries(vtr_ros_deps INTERFACE ${${pkg}_LIBRARIES})
endforeach()
target_include_directories(vtr_ros_deps SYSTEM INTERFACE ${VTR_ACTIONLIB_INCLUDE}
                           ${VTR_TF2_ROS_INCLUDE} ${VTR_ACTIONLIB_MSGS_INCLUDE})
target_link_libraries(vtr_ros_deps INTERFACE ${VTR_ACTIONLIB_LIBRARY} ${VTR_TF2_ROS_LIBRARY}
                      ${VTR_TF2_LIBRARY})

include(cmake/VtrRosMessages.cmake)
vtr_ros_cxx20_headers(TARGET vtr_ros_cxx20 PACKAGES std_msgs geometry_msgs sensor_msgs nav_msgs
                      actionlib_msgs rosgraph_msgs tf2_msgs)
target_link_libraries(vtr_ros_deps INTERFACE vtr_ros_cxx20)
vtr_ros_messages(TARGET vtr_msgs PACKAGE vtr_msgs
  MSG PassResult Status RouteInfo RouteList SimStatus
  SRV ListRoutes Command SimReset SimMode
  ACTION Teach Repeat
  DEPENDS std_msgs actionlib_msgs geometry_msgs)

# rosbag input for the CLI (vtr odometry|teach|repeat --bag): bag/CMakeLists.txt.
add_subdirectory(bag)

option(VTR_ROS_NODES "Build the ROS nodes (off: only --bag input)" ON)
if(NOT VTR_ROS_NODES)
  return()
endif()

# The nodes' shared parts: ros/src/*.cpp but the mains.
file(GLOB ros_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER ros_sources EXCLUDE REGEX "(_main|_test)\\.cpp$")
add_library(vtr_ros_edge STATIC ${ros_sources})
target_include_directories(vtr_ros_edge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vtr_ros_edge PUBLIC vtr_console vtr::session vtr::sources vtr::serialize
                      vtr::config vtr_msgs vtr_ros_deps PRIVATE vtr_compile_options)

# The binaries go to one folder with a package.xml, so roslaunch and rosrun find them as the
# package "vtr" (ROS_PACKAGE_PATH=build/current/ros; scripts/ros_demo.sh sets it).
set(VTR_ROS_PKG_DIR ${CMAKE_CURRENT_BINARY_DIR}/vtr)
configure_file(package.xml.in ${VTR_ROS_PKG_DIR}/package.xml @ONLY)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${VTR_ROS_PKG_DIR}/launch SYMBOLIC)
foreach(node vtr_ros vtr_sim_ros vtr_ros_demo)
  add_executable(${node} src/${node}_main.cpp)
  target_link_libraries(${node} PRIVATE vtr_ros_edge vtr_compile_options)
  set_target_properties(${node} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VTR_ROS_PKG_DIR})
endforeach()

if(VTR_BUILD_TESTS)
  add_subdirectory(tests)
endif()
