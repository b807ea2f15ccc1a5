# Examples: small programs on the library's public API, built by default and run in the tests.
add_executable(example_teach_and_repeat teach_and_repeat.cpp)
target_link_libraries(example_teach_and_repeat PRIVATE vtr::runtime vtr::sim vtr_compile_options)
if(VTR_BUILD_TESTS)
  # In a folder of its own, emptied first, so no earlier run's map is in the way.
  add_test(NAME Example.TeachAndRepeat
           COMMAND sh -c "rm -rf example-maps && mkdir example-maps && exec $<TARGET_FILE:example_teach_and_repeat> example-maps"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Example.TeachAndRepeat PROPERTIES ENVIRONMENT "MESA_SHADER_CACHE_DISABLE=true"
                       PASS_REGULAR_EXPRESSION "repeat: repeat of route example complete")
endif()
