vtr_add_module(runtime DEPS vtr::navigation Threads::Threads)
