vtr_add_module(config DEPS vtr::runtime yaml-cpp)
