vtr_add_module(eval DEPS vtr::geometry Eigen3::Eigen)
