vtr_stereo_rig: 1
image: {width: 1242, height: 375}
intrinsics: {fx: 721.5377, fy: 721.5377, cx: 609.5593, cy: 172.854}
baseline: 0.5371657
frames: side-by-side
