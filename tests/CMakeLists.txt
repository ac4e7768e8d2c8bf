# ASan builds: MRPT's rawlog-edit (not instrumented) runs with the ASan runtime preloaded, so
# that it can load the instrumented plugin (tests/sanitizers/with_asan_runtime.sh.in).
if(SKIDLOC_SANITIZE MATCHES "address" AND SKIDLOC_RAWLOG_EDIT)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TOOL ${SKIDLOC_RAWLOG_EDIT})
  set(TOOL_NAME rawlog-edit)
  configure_file(sanitizers/with_asan_runtime.sh.in ${PROJECT_BINARY_DIR}/rawlog-edit-asan @ONLY)
  file(CHMOD ${PROJECT_BINARY_DIR}/rawlog-edit-asan PERMISSIONS OWNER_READ OWNER_WRITE
       OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(SKIDLOC_RAWLOG_EDIT ${PROJECT_BINARY_DIR}/rawlog-edit-asan)
endif()

skidloc_add_test(kinematics_test
  SOURCES
    unit/kinematics/rotation_test.cpp
    unit/kinematics/slip_icr_test.cpp
    unit/kinematics/s_model_test.cpp
    unit/kinematics/motion_test.cpp
  DEPS skidloc::kinematics)

# LABELS threads: the tests of what runs on several threads (the channels, read-ahead,
# writers, mapping, DDS, and whole replays through the real executable), which
# scripts/sanitize.sh tsan runs under ThreadSanitizer.
skidloc_add_test(io_test
  SOURCES unit/io/config_test.cpp unit/io/atomic_file_test.cpp unit/io/number_format_test.cpp
    unit/io/buffered_input_test.cpp unit/io/class_cast_test.cpp unit/io/data_dir_test.cpp
    unit/io/channel_test.cpp
  DEPS skidloc::io ${SKIDLOC_MRPT_OBS}
  LABELS threads)

add_library(skidloc_test_utils STATIC common/test_utils.cpp)
target_link_libraries(skidloc_test_utils PUBLIC ${SKIDLOC_MRPT_CORE} PRIVATE GTest::gtest
  nlohmann_json::nlohmann_json)

skidloc_add_test(plugin_test
  SOURCES unit/estimation/action_test.cpp unit/estimation/estimator_test.cpp unit/estimation/ekf_test.cpp
    unit/estimation/state_observation_test.cpp unit/estimation/robust_ekf_test.cpp
    unit/estimation/track_width_estimate_test.cpp
  DEPS skidloc::skidloc_mrpt skidloc::pipeline skidloc::mapping skidloc_test_utils)
target_compile_definitions(plugin_test PRIVATE
  SKIDLOC_PLUGIN_PATH="$<TARGET_FILE:skidloc_mrpt>"
  SKIDLOC_RAWLOG_EDIT="${SKIDLOC_RAWLOG_EDIT}")

skidloc_add_test(replay_test
  SOURCES integration/replay_test.cpp unit/pipeline/read_ahead_test.cpp unit/pipeline/replay_outputs_test.cpp
    unit/pipeline/time_jump_filter_test.cpp unit/pipeline/source_stage_test.cpp
    unit/pipeline/stage_roles_test.cpp
    unit/pipeline/calibration_run_test.cpp unit/pipeline/mrpt_odometry_test.cpp
    unit/pipeline/encoder_speed_test.cpp
  DEPS skidloc::pipeline skidloc::mapping skidloc::dds skidloc::skidloc_mrpt nlohmann_json::nlohmann_json skidloc_test_utils
  LABELS threads)
target_compile_definitions(replay_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(replay_test skidloc)

# Links no skidloc library: it must load the plugin at run time to see its classes.
skidloc_add_test(plugin_load_test
  SOURCES unit/estimation/plugin_load_test.cpp
  DEPS ${SKIDLOC_MRPT_CORE} mrpt::obs)
target_compile_definitions(plugin_load_test PRIVATE SKIDLOC_PLUGIN_PATH="$<TARGET_FILE:skidloc_mrpt>")
add_dependencies(plugin_load_test skidloc_mrpt)

add_executable(make_odometry_rawlog tools/make_odometry_rawlog.cpp)
target_link_libraries(make_odometry_rawlog PRIVATE ${SKIDLOC_MRPT_CORE} ${SKIDLOC_MRPT_OBS})
set_target_properties(make_odometry_rawlog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_compile_definitions(replay_test PRIVATE SKIDLOC_MAKE_RAWLOG="$<TARGET_FILE:make_odometry_rawlog>")
add_dependencies(replay_test make_odometry_rawlog)

# A third-party estimator plugin (links only skidloc's estimation interface).
add_library(skidloc_example_estimator SHARED plugins/example_estimator.cpp)
target_link_libraries(skidloc_example_estimator PRIVATE skidloc::estimation)
target_compile_definitions(replay_test PRIVATE
  SKIDLOC_EXAMPLE_PLUGIN="$<TARGET_FILE:skidloc_example_estimator>")
add_dependencies(replay_test skidloc_example_estimator)

# A third-party pipeline stage (links only skidloc's pipeline interface).
add_library(skidloc_example_stage SHARED plugins/example_stage.cpp)
target_link_libraries(skidloc_example_stage PRIVATE skidloc::pipeline)
target_compile_definitions(replay_test PRIVATE
  SKIDLOC_EXAMPLE_STAGE="$<TARGET_FILE:skidloc_example_stage>")
add_dependencies(replay_test skidloc_example_stage)

skidloc_add_test(dynamics_test
  SOURCES unit/dynamics/friction_test.cpp unit/dynamics/dynamics_test.cpp unit/dynamics/stability_test.cpp
    unit/dynamics/steady_turn_test.cpp unit/dynamics/stability_sweep_test.cpp
  DEPS skidloc::dynamics)

skidloc_add_test(sim_unit_test
  SOURCES unit/sim/terrain_world_test.cpp unit/sim/scenario_test.cpp unit/sim/kinematic_icr_test.cpp
  DEPS skidloc::sim)

skidloc_add_test(sim_test
  SOURCES integration/sim_test.cpp
  DEPS skidloc::io skidloc::skidloc_mrpt nlohmann_json::nlohmann_json skidloc_test_utils ${SKIDLOC_MRPT_OBS} mrpt::maps)
target_compile_definitions(sim_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>"
  SKIDLOC_RAWLOG_EDIT="${SKIDLOC_RAWLOG_EDIT}")
add_dependencies(sim_test skidloc)

skidloc_add_test(estimation_test
  SOURCES integration/estimation_test.cpp
  DEPS skidloc::io skidloc::skidloc_mrpt nlohmann_json::nlohmann_json skidloc_test_utils ${SKIDLOC_MRPT_OBS})
target_compile_definitions(estimation_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>"
  SKIDLOC_RAWLOG_EDIT="${SKIDLOC_RAWLOG_EDIT}")
add_dependencies(estimation_test skidloc)

if(SKIDLOC_BUILD_BENCHMARKS)
  add_executable(skidloc_benchmarks benchmarks/ekf_benchmark.cpp)
  skidloc_use_private_headers(skidloc_benchmarks)
  target_link_libraries(skidloc_benchmarks PRIVATE skidloc::pipeline skidloc::mapping skidloc::skidloc_mrpt benchmark::benchmark)
  target_compile_definitions(skidloc_benchmarks PRIVATE SKIDLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(skidloc_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

  add_executable(skidloc_mapping_benchmarks benchmarks/mapping_benchmark.cpp)
  skidloc_use_private_headers(skidloc_mapping_benchmarks)
  target_link_libraries(skidloc_mapping_benchmarks PRIVATE skidloc::mapping skidloc::sim benchmark::benchmark)
  target_compile_definitions(skidloc_mapping_benchmarks PRIVATE SKIDLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(skidloc_mapping_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
endif()

skidloc_add_test(eval_test
  SOURCES unit/eval/velocity_error_test.cpp unit/eval/chi_square_test.cpp
    unit/eval/sample_summary_test.cpp unit/eval/consistency_test.cpp unit/eval/slide_labeller_test.cpp
    unit/eval/time_offset_test.cpp
  DEPS skidloc::eval)

skidloc_add_test(monitor_test
  SOURCES unit/monitor/monitor_test.cpp unit/monitor/cusum_test.cpp
  DEPS skidloc::monitor skidloc::eval)

skidloc_add_test(monitor_integration_test
  SOURCES integration/monitor_test.cpp
  DEPS skidloc::io nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(monitor_integration_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(monitor_integration_test skidloc)

# `skidloc label-slides` black box against its specification (issue 33): labels, skipped
# reference stretches, and bad input.
skidloc_add_test(label_slides_test
  SOURCES integration/label_slides_test.cpp
  DEPS skidloc::io nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(label_slides_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(label_slides_test skidloc)

skidloc_add_test(mapping_test
  SOURCES unit/mapping/scan_inserter_test.cpp unit/mapping/mapper_test.cpp
  DEPS skidloc::mapping skidloc_test_utils
  LABELS threads)

skidloc_add_test(mapping_integration_test
  SOURCES integration/mapping_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils
  LABELS threads)
target_compile_definitions(mapping_integration_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(mapping_integration_test skidloc)

skidloc_add_test(run_test
  SOURCES integration/run_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils
  LABELS threads)
target_compile_definitions(run_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(run_test skidloc)

# The DDS tests run inside a loopback-only network namespace (tests/tools/loopback_netns.sh).
set(SKIDLOC_NETNS ${PROJECT_SOURCE_DIR}/tests/tools/loopback_netns.sh)
skidloc_add_test(dds_test
  SOURCES unit/dds/dds_test.cpp
  DEPS skidloc::dds
  EXECUTOR ${SKIDLOC_NETNS}
  LABELS threads)

skidloc_add_test(dds_integration_test
  SOURCES integration/dds_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils
  EXECUTOR ${SKIDLOC_NETNS}
  LABELS threads)
target_compile_definitions(dds_integration_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(dds_integration_test skidloc)

# Real robots' recordings (`skidloc import`): CSV files and ROS bags the tests write themselves
# (tests/common/bag_writers.h: rosbag2's sqlite3 tables with CDR bytes of the ROS 2 types, and
# ROS 1 bags through rosbag_storage).
add_library(skidloc_bag_writers STATIC common/ros2_bag_writer.cpp common/ros1_bag_writer.cpp)
target_link_libraries(skidloc_bag_writers PUBLIC Eigen3::Eigen PRIVATE skidloc_dds_types
  SQLite::SQLite3 skidloc::ros1_bag)
skidloc_add_test(recordings_test
  SOURCES unit/recordings/csv_recording_test.cpp unit/recordings/sample_hold_test.cpp
    unit/recordings/bag_import_test.cpp
  DEPS skidloc::recordings skidloc::dds skidloc::pipeline skidloc::mapping skidloc_bag_writers skidloc_test_utils)

skidloc_add_test(import_test
  SOURCES integration/import_test.cpp
  DEPS skidloc::recordings skidloc::pipeline skidloc::mapping skidloc_bag_writers nlohmann_json::nlohmann_json
       skidloc_test_utils)
target_compile_definitions(import_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(import_test skidloc)

skidloc_add_test(robustness_test
  SOURCES integration/robustness_test.cpp
  DEPS skidloc::io nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(robustness_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(robustness_test skidloc)

skidloc_add_test(eval_runs_test
  SOURCES integration/eval_runs_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(eval_runs_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(eval_runs_test skidloc)


skidloc_add_test(calibrate_test
  SOURCES integration/calibrate_test.cpp
  DEPS skidloc::io skidloc::kinematics nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(calibrate_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(calibrate_test skidloc)

skidloc_add_test(mrpt_apps_test
  SOURCES integration/mrpt_apps_test.cpp
  DEPS skidloc::io skidloc::skidloc_mrpt nlohmann_json::nlohmann_json skidloc_test_utils ${SKIDLOC_MRPT_OBS})
target_compile_definitions(mrpt_apps_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>"
  SKIDLOC_RAWLOG_EDIT="${SKIDLOC_RAWLOG_EDIT}")
add_dependencies(mrpt_apps_test skidloc)

# Bad input of every class of issue 18 through the real executable (hardening).
skidloc_add_test(hardening_test
  SOURCES integration/hardening_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils)
target_compile_definitions(hardening_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(hardening_test skidloc)

# Every output file on the committed rawlogs against tests/golden/outputs.txt (refactors must
# not change what a run writes).
skidloc_add_test(golden_outputs_test
  SOURCES integration/golden_outputs_test.cpp
  DEPS nlohmann_json::nlohmann_json skidloc_test_utils
  LABELS threads)
target_compile_definitions(golden_outputs_test PRIVATE SKIDLOC_EXE="$<TARGET_FILE:skidloc>")
add_dependencies(golden_outputs_test skidloc)

# The installed SDK: cmake --install into a temporary prefix, an estimator plugin built out of
# tree against it (tests/install/example_project), the installed skidloc and rawlog-edit run
# with the source and build trees hidden.
# Not in sanitizer builds: MRPT's rawlog-edit, not instrumented, cannot load an instrumented
# plugin, and an out-of-tree project does not link the sanitizer runtimes.
if(NOT SKIDLOC_SANITIZE)
  add_test(NAME install_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} ${SKIDLOC_RAWLOG_EDIT})
  set_tests_properties(install_test PROPERTIES TIMEOUT 300 LABELS install)
endif()

# The bare DDS relay of scripts/bench_dds_latency.sh (the transport's floor).
add_executable(dds_relay tools/dds_relay.cpp)
skidloc_use_private_headers(dds_relay)
target_link_libraries(dds_relay PRIVATE skidloc::dds)
set_target_properties(dds_relay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)

# MRPT's plain reading loop as a process (scripts/bench_replay_long.sh).
add_executable(read_rawlog tools/read_rawlog.cpp)
target_link_libraries(read_rawlog PRIVATE skidloc::skidloc_mrpt ${SKIDLOC_MRPT_OBS})
set_target_properties(read_rawlog PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
