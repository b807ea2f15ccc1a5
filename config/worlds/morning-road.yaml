# morning-road: a start on asphalt driving into a low morning sun (east, 14 deg),
# along a road between ditches with parked vans, then off the road onto gravel and
# back to soil (issue 10 test world).
vtr_world: 1
name: morning-road
seed: 13

lighting: {sun_azimuth_deg: 5, sun_elevation_deg: 14, sun: 0.65, ambient: 0.38,
           exposure: 1.2, sky: 0.95}

terrain:
  base_height: 0.0
  roughness: 0.03
  default_material: grass
  ditches:
    - {from: [-10, -3.2], to: [30, -3.2], depth: 0.25, width: 1.2}
    - {from: [-10, 3.2], to: [24, 3.2], depth: 0.25, width: 1.2}
  materials:
    - {material: asphalt, min: [-10, -2.4], max: [30, 2.4]}
    - {material: gravel, min: [26, 2.4], max: [40, 14]}
    - {material: soil, min: [34, 14], max: [46, 26]}

gravel_regions:
  - {min: [26, 2.4], max: [40, 14]}

objects:
  - {type: box, centre: [6, -1.2], size: [4.5, 1.9, 1.8], material: wall}        # van, parked
  - {type: box, centre: [15, 5.5], size: [4.5, 2.0, 1.7], material: concrete}    # van, verge
  - {type: box, centre: [22, -5.5], size: [6, 4, 3.5], material: wall}           # shed
  - {type: rock, centre: [30.7, 9.25], radius: 0.6, movable: true}  # 0.89 m clear of the route
  - {type: box, centre: [36, 5], size: [1.0, 1.0, 1.0], material: concrete, movable: true}
  - {type: rock, centre: [40.45, 17.75], radius: 0.8}  # 0.84 m clear
  - {type: box, centre: [44, 21], size: [3, 2, 2.5], yaw_deg: 30, material: wall}

route:
  waypoints:
    - [-3, 0.8]
    - [0, 0.8]
    - [6, 1.2]
    - [12, 1.0]
    - [18, 0.6]
    - [24, 1.2]
    - [28, 3.5]
    - [31, 7]
    - [34, 11]
    - [37, 15]
    - [40, 21]
