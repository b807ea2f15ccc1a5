vtr_add_module(runtime DEPS vtr::navigation vtr::eval Threads::Threads)
