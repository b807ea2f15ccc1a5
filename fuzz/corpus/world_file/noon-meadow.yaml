# noon-meadow: an open meadow under a high midday sun, a start on grass far from
# any object, a long curve over soft hills and a patch of gravel. Few landmarks
# off the ground: localization lives on the ground texture (issue 10 test world).
vtr_world: 1
name: noon-meadow
seed: 12

lighting: {sun_azimuth_deg: 170, sun_elevation_deg: 68, sun: 0.6, ambient: 0.42,
           exposure: 1.1, sky: 0.9}

terrain:
  base_height: 0.0
  roughness: 0.05
  default_material: grass
  hills:
    - {centre: [14, 4], height: 1.2, sigma: 4.0}
    - {centre: [30, -2], height: 1.5, sigma: 5.0}
    - {centre: [20, 18], height: 4.0, sigma: 7.0}   # scenery
  materials:
    - {material: soil, min: [18, -8], max: [28, 6]}
    - {material: gravel, min: [28, -8], max: [40, 6]}

gravel_regions:
  - {min: [28, -8], max: [40, 6]}

objects:
  - {type: rock, centre: [8, -5], radius: 0.5}
  - {type: rock, centre: [22, 5], radius: 0.7, movable: true}
  - {type: box, centre: [33, -6], size: [1.2, 1.2, 1.0], material: concrete, movable: true}
  - {type: rock, centre: [38, 4], radius: 0.6}

route:
  waypoints:
    - [-3, 0]
    - [0, 0]
    - [6, 0.5]
    - [12, 2]
    - [18, 2.5]
    - [24, 1]
    - [30, -1.5]
    - [36, -2]
    - [42, -1]
