skidloc_add_app(skidloc
  SOURCES main.cpp signals.cpp replay_command.cpp
  DEPS skidloc::pipeline skidloc::io CLI11::CLI11)
target_compile_definitions(skidloc PRIVATE SKIDLOC_VERSION="${PROJECT_VERSION}")
