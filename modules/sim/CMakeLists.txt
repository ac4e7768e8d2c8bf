skidloc_add_module(sim
  SOURCES
    src/terrain_map.cpp
    src/world.cpp
    src/sensor_models.cpp
    src/scenario.cpp
    src/lidar.cpp
    src/truth_writer.cpp
    src/kinematic_icr.cpp
    src/mismatch.cpp
    src/simulator.cpp
    src/s_model_calibration.cpp
  DEPS skidloc::dynamics skidloc::io skidloc::skidloc_mrpt nlohmann_json::nlohmann_json
       ${SKIDLOC_MRPT_OBS} mrpt::maps)
