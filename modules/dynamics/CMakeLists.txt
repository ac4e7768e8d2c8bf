skidloc_add_module(dynamics
  SOURCES
    src/friction.cpp
    src/robot_dynamics.cpp
    src/integrator.cpp
    src/paper_dynamics.cpp
    src/stability.cpp
    src/steady_turn.cpp
    src/stability_sweep.cpp
  DEPS skidloc::kinematics Eigen3::Eigen)
