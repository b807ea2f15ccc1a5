vtr_stereo_rig: 1
image: {width: 640, height: 480}
intrinsics: {fx: 400, fy: 400, cx: 320, cy: 240}
baseline: 0.24
T_v_c: [0, 0, 1, 0.5, -1, 0, 0, 0, 0, -1, 0, 1.2, 0, 0, 0, 1]
