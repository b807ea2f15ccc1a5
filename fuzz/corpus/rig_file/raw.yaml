# A raw (distorted, unrectified) stereo rig for the simulator, format in
# docs/data-formats.md. The rectified block is the simulator's camera (640x480,
# f 400 px, 0.24 m baseline, sim/stereo_camera.hpp); the raw block describes two
# wide-angle cameras with barrel distortion, each turned ~0.6 deg off the
# rectified orientation. `vtr sim record --raw-rig config/rig-sim-raw.yaml`
# renders the rectified views and writes them as these cameras would see them;
# every reader rectifies them back with this file.
vtr_stereo_rig: 1
image: {width: 640, height: 480}
intrinsics: {fx: 400, fy: 400, cx: 320, cy: 240}
baseline: 0.24
# The cameras as calibrated: the images on disk are raw, readers rectify them.
raw:
  image: {width: 640, height: 480}
  left:
    intrinsics: {fx: 385, fy: 386, cx: 323.5, cy: 236}
    distortion: [-0.29, 0.085, 8e-04, -5e-04, -0.01]
    C_rect_raw: [0.9999455005677059, -0.0030199372920581683, -0.009993791730468484, 0.00297993770872308, 0.9999875001302078, -0.004014916510938157, 0.01000579160546901, 0.003984916823436841, 0.9999420006041642]
  right:
    intrinsics: {fx: 382, fy: 382, cx: 317, cy: 243.5}
    distortion: [-0.28, 0.078, -4e-04, 3e-04, -0.008]
    C_rect_raw: [0.9999260009681615, 0.0019819479025762403, 0.012002685963215097, -0.002017947431578723, 0.9999935000850412, 0.002987921657615395, -0.011996686041714683, -0.00301192134361705, 0.9999235010008697]
  T_r_l: [0.9997454558706375, -0.005085441823154042, -0.021980940550267017, -0.23998224023235876, 0.004931621569625808, 0.9999630126820821, -0.007046444242880069, -0.00047566749661829763, 0.02201596181648802, 0.0069362489313267795, 0.9997335574422105, -0.002880644631171623, 0, 0, 0, 1]
