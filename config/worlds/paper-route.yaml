# paper-route: modelled on the 3D test route of Furgale & Barfoot (ICRA 2010),
# design.md section 5. Start indoors on a raised platform, descend a slope,
# climb two hills (the second crossed on its flank for roll), up a ramp,
# through a narrow corridor to the outside, an obstacle course with a banked
# slope, across a road between two ditches, and park inside a second building.
# Frames: world x east, y north, z up; metres; angles in degrees.
vtr_world: 1
name: paper-route
seed: 3

lighting: {sun_azimuth_deg: 35, sun_elevation_deg: 55, sun: 0.55, ambient: 0.45,
           indoor: 0.62, exposure: 1.15, sky: 0.85}

terrain:
  base_height: 0.0
  roughness: 0.03
  default_material: grass
  mesas:
    # raised start platform, 1 m high; the descent slope ahead is 26.6 deg
    - {centre: [-1.5, 0], length: 5, width: 5, height: 1.0,
       ramp_front: 2.0, ramp_back: 0.3, ramp_left: 0.3, ramp_right: 0.3}
    # ramp up (24.6 deg) and down
    - {centre: [39, 0], length: 3, width: 4, height: 1.1,
       ramp_front: 2.4, ramp_back: 2.4, ramp_left: 0.4, ramp_right: 0.4}
    # banked slope in the obstacle course: the route runs along its 25.7 deg side
    - {centre: [93, 2.9], length: 6, width: 3, height: 1.3,
       ramp_front: 2.5, ramp_back: 2.5, ramp_left: 0.5, ramp_right: 2.7}
  hills:
    - {centre: [13, 0], height: 2.2, sigma: 2.8}     # crossed over the top (pitch)
    - {centre: [26, 3.0], height: 2.5, sigma: 3.0}   # crossed on its flank (roll)
    - {centre: [80, -12], height: 3.0, sigma: 6.0}   # scenery
  ditches:
    - {from: [99.5, -40], to: [99.5, 40], depth: 0.2, width: 1.2}
    - {from: [108, -40], to: [108, 40], depth: 0.2, width: 1.2}
  materials:
    - {material: soil, min: [-6, -12], max: [50, 12]}        # hall floor
    - {material: gravel, min: [8, -12], max: [33, 12]}       # hills
    - {material: concrete, min: [-6, -2.8], max: [1.2, 2.8]} # platform top
    - {material: rock, min: [34, -2.4], max: [44, 2.4]}      # ramp
    - {material: concrete, min: [50, -1.3], max: [64, 1.3]}  # corridor
    - {material: gravel, min: [64, -10], max: [98.5, 10]}    # obstacle course
    - {material: soil, min: [86, -1], max: [98.5, 6]}        # banked slope
    - {material: asphalt, min: [100.2, -60], max: [107.3, 60]}  # road
    - {material: concrete, min: [110, -7], max: [124, 7]}    # arrival building

gravel_regions:
  - {min: [8, -12], max: [33, 12]}
  - {min: [64, -10], max: [86, 10]}

zones:
  - name: hall
    indoor: true
    min: [-6, -12]
    max: [50, 12]
    roof: 7.0
    doors: [{side: x_max, at: 0, width: 2.2, height: 2.6}]
  - name: corridor
    indoor: true
    min: [50, -1.1]
    max: [64, 1.1]
    roof: 2.6
    doors: [{side: x_min, at: 0, width: 2.2, height: 2.6}, {side: x_max, at: 0, width: 2.2, height: 2.6}]
  - name: arrival
    indoor: true
    min: [110, -7]
    max: [124, 7]
    roof: 4.0
    doors: [{side: x_min, at: 0, width: 2.6, height: 2.8}]

objects:
  # hall clutter
  - {type: box, centre: [-4.5, 5], size: [1.2, 1.2, 1.0], material: wall, movable: true}
  - {type: box, centre: [4, 5], size: [2.0, 1.0, 1.6], yaw_deg: 20, material: concrete}
  - {type: box, centre: [7, -5], size: [1.0, 1.0, 0.8], material: wall, movable: true}
  - {type: rock, centre: [9, 2.5], radius: 0.5, movable: true}
  - {type: rock, centre: [18, -3], radius: 0.7}
  - {type: rock, centre: [20, 2.5], radius: 0.4, movable: true}
  - {type: box, centre: [31, -5], size: [3.0, 1.2, 2.0], yaw_deg: -15, material: wall}
  - {type: box, centre: [33, 4.5], size: [1.0, 1.0, 1.0], material: concrete, movable: true}
  - {type: rock, centre: [45, -3], radius: 0.6}
  - {type: box, centre: [47, 5], size: [2.0, 2.0, 2.5], material: wall}
  # obstacle course (the route weaves between these)
  - {type: box, centre: [72, -0.9], size: [0.8, 0.8, 0.9], yaw_deg: 10, material: concrete, movable: true}
  - {type: rock, centre: [76, 1.3], radius: 0.55, movable: true}
  - {type: box, centre: [80, -0.9], size: [1.0, 0.6, 0.7], yaw_deg: 35, material: wall, movable: true}
  - {type: rock, centre: [84, 1.4], radius: 0.5, movable: true}
  - {type: rock, centre: [70, 4], radius: 0.8}
  - {type: rock, centre: [78, -4.5], radius: 0.9}
  - {type: rock, centre: [86, -4], radius: 0.4, movable: true}
  - {type: box, centre: [74, 8], size: [6, 5, 4], material: wall}       # shed
  - {type: box, centre: [90, -9], size: [8, 6, 5], material: concrete}  # building
  # road: parked vans
  - {type: box, centre: [104, 14], size: [2.0, 4.5, 1.8], material: wall}
  - {type: box, centre: [103, -16], size: [2.0, 4.5, 1.6], material: concrete}
  # arrival building clutter
  - {type: box, centre: [122, 4], size: [1.5, 1.5, 1.2], material: wall}
  - {type: box, centre: [121, -4], size: [1.0, 2.0, 1.0], material: concrete, movable: true}

route:
  waypoints:
    - [-3.5, 0]
    - [0, 0]
    - [3, 0]
    - [7, 0]
    - [13, 0]
    - [19, -0.5]
    - [26, 0]
    - [32, -0.5]
    - [36, 0]
    - [39, 0]
    - [42, 0]
    - [46, 0]
    - [50, 0]
    - [57, 0]
    - [64, 0]
    - [68, 0]
    - [72, 1.6]
    - [76, -1.0]
    - [80, 1.6]
    - [84, -0.8]
    - [88, 0]
    - [93, 0]
    - [97, 0]
    - [103, 0]
    - [109, 0]
    - [113, 0]
    - [117, 0]
    - [119.5, 0]
