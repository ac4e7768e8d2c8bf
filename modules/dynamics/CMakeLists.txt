skidloc_add_module(dynamics
  SOURCES
    src/friction.cpp
    src/robot_dynamics.cpp
    src/integrator.cpp
    src/paper_dynamics.cpp
    src/stability.cpp
  DEPS skidloc::kinematics Eigen3::Eigen)
