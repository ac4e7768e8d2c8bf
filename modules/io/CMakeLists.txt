skidloc_add_module(io
  SOURCES
    src/errors.cpp
    src/yaml_section.cpp
    src/robot_config.cpp
    src/atomic_file.cpp
    src/rawlog_reader.cpp
    src/tum_writer.cpp
    src/csv_table.cpp
    src/gnuplot.cpp
    src/number_format.cpp
  DEPS skidloc::kinematics skidloc::dynamics ${SKIDLOC_MRPT_CORE} ${SKIDLOC_MRPT_OBS})
