# Pass scripts for the CLI, the tests and the benchmarks: a teach or a repeat from start to end.
vtr_add_module(passes DEPS vtr::sources vtr::observers TEST_DEPS vtr_map_testing vtr_passes_testing)

# Test helpers (testing/): one simulator teach shared by the closed-loop tests of a route.
# Not part of the installed library.
add_library(vtr_passes_testing STATIC testing/shared_teach.cpp)
target_link_libraries(vtr_passes_testing PUBLIC vtr::passes PRIVATE vtr_compile_options)
