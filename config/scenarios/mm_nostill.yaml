# Model mismatch: no standstill. The robot is already rolling when the log starts (the
# wheels spin up from 0 at t = 0), so there is no static alignment: the gyro's turn-on bias
# is never measured at rest. The paper's figure-eight otherwise.
name: mm_nostill
description: figure-eight without a standstill at the start
duration: 29.0              # [s]
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 0.5, left_rpm: 80, right_rpm: 40}
  - {t: 8.5, left_rpm: 80, right_rpm: 40}
  - {t: 12.5, left_rpm: 40, right_rpm: 80}    # 10 rpm/s on each side
  - {t: 20.5, left_rpm: 40, right_rpm: 80}
  - {t: 24.5, left_rpm: 80, right_rpm: 40}
  - {t: 28.0, left_rpm: 80, right_rpm: 40}
  - {t: 28.5, left_rpm: 0, right_rpm: 0}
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
