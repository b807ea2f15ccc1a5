vtr_add_module(config DEPS vtr::core vtr::runtime yaml-cpp)
