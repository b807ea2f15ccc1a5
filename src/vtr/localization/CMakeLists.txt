vtr_add_module(localization DEPS vtr::map vtr::odometry vtr::vision vtr::camera vtr::geometry
               opencv_core
               TEST_DEPS vtr::io)
