skidloc_add_module(io
  SOURCES
    src/errors.cpp
    src/input_file.cpp
    src/yaml_section.cpp
    src/yaml_text.cpp
    src/stderr_capture.cpp
    src/robot_config.cpp
    src/atomic_file.cpp
    src/channel.cpp
    src/allocation_budget.cpp
    src/gzip_input.cpp
    src/rawlog_reader.cpp
    src/tum_writer.cpp
    src/csv_table.cpp
    src/gnuplot.cpp
    src/number_format.cpp
    src/data_dir.cpp
  DEPS skidloc::kinematics skidloc::dynamics ${SKIDLOC_MRPT_CORE} ${SKIDLOC_MRPT_OBS} Threads::Threads
  PRIVATE_DEPS ZLIB::ZLIB ${CMAKE_DL_LIBS})

# The allocation guard (allocation_budget.h): a replacement operator new and aligned_alloc,
# for programs (skidloc, the tests and fuzz targets that read rawlogs), exported so that the
# libraries' calls reach them.
add_library(skidloc_allocation_guard OBJECT src/allocation_guard.cpp src/allocation_guard_aligned.cpp)
add_library(skidloc::allocation_guard ALIAS skidloc_allocation_guard)
target_link_libraries(skidloc_allocation_guard PUBLIC skidloc::io)
target_include_directories(skidloc_allocation_guard PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
target_link_options(skidloc_allocation_guard INTERFACE
  "LINKER:--export-dynamic-symbol=aligned_alloc"
  "LINKER:--export-dynamic-symbol=_Znwm" "LINKER:--export-dynamic-symbol=_Znam")
