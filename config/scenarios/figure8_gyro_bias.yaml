# The paper's "8"-shape drive (figure8.yaml) arranged so that the yaw error dominates the
# velocity error, to check the velocity-error prediction (23)-(24) (docs/results.md,
# "Velocity-error prediction with a dominant yaw error"): the robot starts moving at t = 0, so
# no static alignment removes the gyro's turn-on bias, and the IMU has no other error (no
# accelerometer noise or bias, no gyro noise or bias drift, no bias on the x and y gyros, whose
# roll and pitch errors would leak gravity into the velocity). The z gyro's turn-on bias is
# drawn from N(0, 0.05^2) rad/s with --seed.
name: figure8_gyro_bias
description: figure-eight on concrete from a standing start without alignment; gyro turn-on bias the only IMU error
duration: 31.0              # [s]
commands:                   # wheel speeds [rpm], linear between keyframes
  - {t: 0.0, left_rpm: 0, right_rpm: 0}
  - {t: 0.5, left_rpm: 80, right_rpm: 40}    # moving at once: no standstill to align on
  - {t: 8.5, left_rpm: 80, right_rpm: 40}
  - {t: 12.5, left_rpm: 40, right_rpm: 80}    # 10 rpm/s on each side
  - {t: 20.5, left_rpm: 40, right_rpm: 80}
  - {t: 24.5, left_rpm: 80, right_rpm: 40}
  - {t: 30.0, left_rpm: 80, right_rpm: 40}
  - {t: 30.5, left_rpm: 0, right_rpm: 0}
terrain:
  default: concrete
sensors:
  imu:
    rate: 125                 # [Hz]
    accel_noise_density: 0    # [m/s^2/sqrt(Hz)]
    accel_bias_sigma: 0       # [m/s^2]
    accel_bias_walk: 0        # [m/s^3/sqrt(Hz)]
    gyro_noise_density: 0     # [rad/s/sqrt(Hz)]
    gyro_bias_walk: 0         # [rad/s^2/sqrt(Hz)]
    gyro_bias_sigma: [0, 0, 0.05]  # turn-on bias sigma per axis x, y, z [rad/s]: z only (2.9 deg/s,
                              # an untrimmed MEMS part), so roll and pitch stay exact
  wheels: {rate: 50}          # encoder readings [Hz]
  lidar: {enabled: false}
  ground_truth: {rate: 30, resolution: 0.0149}   # [Hz], [m]
