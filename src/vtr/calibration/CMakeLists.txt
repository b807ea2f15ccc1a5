# Stereo calibration from board images and the check of a rig on a recording.
vtr_add_module(calibration
  DEPS vtr::camera vtr::io vtr::vision opencv_core opencv_imgproc opencv_imgcodecs
       opencv_calib3d opencv_features2d opencv_aruco
  TEST_DEPS vtr::odometry vtr_sim)
