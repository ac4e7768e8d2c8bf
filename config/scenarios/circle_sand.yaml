# The paper's sliding experiment (§V, Fig. 6): a circle at 80/40 rpm on concrete that crosses
# a patch of sand on each lap; the robot slides there and S spikes.
name: circle_sand
description: 80/40 rpm circles on concrete crossing a sand patch every lap
duration: 32.0              # [s]
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 2.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 2.5, left_rpm: 80, right_rpm: 40}
  - {t: 31.5, left_rpm: 80, right_rpm: 40}
  - {t: 32.0, left_rpm: 0, right_rpm: 0}
terrain:
  default: concrete
  regions:                  # polygons [m], closed (last vertex = first)
    - material: sand
      polygon: [[0.25, -2.5], [0.85, -2.5], [0.85, 0.5], [0.25, 0.5], [0.25, -2.5]]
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
