vtr_add_module(core DEPS yaml-cpp)
