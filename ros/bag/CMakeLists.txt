# rosbag input (vtr odometry|teach|repeat --bag FILE.bag): a stereo recording in a bag read
# as an io::StereoDataset through librosbag. Linked by the CLI when ROS is found.
file(GLOB bag_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER bag_sources EXCLUDE REGEX "_test\\.cpp$")
if(bag_sources)
  add_library(vtr_ros_bag STATIC ${bag_sources})
  target_include_directories(vtr_ros_bag PUBLIC ${PROJECT_SOURCE_DIR}/ros)
  target_link_libraries(vtr_ros_bag PUBLIC vtr::io vtr_ros_deps PRIVATE vtr_compile_options)
endif()
