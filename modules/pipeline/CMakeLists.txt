skidloc_add_module(pipeline
  SOURCES
    src/pipeline_config.cpp
    src/observation_adapter.cpp
    src/plugins.cpp
    src/progress.cpp
    src/read_ahead.cpp
    src/replay.cpp
    src/replay_outputs.cpp
    src/time_orderer.cpp
    src/time_jump_filter.cpp
    src/estimator_gate.cpp
    src/data_checks.cpp
    src/calibration_run.cpp
    src/mrpt_odometry.cpp
  DEPS Threads::Threads mrpt::maps skidloc::io skidloc::estimation skidloc::monitor skidloc::mapping skidloc::dynamics skidloc::skidloc_mrpt nlohmann_json::nlohmann_json
       ${SKIDLOC_MRPT_OBS})
target_compile_definitions(skidloc_pipeline PRIVATE
  SKIDLOC_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/config/skidloc.yaml")
