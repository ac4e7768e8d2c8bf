skidloc_add_module(monitor
  SOURCES
    src/hysteresis.cpp
    src/slide_monitor.cpp
    src/stability_radius.cpp
    src/alert_writer.cpp
  DEPS skidloc::io skidloc::estimation skidloc::dynamics nlohmann_json::nlohmann_json)
