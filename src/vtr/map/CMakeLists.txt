vtr_add_module(map DEPS vtr::core vtr::geometry vtr::vision vtr::odometry vtr::plot SQLite::SQLite3
               Eigen3::Eigen PkgConfig::CAIRO)
