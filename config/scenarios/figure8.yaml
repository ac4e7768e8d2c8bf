# The paper's "8"-shape experiment (§V, Fig. 4): 80/40 rpm for about 8 s, then both sides
# change by 10 rpm/s until 40/80, hold, and back, on flat concrete.
name: figure8
description: figure-eight on concrete, the paper's Fig. 4 experiment
duration: 31.0              # [s]
commands:                   # wheel speeds [rpm], linear between keyframes
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 2.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 2.5, left_rpm: 80, right_rpm: 40}
  - {t: 10.5, left_rpm: 80, right_rpm: 40}
  - {t: 14.5, left_rpm: 40, right_rpm: 80}    # 10 rpm/s on each side
  - {t: 22.5, left_rpm: 40, right_rpm: 80}
  - {t: 26.5, left_rpm: 80, right_rpm: 40}
  - {t: 30.0, left_rpm: 80, right_rpm: 40}
  - {t: 30.5, left_rpm: 0, right_rpm: 0}
terrain:
  default: concrete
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
