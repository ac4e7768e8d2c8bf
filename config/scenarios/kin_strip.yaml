# Circles at 80/40 rpm crossing a 2 m slippery strip (wet clay on a side slope) on every lap,
# kinematic ICR model: on the strip the tracks' ICRs move out and the robot drifts sideways
# (downhill, -y in the world) at 0.25 m/s while its wheels roll. It slides there: X.slides.json holds the crossings.
name: kin_strip
description: circles crossing a slippery strip with lateral drift, kinematic ICR model
model: kinematic_icr
duration: 40.0              # [s]
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 3.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 3.5, left_rpm: 80, right_rpm: 40}
  - {t: 39.5, left_rpm: 80, right_rpm: 40}
  - {t: 40.0, left_rpm: 0, right_rpm: 0}
kinematic_icr:
  response_time: 0.15       # [s]
  defaults: {icr_left: 1.3, icr_right: 1.3, icr_x: 0.04, turn_gain: 0.1, variation: 0.05,
             icr_x_variation: 0.01, variation_time: 5.0}
  materials:
    - {name: clay, icr_left: 1.8, icr_right: 1.8, icr_x: 0.10, drift_speed: 0.25,
       drift_direction_deg: -90}
terrain:
  default: concrete
  materials:                # a new material (its friction matters only to the dynamics model)
    - {name: clay}
  regions:
    - material: clay        # 2 m wide, across the circle's path [m]
      polygon: [[0.3, -4.0], [2.3, -4.0], [2.3, 1.0], [0.3, 1.0], [0.3, -4.0]]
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
