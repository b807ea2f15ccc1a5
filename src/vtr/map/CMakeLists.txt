vtr_add_module(map DEPS vtr::core vtr::geometry vtr::vision vtr::odometry SQLite::SQLite3
               Eigen3::Eigen)
