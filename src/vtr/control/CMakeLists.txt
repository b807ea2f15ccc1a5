vtr_add_module(control DEPS vtr::geometry Eigen3::Eigen)
