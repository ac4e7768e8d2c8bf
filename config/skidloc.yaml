# Pipeline configuration for `skidloc replay` (the default when --config is not given).

robot: robot.yaml           # robot description: a path relative to this file, or an inline map

estimator:
  class_name: skidloc::SlipAwareEKF    # any registered skidloc::Estimator (see --plugins):
                            # SlipAwareEKF, ConventionalEKF, ImuStrapdown, WheelOdometry
  params:                   # of SlipAwareEKF; every key optional (defaults shown)
    scheme: 3               # measurement set of paper §V: 1, 2 or 3 (--scheme overrides)
    estimate_biases: true   # 15 states with accelerometer and gyro biases (false: the paper's 9)
    accel_noise_density: 0.003   # [m/s^2/sqrt(Hz)], > 0
    gyro_noise_density: 1.7e-4   # [rad/s/sqrt(Hz)], > 0
    accel_bias_walk: 1.0e-4      # [m/s^3/sqrt(Hz)], >= 0 (15 states)
    gyro_bias_walk: 1.0e-5       # [rad/s^2/sqrt(Hz)], >= 0 (15 states)
    vx_std: 0.03            # sigma of the v_Bx pseudo-measurement: vx_std + vx_rel*|v| [m/s]
    vx_rel: 0.02            # (dimensionless)
    vy_std: 0.03            # sigma of v_By: vy_std + s_std*|yaw rate| [m/s]
    s_std: 0.05             # spread of S around S_hat(gamma) [m]
    vz_std: 0.02            # sigma of v_Bz = 0 [m/s]
    slip_time_constant: 0.2 # low-pass of the slip estimates [s], >= 0
    min_rim_speed: 0.05     # no slip estimate below this rim speed [m/s]
    s_min_yaw_rate: 0.1     # measured S = -v_Gy/yaw_rate only above this [rad/s]
    wheel_timeout: 0.1      # wheel data older than this is not used [s]
    max_gap: 0.5            # an IMU gap longer than this inflates the covariance [s]
    alignment_time: 1.0     # static alignment while at rest at the start, at most [s]

reorder_window: 0.05        # samples of different sensors are put in time order within this [s]
fallback_estimator: skidloc::WheelOdometry   # used, with a warning, when the data has no IMU

# plugins: [path/to/libother.so]   # extra libraries to load (same as --plugins)
