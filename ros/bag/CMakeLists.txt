# rosbag input (vtr odometry|teach|repeat --bag FILE.bag): a stereo recording in a bag read
# as an io::StereoDataset through librosbag. Linked by the CLI when ROS is found.
file(GLOB bag_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER bag_sources EXCLUDE REGEX "_test\\.cpp$")
if(bag_sources)
  add_library(vtr_ros_bag STATIC ${bag_sources})
  target_include_directories(vtr_ros_bag PUBLIC ${PROJECT_SOURCE_DIR}/ros)
  target_link_libraries(vtr_ros_bag PUBLIC vtr::io vtr_ros_deps PRIVATE vtr_compile_options)
endif()

# Tests (label "ros"): the reader on bags written with the rosbag API, and the CLI on them as
# processes (the vtr binary's path comes in as VTR_BINARY): a simulator recording taught from
# one bag and localized from another, and bags the reader must refuse.
if(VTR_BUILD_TESTS AND TARGET vtr_ros_bag)
  file(GLOB bag_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  file(GLOB bag_test_helpers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cpp)
  add_executable(vtr_ros_bag_tests ${bag_tests} ${bag_test_helpers})
  target_link_libraries(vtr_ros_bag_tests PRIVATE vtr_ros_bag GTest::gtest_main
                        vtr_compile_options)
  target_compile_definitions(vtr_ros_bag_tests PRIVATE VTR_BINARY="$<TARGET_FILE:vtr>")
  add_dependencies(vtr_ros_bag_tests vtr)
  gtest_discover_tests(vtr_ros_bag_tests
    PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true" LABELS ros TIMEOUT 900
    DISCOVERY_TIMEOUT 60)
endif()
