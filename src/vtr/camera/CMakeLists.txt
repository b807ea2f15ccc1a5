vtr_add_module(camera DEPS vtr::geometry opencv_core opencv_imgproc opencv_calib3d)
