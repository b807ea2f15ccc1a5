vtr_add_module(io DEPS vtr::core vtr::camera opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d
               yaml-cpp TEST_DEPS opencv_features2d)
