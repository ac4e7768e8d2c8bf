# Straight driving at equal wheel speeds on concrete: no turning, no lateral motion.
name: straight
description: 60/60 rpm straight line on concrete
duration: 17.0              # [s]
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 2.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 3.0, left_rpm: 60, right_rpm: 60}
  - {t: 16.0, left_rpm: 60, right_rpm: 60}
  - {t: 17.0, left_rpm: 0, right_rpm: 0}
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
  ground_truth: {rate: 30, resolution: 0.0149}   # [Hz], [m] (the paper's vision system)
