vtr_add_module(geometry DEPS Eigen3::Eigen)
