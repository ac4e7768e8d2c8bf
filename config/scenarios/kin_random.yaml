# A 60 s random drive (drawn from --seed) over concrete, grass and gravel, the robot following
# the kinematic ICR model with per-material ICRs (Pentzer et al. 2014 estimate them per
# terrain): the ICR offset is 2-7 cm and the track ICRs 1.2-1.6 W/2 out, different on each side.
name: kin_random
description: random drive over three materials, kinematic ICR model
model: kinematic_icr
duration: 60.0              # [s]
random_drive:
  standstill: 3.0           # at rest first: the IMU aligns [s]
  segment: 4.0              # each command is held this long [s]
  ramp: 0.8                 # transition between commands [s]
  min_rpm: 30               # per side [rpm]
  max_rpm: 90
  max_difference_rpm: 45    # |left - right| [rpm]
kinematic_icr:
  response_time: 0.15       # [s]
  defaults: {icr_left: 1.3, icr_right: 1.3, icr_x: 0.04, turn_gain: 0.1, variation: 0.05,
             icr_x_variation: 0.01, variation_time: 5.0}
  materials:                # per material, over the defaults
    - {name: grass, icr_left: 1.55, icr_right: 1.45, icr_x: 0.07, turn_gain: 0.2}
    - {name: gravel, icr_left: 1.25, icr_right: 1.35, icr_x: 0.02, variation: 0.08}
terrain:
  default: concrete
  regions:                  # half-planes of the yard around the start, concrete lanes between [m]
    - {material: grass, polygon: [[0.3, 0.3], [9.0, 0.3], [9.0, 9.0], [0.3, 9.0], [0.3, 0.3]]}
    - {material: gravel, polygon: [[-9.0, -9.0], [-0.3, -9.0], [-0.3, -0.3], [-9.0, -0.3], [-9.0, -9.0]]}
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
