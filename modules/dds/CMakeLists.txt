# The only module that includes Fast DDS headers; it also holds the pipeline's DDS source and
# stage (dds_stages.h), so that the pipeline itself does not link it. The ROS 2 message types are compiled from
# idl/*.idl by fastddsgen at build time (-cs: its IDL parser is case-insensitive otherwise).

set(_idls builtin_interfaces std_msgs geometry_msgs nav_msgs sensor_msgs tf2_msgs skidloc_msgs)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_gen_sources)
set(_idl_files)
foreach(_idl ${_idls})
  list(APPEND _idl_files ${CMAKE_CURRENT_SOURCE_DIR}/idl/${_idl}.idl)
endforeach()
foreach(_idl ${_idls})
  set(_out ${_gen_dir}/${_idl}.cxx ${_gen_dir}/${_idl}.h
           ${_gen_dir}/${_idl}PubSubTypes.cxx ${_gen_dir}/${_idl}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen_dir}
    COMMAND ${SKIDLOC_FASTDDSGEN} -cs -replace -d ${_gen_dir} -I ${CMAKE_CURRENT_SOURCE_DIR}/idl
            ${CMAKE_CURRENT_SOURCE_DIR}/idl/${_idl}.idl > ${_gen_dir}/${_idl}.log
    DEPENDS ${_idl_files}
    COMMENT "fastddsgen ${_idl}.idl"
    VERBATIM)
  list(APPEND _gen_sources ${_gen_dir}/${_idl}.cxx ${_gen_dir}/${_idl}PubSubTypes.cxx)
endforeach()

# Generated code: built without skidloc's warning flags.
add_library(skidloc_dds_types STATIC ${_gen_sources})
target_include_directories(skidloc_dds_types PUBLIC ${_gen_dir})
target_link_libraries(skidloc_dds_types PUBLIC fastrtps fastcdr)
set_target_properties(skidloc_dds_types PROPERTIES POSITION_INDEPENDENT_CODE ON)

skidloc_add_module(dds
  SOURCES
    src/dds_options.cpp
    src/participant.cpp
    src/state_publisher.cpp
    src/sensor_publisher.cpp
    src/sensor_subscriber.cpp
    src/topic_echo.cpp
    src/rawlog_player.cpp
    src/bare_relay.cpp
    src/ros2_bag.cpp
    src/dds_stages.cpp
    src/register.cpp
  DEPS skidloc::pipeline skidloc::io skidloc::recordings skidloc::estimation skidloc::monitor skidloc::skidloc_mrpt nlohmann_json::nlohmann_json
       ${SKIDLOC_MRPT_OBS}
  PRIVATE_DEPS skidloc_dds_types SQLite::SQLite3)
