skidloc_add_module(estimation
  SOURCES
    src/estimator_factory.cpp
    src/wheel_odometry.cpp
    src/slip_aware_ekf.cpp
    src/slip_aware_ekf_constraints.cpp
    src/slip_aware_ekf_parameters.cpp
    src/slip_aware_ekf_state.cpp
    src/standstill.cpp
    src/baselines.cpp
  DEPS skidloc::kinematics skidloc::io ${SKIDLOC_MRPT_CORE})
