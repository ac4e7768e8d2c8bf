skidloc_add_module(kinematics
  SOURCES
    src/rotation.cpp
    src/euler_rates.cpp
    src/wheel_slip.cpp
    src/icr.cpp
    src/body_velocity.cpp
    src/s_model.cpp
    src/s_model_fit.cpp
    src/skid_steer_motion.cpp
  DEPS Eigen3::Eigen)
