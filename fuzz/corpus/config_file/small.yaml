vtr_config: 1
extractor:
  feature_type: orb
  orb: {max_features: 800, levels: 4}
  method: descriptor
odometry:
  ransac_iterations: 200
  subpixel_refinement: false
localization:
  ransac:
    threshold_px: 2.5
  gate_m: 0.5
tracker: {nominal_speed: 0.8}
repeat: {}
runtime:
  delivery: every_frame
