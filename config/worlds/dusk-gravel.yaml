# dusk-gravel: a start on gravel under a low evening sun from the west, then two
# switchback bends up a gentle slope and a straight back across soil. Test world
# for starts under changed light and re-laid gravel (issue 10).
# Frames: world x east, y north, z up; metres; angles in degrees.
vtr_world: 1
name: dusk-gravel
seed: 11

lighting: {sun_azimuth_deg: 255, sun_elevation_deg: 9, sun: 0.7, ambient: 0.3,
           exposure: 1.25, sky: 0.7}

terrain:
  base_height: 0.0
  roughness: 0.04
  default_material: grass
  hills:
    - {centre: [10, 14], height: 1.6, sigma: 6.0}
    - {centre: [30, -10], height: 3.0, sigma: 5.0}   # scenery
  materials:
    - {material: gravel, min: [-8, -6], max: [22, 8]}     # start yard and first bend
    - {material: soil, min: [-8, 8], max: [22, 22]}       # switchbacks
    - {material: gravel, min: [-8, 16], max: [6, 22]}     # second bend

gravel_regions:
  - {min: [-8, -6], max: [22, 8]}
  - {min: [-8, 16], max: [6, 22]}

objects:
  - {type: rock, centre: [4, -3.5], radius: 0.6}
  - {type: rock, centre: [9, 3.0], radius: 0.4, movable: true}
  - {type: box, centre: [14, -4.5], size: [2.0, 1.2, 1.4], yaw_deg: 15, material: wall}
  - {type: box, centre: [21, 3], size: [1.0, 1.0, 0.9], material: concrete, movable: true}
  - {type: rock, centre: [16, 10], radius: 0.7}
  - {type: box, centre: [8, 11.5], size: [3.0, 1.0, 1.2], yaw_deg: -5, material: wall}
  - {type: rock, centre: [-2, 14], radius: 0.5, movable: true}
  - {type: box, centre: [-6, 9], size: [1.5, 1.5, 2.0], material: concrete}
  - {type: rock, centre: [2, 24], radius: 0.8}
  - {type: box, centre: [14, 24.5], size: [4.0, 1.5, 2.2], yaw_deg: 10, material: wall}
  - {type: rock, centre: [24, 20], radius: 0.6, movable: true}

route:
  waypoints:
    - [-3, 0]
    - [0, 0]
    - [5, 0]
    - [10, 0.5]
    - [14, 2]
    - [16.5, 4.5]
    - [16, 7.5]
    - [13, 8.8]
    - [8, 9]
    - [3, 9.5]
    - [0, 11.5]
    - [0, 15]
    - [3, 17.5]
    - [8, 18]
    - [14, 18.5]
    - [20, 19]
