# Model mismatch: the robot is not the one robot.yaml describes. Its tyres are 8 % larger
# (worn in, inflated) and its effective track 10 % narrower than robot.yaml says, on the
# figure-eight of the paper with a random drive after it. The estimator is not told.
name: mm_geometry
description: figure-eight and random turns with wheel radius +8 % and track width -10 % unknown to robot.yaml
duration: 45.0              # [s]
random_drive:
  standstill: 2.0           # at rest first: the IMU aligns [s]
  segment: 4.0              # [s]
  ramp: 0.8                 # [s]
  min_rpm: 30
  max_rpm: 85
  max_difference_rpm: 45
mismatch:
  wheel_radius_scale: 1.08  # the simulated robot's wheel radius / robot.yaml's [-]
  track_width_scale: 0.90   # ... and its track width [-]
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
