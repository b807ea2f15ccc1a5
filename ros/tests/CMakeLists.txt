# The ROS tests: unit tests of the conversions (no master), and the closed loop over a
# private rosmaster (ros_closed_loop_test.sh).
add_executable(vtr_ros_tests ${CMAKE_CURRENT_SOURCE_DIR}/../src/conversions_test.cpp)
target_link_libraries(vtr_ros_tests PRIVATE vtr_ros_edge GTest::gtest_main vtr_compile_options)
gtest_discover_tests(vtr_ros_tests PROPERTIES LABELS ros DISCOVERY_TIMEOUT 60)
