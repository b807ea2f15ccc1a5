# Pass scripts for the CLI, the tests and the benchmarks: a teach or a repeat from start to end.
vtr_add_module(passes DEPS vtr::sources vtr::observers TEST_DEPS vtr_map_testing)
