# A golden case's pipeline (tests/integration/golden_outputs_test.cpp): the 15-state filter
# (IMU biases as states, no model errors), whose slide gate widens the constraints themselves.
robot: ../../config/robot.yaml
estimator:
  class_name: skidloc::SlipAwareEKF
  params: {estimate_biases: true}
