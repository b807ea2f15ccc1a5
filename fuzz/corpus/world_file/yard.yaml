# yard: a start on concrete in a yard between tall sheds and a wall, the sun
# at 30 deg from the south-west, then out through a gravel lane and a bend
# around a shed onto grass (issue 10 test world).
vtr_world: 1
name: yard
seed: 15

lighting: {sun_azimuth_deg: 215, sun_elevation_deg: 30, sun: 0.6, ambient: 0.4,
           exposure: 1.15, sky: 0.85}

terrain:
  base_height: 0.0
  roughness: 0.02
  default_material: grass
  materials:
    - {material: concrete, min: [-8, -7], max: [10, 7]}
    - {material: gravel, min: [10, -3], max: [26, 3]}
    - {material: gravel, min: [20, 3], max: [26, 18]}

gravel_regions:
  - {min: [10, -3], max: [26, 3]}
  - {min: [20, 3], max: [26, 18]}

objects:
  - {type: box, centre: [2, 6], size: [10, 2.5, 4.0], material: wall}        # shed, north
  - {type: box, centre: [3, -6], size: [8, 2.5, 3.0], material: concrete}    # shed, south
  - {type: box, centre: [-7.5, 0], size: [1.0, 12, 2.5], material: wall}     # yard wall
  - {type: box, centre: [5, 2.5], size: [1.2, 1.0, 1.0], material: wall, movable: true}
  - {type: box, centre: [8, -3], size: [1.0, 1.0, 1.2], material: concrete, movable: true}
  - {type: box, centre: [16, 6.5], size: [6, 4, 3.0], material: wall}        # shed in the bend
  - {type: rock, centre: [14, -4.5], radius: 0.6, movable: true}
  - {type: box, centre: [29, 8], size: [2, 6, 2.2], material: concrete}
  - {type: rock, centre: [18, 14], radius: 0.7}

route:
  waypoints:
    - [-3, 0]
    - [0, 0]
    - [6, 0]
    - [12, 0]
    - [18, 0]
    - [21.5, 1.5]
    - [23, 5]
    - [23, 10]
    - [22, 15]
    - [20, 20]
