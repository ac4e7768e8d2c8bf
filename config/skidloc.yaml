# Pipeline configuration for `skidloc replay` (the default when --config is not given).

robot: robot.yaml           # robot description: a path relative to this file, or an inline map

estimator:
  class_name: skidloc::WheelOdometry   # any registered skidloc::Estimator (see --plugins)
  params:
    omega_rel: 0.02         # wheel-speed noise, fraction of |omega| (dimensionless); >= 0
    omega_abs: 0.01         # wheel-speed noise floor [rad/s]; >= 0
    s_std: 0.05             # spread of S around S_hat(gamma) [m]; >= 0
    lateral_from_s_model: true  # lateral velocity v_Gy = -S_hat(gamma) * yaw_rate (eq. 3, 10)

# plugins: [path/to/libother.so]   # extra libraries to load (same as --plugins)
