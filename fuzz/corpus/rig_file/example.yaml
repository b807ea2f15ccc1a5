# Example stereo-rig file (format: docs/data-formats.md). Intrinsics are those of
# the RECTIFIED images; the right camera sits `baseline` metres along the left
# camera's +x axis. A rig file written by `vtr calibrate` also has a `raw`
# section (the cameras as calibrated, for raw recordings): see
# config/rig-sim-raw.yaml and docs/cameras.md.
vtr_stereo_rig: 1
image: {width: 640, height: 480}
intrinsics: {fx: 400.0, fy: 400.0, cx: 320.0, cy: 240.0}
baseline: 0.24          # metres
# Optional: pose of the left camera in the vehicle frame (x forward, y left,
# z up), row-major 4x4. Here the camera looks forward (camera z = vehicle x,
# camera x = vehicle -y, camera y = vehicle -z), 0.3 m ahead of and 1.0 m
# above the vehicle origin.
T_v_c: [ 0,  0, 1, 0.3,
        -1,  0, 0, 0.0,
         0, -1, 0, 1.0,
         0,  0, 0, 1.0]
