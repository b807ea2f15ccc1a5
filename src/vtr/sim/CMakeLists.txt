# Closed-loop rover simulator: worlds, rover, headless EGL/OpenGL stereo renderer.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
vtr_add_module(sim
  DEPS vtr::core vtr::geometry vtr::camera opencv_core opencv_imgproc opencv_imgcodecs yaml-cpp
       OpenGL::OpenGL OpenGL::EGL
  TEST_DEPS opencv_features2d)
target_compile_definitions(vtr_sim PRIVATE
  VTR_WORLDS_DIR="${PROJECT_SOURCE_DIR}/config/worlds")
