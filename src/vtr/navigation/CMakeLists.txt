vtr_add_module(navigation DEPS vtr::core vtr::control vtr::geometry vtr::localization vtr::map vtr::odometry
               vtr::vision
               TEST_DEPS vtr_map_testing)
