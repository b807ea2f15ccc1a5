find_package(nlohmann_json 3 REQUIRED)
vtr_add_module(map DEPS vtr::core vtr::geometry vtr::vision vtr::odometry SQLite::SQLite3
               Eigen3::Eigen nlohmann_json::nlohmann_json
               TEST_DEPS vtr_map_testing)

# Test helpers (testing/): synthetic routes and submaps for the tests and benchmarks of map,
# navigation and others. Not part of the installed library.
add_library(vtr_map_testing STATIC testing/synthetic_route.cpp testing/store_damage.cpp
                                    testing/route_graphs.cpp)
target_link_libraries(vtr_map_testing PUBLIC vtr::map vtr::camera PRIVATE SQLite::SQLite3
                      vtr_compile_options)

# The ThreadSanitizer step (scripts/tsan.sh) needs only the store's thread test: built alone
# it spares CI the rest of the map tests under TSan. The suite runs it in vtr_map_tests.
if(VTR_TSAN AND VTR_BUILD_TESTS)
  add_executable(vtr_map_thread_tests map_store_thread_test.cpp)
  target_link_libraries(vtr_map_thread_tests PRIVATE vtr_map vtr_map_testing GTest::gtest_main
                        vtr_compile_options)
endif()
