# The paper's figure-eight driven by a robot that follows the kinematic ICR model
# (docs/simulator.md, "The kinematic ICR model"): track ICRs 1.3 W/2 out, the ICR 4 cm ahead
# of G for every turn (no S_hat(gamma) law), slowly varying. A truth the filter's model is not.
name: kin_figure8
description: figure-eight on concrete, kinematic ICR model (a second, independent truth)
model: kinematic_icr
duration: 36.0              # [s]
commands:                   # wheel speeds [rpm], linear between keyframes
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 3.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 3.5, left_rpm: 80, right_rpm: 40}
  - {t: 11.5, left_rpm: 80, right_rpm: 40}
  - {t: 15.5, left_rpm: 40, right_rpm: 80}    # 10 rpm/s on each side
  - {t: 23.5, left_rpm: 40, right_rpm: 80}
  - {t: 27.5, left_rpm: 80, right_rpm: 40}
  - {t: 35.0, left_rpm: 80, right_rpm: 40}
  - {t: 35.5, left_rpm: 0, right_rpm: 0}
kinematic_icr:
  response_time: 0.15       # the body's twist follows the wheels' kinematic one with this lag [s]
  defaults:                 # every material not listed below
    icr_left: 1.3           # |y| of the left track's ICR [W/2]
    icr_right: 1.3          # ... and of the right one [W/2]
    icr_x: 0.04             # the ICRs' offset ahead of G [m] (the paper's S)
    turn_gain: 0.1          # the ICRs move out by this times |kappa| in tighter turns [-]
    variation: 0.05         # slow relative variation of icr_left/right [-]
    icr_x_variation: 0.01   # slow variation of icr_x [m]
    variation_time: 5.0     # their correlation time [s]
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
