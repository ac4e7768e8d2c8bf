# A random drive (drawn from --seed) over mixed terrain: concrete with grass, gravel and sand.
name: random_mixed
description: random wheel speeds over concrete, grass, gravel and sand
duration: 40.0              # [s]
random_drive:
  standstill: 2.0           # at rest first: the IMU aligns [s]
  segment: 4.0              # each command is held this long [s]
  ramp: 0.8                 # transition between commands [s]
  min_rpm: 30               # per side [rpm]
  max_rpm: 90
  max_difference_rpm: 45    # |left - right| [rpm]
terrain:
  default: concrete
  regions:                  # quadrants around the start, with concrete lanes between [m]
    - {material: grass, polygon: [[0.3, 0.3], [7.0, 0.3], [7.0, 7.0], [0.3, 7.0], [0.3, 0.3]]}
    - {material: gravel, polygon: [[-7.0, 0.3], [-0.3, 0.3], [-0.3, 7.0], [-7.0, 7.0], [-7.0, 0.3]]}
    - {material: sand, polygon: [[-7.0, -7.0], [-0.3, -7.0], [-0.3, -0.3], [-7.0, -0.3], [-7.0, -7.0]]}
    - {material: sand, polygon: [[0.3, -7.0], [7.0, -7.0], [7.0, -0.3], [0.3, -0.3], [0.3, -7.0]]}
world:                      # what the LiDAR sees: the ground plane and boxes [m]
  ground: true
  boxes:
    - {min: [-10.2, -10.2, 0.0], max: [10.2, -10.0, 2.0]}   # yard walls
    - {min: [-10.2, 10.0, 0.0], max: [10.2, 10.2, 2.0]}
    - {min: [-10.2, -10.0, 0.0], max: [-10.0, 10.0, 2.0]}
    - {min: [10.0, -10.0, 0.0], max: [10.2, 10.0, 2.0]}
    - {min: [3.0, 2.0, 0.0], max: [4.0, 3.0, 1.0]}          # obstacles
    - {min: [-4.0, -5.0, 0.0], max: [-3.0, -3.5, 1.5]}
    - {min: [5.0, -6.0, 0.0], max: [5.5, -2.0, 0.6]}
sensors:
  imu: {rate: 125}            # [Hz]; noise defaults: a low-cost MEMS IMU (docs/simulator.md)
  wheels: {rate: 50}          # encoder readings [Hz]
  lidar: {rate: 1, beams: 16, horizontal_resolution_deg: 2.0, max_range: 30.0, range_noise: 0.01}
  lidar2d: {enabled: true, rate: 5, beams: 360, max_range: 20.0}   # planar scanner 0.30 m up, for MRPT's icp-slam [Hz], [m]
  ground_truth: {rate: 30, resolution: 0.0149}   # [Hz], [m] (the paper's vision system)
