vtr_add_module(drivers DEPS vtr::runtime vtr::sim vtr::io vtr::eval)
