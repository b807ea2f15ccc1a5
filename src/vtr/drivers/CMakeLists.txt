vtr_add_module(drivers DEPS vtr::runtime vtr::sim vtr::io vtr::eval TEST_DEPS vtr_map_testing)
