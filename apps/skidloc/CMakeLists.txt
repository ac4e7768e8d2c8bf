skidloc_add_app(skidloc
  SOURCES main.cpp signals.cpp robot_option.cpp config_loading.cpp replay_command.cpp run_command.cpp sim_command.cpp
          stability_command.cpp fit_command.cpp calibrate_command.cpp eval_command.cpp eval_runs.cpp eval_map_command.cpp dds_commands.cpp run_report.cpp import_command.cpp geometry_command.cpp label_slides_command.cpp
  DEPS skidloc::pipeline skidloc::io skidloc::sim skidloc::dynamics skidloc::eval skidloc::mapping skidloc::dds skidloc::recordings skidloc::allocation_guard CLI11::CLI11)
target_compile_definitions(skidloc PRIVATE SKIDLOC_VERSION="${PROJECT_VERSION}")
