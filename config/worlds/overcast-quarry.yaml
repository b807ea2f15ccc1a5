# overcast-quarry: a start on rock under an overcast sky (weak sun, strong sky
# light), up a ramp onto a rock shelf and down, through a gravel pit between
# boulders (issue 10 test world).
vtr_world: 1
name: overcast-quarry
seed: 14

lighting: {sun_azimuth_deg: 120, sun_elevation_deg: 40, sun: 0.18, ambient: 0.72,
           exposure: 1.1, sky: 1.0}

terrain:
  base_height: 0.0
  roughness: 0.06
  default_material: soil
  mesas:
    - {centre: [16, 0], length: 6, width: 6, height: 1.0,
       ramp_front: 2.5, ramp_back: 2.5, ramp_left: 0.5, ramp_right: 0.5}
  hills:
    - {centre: [28, -6], height: 3.5, sigma: 4.0}
    - {centre: [10, 10], height: 5.0, sigma: 5.0}   # quarry wall
  materials:
    - {material: rock, min: [-8, -6], max: [22, 6]}
    - {material: gravel, min: [22, -5], max: [42, 8]}

gravel_regions:
  - {min: [22, -5], max: [42, 8]}

objects:
  - {type: rock, centre: [3, -3], radius: 0.9}
  - {type: rock, centre: [7, 3.2], radius: 1.1}
  - {type: rock, centre: [24, 2.5], radius: 0.8, movable: true}
  - {type: rock, centre: [29, -0.8], radius: 0.7}
  - {type: rock, centre: [33, 3.8], radius: 1.2}  # 0.79 m clear of the route
  - {type: box, centre: [38, -3], size: [2.5, 2.5, 2.0], yaw_deg: 40, material: concrete}
  - {type: rock, centre: [41, 4], radius: 0.6, movable: true}

route:
  waypoints:
    - [-3, 0]
    - [0, 0]
    - [6, 0]
    - [12, 0]
    - [16, 0]
    - [20, 0]
    - [25, 0.5]
    - [30, 2]
    - [35, 1]
    - [40, 0.5]
    - [44, 1]
