vtr_add_module(odometry DEPS vtr::core vtr::vision vtr::geometry opencv_core opencv_features2d opencv_calib3d
               TEST_DEPS vtr::io vtr::eval)
