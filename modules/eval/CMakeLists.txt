skidloc_add_module(eval
  SOURCES
    src/trajectory_metrics.cpp
    src/state_metrics.cpp
    src/eval_plots.cpp
    src/velocity_error.cpp
    src/slide_scoring.cpp
    src/stability_report.cpp
    src/chi_square.cpp
    src/sample_summary.cpp
    src/pose_error.cpp
    src/consistency.cpp
    src/run_files.cpp
    src/run_evaluation.cpp
    src/run_set_summary.cpp
    src/run_report.cpp
    src/effective_geometry.cpp
  DEPS skidloc::io skidloc::dynamics skidloc::estimation Eigen3::Eigen nlohmann_json::nlohmann_json)
