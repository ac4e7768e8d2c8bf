skidloc_add_test(kinematics_test
  SOURCES
    unit/kinematics/rotation_test.cpp
    unit/kinematics/slip_icr_test.cpp
    unit/kinematics/s_model_test.cpp
    unit/kinematics/motion_test.cpp
  DEPS skidloc::kinematics)

skidloc_add_test(io_test
  SOURCES unit/io/config_test.cpp unit/io/atomic_file_test.cpp
  DEPS skidloc::io)

skidloc_add_test(plugin_test
  SOURCES unit/estimation/action_test.cpp unit/estimation/estimator_test.cpp
  DEPS skidloc::skidloc_mrpt skidloc::pipeline)
target_compile_definitions(plugin_test PRIVATE
  SKIDLOC_PLUGIN_PATH="$<TARGET_FILE:skidloc_mrpt>"
  SKIDLOC_RAWLOG_EDIT="${SKIDLOC_RAWLOG_EDIT}")

skidloc_add_test(replay_test
  SOURCES integration/replay_test.cpp
  DEPS skidloc::pipeline skidloc::skidloc_mrpt nlohmann_json::nlohmann_json)
target_compile_definitions(replay_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(replay_test skidloc)
