# tight-loop: soil and grass under a low evening sun, two hairpins of 2 and 3 m radius
# (the rover turns at up to 0.25 rad/s in them). A wall and a block by the start, then few
# objects off the ground: the turns are tracked on the ground's texture alone (issue 25 test
# world: low light in a tight turn).
vtr_world: 1
name: tight-loop
seed: 25

lighting: {sun_azimuth_deg: 250, sun_elevation_deg: 22, sun: 0.5, ambient: 0.4,
           exposure: 1.1, sky: 0.8}

terrain:
  base_height: 0.0
  roughness: 0.04
  default_material: grass
  hills:
    - {centre: [8, 16], height: 3.0, sigma: 6.0}   # scenery
  materials:
    - {material: soil, min: [6, -3], max: [16, 7]}
    - {material: soil, min: [-2, 5], max: [5, 12]}

objects:
  - {type: box, centre: [-2, 3.2], size: [4.0, 0.8, 2.0], material: wall}    # a wall by the start
  - {type: box, centre: [1.5, -3.5], size: [1.5, 1.5, 1.2], material: concrete}
  - {type: rock, centre: [6, -2.5], radius: 0.5}
  - {type: rock, centre: [16.5, 6], radius: 0.6}
  - {type: box, centre: [-3.5, 7], size: [1.2, 1.2, 1.0], material: concrete, movable: true}
  - {type: rock, centre: [12, 12.5], radius: 0.7}

route:
  waypoints:
    - [-3, 0]
    - [0, 0]
    - [4, 0]
    - [8, 0]
    - [12, 0]
    - [13, 0.27]
    - [13.73, 1]
    - [14, 2]
    - [13.73, 3]
    - [13, 3.73]
    - [12, 4]
    - [8, 4]
    - [4, 4]
    - [2, 4]
    - [0.5, 4.4]
    - [-0.6, 5.5]
    - [-1, 7]
    - [-0.6, 8.5]
    - [0.5, 9.6]
    - [2, 10]
    - [6, 10]
    - [10, 10]
    - [14, 10]
    - [18, 10]
