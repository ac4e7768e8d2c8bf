# The only module that includes OctoMap headers (its public occupancy_mapper.h does not).
# It links the pipeline for its stage (skidloc::OccupancyMapStage, registered in
# register.cpp): the pipeline does not link it.
skidloc_add_module(mapping
  SOURCES
    src/mapping_config.cpp
    src/range_points.cpp
    src/pose_history.cpp
    src/scan_inserter.cpp
    src/occupancy_mapper.cpp
    src/map_outputs.cpp
    src/map_quality.cpp
    src/occupancy_map_stage.cpp
    src/register.cpp
  DEPS skidloc::io skidloc::pipeline nlohmann_json::nlohmann_json ${SKIDLOC_MRPT_OBS} mrpt::maps Eigen3::Eigen
       octomap Threads::Threads)
