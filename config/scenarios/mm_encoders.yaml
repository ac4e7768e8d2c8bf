# Model mismatch: cheap encoders. 500 ticks per wheel revolution (robot.yaml's ticks are still
# the unit the firmware reports in), and 5 % of the readings lost, in bursts of 3 (150 ms),
# on a random drive over mixed ground.
name: mm_encoders
description: random drive over mixed ground with coarse encoders and lost readings
duration: 40.0              # [s]
random_drive:
  standstill: 2.0           # [s]
  segment: 4.0              # [s]
  ramp: 0.8                 # [s]
  min_rpm: 30
  max_rpm: 90
  max_difference_rpm: 45
mismatch:
  encoder_ticks_per_rev: 500     # the encoders' real resolution [ticks per wheel revolution]
  encoder_dropout: 0.05          # share of readings lost [-]
  encoder_dropout_burst: 3       # ... in bursts of this many readings
terrain:
  default: concrete
  regions:
    - {material: grass, polygon: [[0.3, 0.3], [7.0, 0.3], [7.0, 7.0], [0.3, 7.0], [0.3, 0.3]]}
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
  ground_truth: {rate: 30, resolution: 0.0149}   # [Hz], [m] (the paper's vision system)
