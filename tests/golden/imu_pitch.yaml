# A golden case's pipeline (tests/integration/golden_outputs_test.cpp): the 21-state filter
# (the 20 states and the IMU's mounting pitch, prior sigma 0.035 rad).
robot: ../../config/robot.yaml
estimator:
  class_name: skidloc::SlipAwareEKF
  params: {estimate_biases: true, model_errors: true, imu_pitch_std: 0.035}
