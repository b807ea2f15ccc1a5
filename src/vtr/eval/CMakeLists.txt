vtr_add_module(eval DEPS vtr::geometry vtr::plot Eigen3::Eigen)
