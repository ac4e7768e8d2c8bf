# A golden case's pipeline (tests/integration/golden_outputs_test.cpp): the paper's 9-state
# filter (the code's defaults: scheme 3, no bias states).
robot: ../../config/robot.yaml
estimator:
  class_name: skidloc::SlipAwareEKF
