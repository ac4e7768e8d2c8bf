# Model mismatch: the IMU is mounted 2 degrees off in pitch and yaw and 1.5 in roll, and 5 cm
# ahead of, 3 cm right of and 2 cm above where robot.yaml (and the rawlog's sensorPose) put it.
# Circles with a sand crossing, as in the paper's sliding experiment.
name: mm_imu
description: circles over a sand patch with a misaligned, misplaced IMU
duration: 35.0              # [s]
commands:
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 2.0, left_rpm: 0, right_rpm: 0}      # at rest first: the IMU aligns
  - {t: 2.5, left_rpm: 80, right_rpm: 40}
  - {t: 17.0, left_rpm: 80, right_rpm: 40}
  - {t: 18.5, left_rpm: 40, right_rpm: 80}
  - {t: 34.5, left_rpm: 40, right_rpm: 80}
  - {t: 35.0, left_rpm: 0, right_rpm: 0}
mismatch:
  imu_misalignment_deg: [1.5, -2.0, 2.0]   # roll, pitch, yaw of the IMU's true axes in B [deg]
  imu_offset: [0.05, -0.03, 0.02]          # its true position minus robot.yaml's [m]
terrain:
  default: concrete
  regions:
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
  ground_truth: {rate: 30, resolution: 0.0149}   # [Hz], [m] (the paper's vision system)
