vtr_add_module(vision DEPS vtr::camera opencv_core opencv_imgproc opencv_features2d)
