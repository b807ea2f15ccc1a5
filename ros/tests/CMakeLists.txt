# The ROS tests (label "ros"): the conversions without a master; the nodes on a private ROS
# graph (ros_graph.hpp: rosmaster on a free port, nodes stopped by pid); the closed loop
# over ROS (ros_closed_loop_test.sh, run alone: it drives in real time).
add_executable(vtr_ros_tests ${CMAKE_CURRENT_SOURCE_DIR}/../src/conversions_test.cpp)
target_link_libraries(vtr_ros_tests PRIVATE vtr_ros_edge GTest::gtest_main vtr_compile_options)
gtest_discover_tests(vtr_ros_tests PROPERTIES LABELS ros DISCOVERY_TIMEOUT 60)

add_executable(vtr_ros_node_tests ros_node_test.cpp ros_graph.cpp)
target_link_libraries(vtr_ros_node_tests PRIVATE vtr_ros_edge GTest::gtest vtr_compile_options)
target_link_libraries(vtr_ros_node_tests PRIVATE GTest::gtest_main)
target_compile_definitions(vtr_ros_node_tests PRIVATE VTR_ROS_PKG_DIR="${VTR_ROS_PKG_DIR}")
add_dependencies(vtr_ros_node_tests vtr_ros vtr_sim_ros)
# One process for the suite: the graph is set up once (gtest_discover_tests would start one
# per test).
add_test(NAME Ros.Nodes COMMAND vtr_ros_node_tests)
set_tests_properties(Ros.Nodes PROPERTIES LABELS ros TIMEOUT 300
                     ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true")

add_test(NAME Ros.ClosedLoop
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ros_closed_loop_test.sh
                 ${CMAKE_CURRENT_BINARY_DIR}/closed-loop)
set_tests_properties(Ros.ClosedLoop PROPERTIES LABELS ros TIMEOUT 900 RUN_SERIAL TRUE
                     ENVIRONMENT "VTR_BUILD=${PROJECT_BINARY_DIR}")
