# Recordings of real robots (CSV files, ROS 1 bags) → MRPT rawlogs (`skidloc import`). ROS 2
# bags are read by modules/dds, which has the ROS 2 message types (dds/ros2_bag.h).

skidloc_add_module(recordings
  SOURCES
    src/import_options.cpp
    src/units.cpp
    src/csv_recording.cpp
    src/sample_hold.cpp
    src/recording_checks.cpp
    src/rawlog_export.cpp
    src/bag_messages.cpp
    src/ros1_bag.cpp
  DEPS skidloc::io skidloc::kinematics skidloc::skidloc_mrpt nlohmann_json::nlohmann_json
       ${SKIDLOC_MRPT_CORE} ${SKIDLOC_MRPT_OBS} mrpt::maps
  PRIVATE_DEPS skidloc::ros1_bag)
