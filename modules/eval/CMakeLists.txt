skidloc_add_module(eval
  SOURCES
    src/trajectory_metrics.cpp
    src/state_metrics.cpp
    src/eval_plots.cpp
    src/velocity_error.cpp
  DEPS skidloc::io Eigen3::Eigen)
