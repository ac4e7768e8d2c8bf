# Every external dependency, found in one place. A missing one stops configure with one line
# naming the Debian package to install (scripts/setup.sh installs them all).

set(SKIDLOC_MRPT_MODULES containers system rtti io serialization math poses obs maps random config)
foreach(mod ${SKIDLOC_MRPT_MODULES})
  skidloc_require(mrpt-${mod} DEBIAN libmrpt-${mod}-dev)
endforeach()
if(mrpt-obs_VERSION VERSION_LESS 2.5)
  message(FATAL_ERROR "skidloc: MRPT >= 2.5 needed, found ${mrpt-obs_VERSION}: install Debian 12's libmrpt-obs-dev")
endif()

skidloc_require(Eigen3 3.3 NO_MODULE DEBIAN libeigen3-dev)
find_package(Threads REQUIRED)
skidloc_require(octomap DEBIAN liboctomap-dev)
skidloc_require(fastcdr DEBIAN libfastcdr-dev)
skidloc_require(fastrtps DEBIAN libfastrtps-dev)
skidloc_require(CLI11 DEBIAN libcli11-dev)
skidloc_require(nlohmann_json 3 DEBIAN nlohmann-json3-dev)
skidloc_require(ZLIB DEBIAN zlib1g-dev)

skidloc_require(SQLite3 DEBIAN libsqlite3-dev)

# ROS 1 bags (`skidloc import --bag F.bag`): Debian's rosbag_storage and the ROS 1 message
# headers. Their catkin CMake files look for ROS 2's pluginlib through ament, so the library
# is put together here from its files.
function(skidloc_find_ros1_bag)
  set(_hdrs rosbag/bag.h sensor_msgs/Imu.h sensor_msgs/JointState.h nav_msgs/Odometry.h
            geometry_msgs/PoseStamped.h tf2_msgs/TFMessage.h)
  set(_debs librosbag-storage-dev libsensor-msgs-dev libsensor-msgs-dev libnav-msgs-dev
            libgeometry-msgs-dev libtf2-msgs-dev)
  foreach(_h _d IN ZIP_LISTS _hdrs _debs)
    find_path(_dir ${_h})
    if(NOT _dir)
      message(FATAL_ERROR "skidloc: '${_h}' not found: install the Debian package '${_d}' (or run scripts/setup.sh)")
    endif()
    unset(_dir CACHE)
  endforeach()
  find_path(SKIDLOC_PLUGINLIB_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
  find_path(SKIDLOC_CLASS_LOADER_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader)
  find_path(SKIDLOC_RCUTILS_DIR rcutils/types.h PATH_SUFFIXES rcutils)
  find_path(SKIDLOC_RCPPUTILS_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils)
  find_path(SKIDLOC_AMENT_INDEX_DIR ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp)
  set(_libs)
  foreach(_l rosbag_storage roscpp_serialization rostime cpp_common console_bridge boost_filesystem)
    find_library(SKIDLOC_LIB_${_l} ${_l})
    if(NOT SKIDLOC_LIB_${_l})
      message(FATAL_ERROR "skidloc: library '${_l}' not found: install the Debian package 'librosbag-storage-dev' (or run scripts/setup.sh)")
    endif()
    list(APPEND _libs ${SKIDLOC_LIB_${_l}})
  endforeach()
  add_library(skidloc_ros1_bag INTERFACE)
  add_library(skidloc::ros1_bag ALIAS skidloc_ros1_bag)
  target_include_directories(skidloc_ros1_bag SYSTEM INTERFACE ${SKIDLOC_PLUGINLIB_DIR}
    ${SKIDLOC_CLASS_LOADER_DIR} ${SKIDLOC_RCUTILS_DIR} ${SKIDLOC_RCPPUTILS_DIR} ${SKIDLOC_AMENT_INDEX_DIR})
  target_link_libraries(skidloc_ros1_bag INTERFACE ${_libs})
endfunction()
skidloc_find_ros1_bag()

find_program(SKIDLOC_FASTDDSGEN fastddsgen)
if(NOT SKIDLOC_FASTDDSGEN)
  message(FATAL_ERROR "skidloc: 'fastddsgen' not found: install the Debian package 'fastddsgen'")
endif()

if(SKIDLOC_BUILD_TESTS)
  skidloc_require(GTest DEBIAN libgtest-dev)
  include(GoogleTest)
  find_program(SKIDLOC_RAWLOG_EDIT rawlog-edit)
  if(NOT SKIDLOC_RAWLOG_EDIT)
    message(FATAL_ERROR "skidloc: MRPT's 'rawlog-edit' not found: install the Debian package 'mrpt-apps'")
  endif()
endif()
if(SKIDLOC_BUILD_BENCHMARKS)
  skidloc_require(benchmark DEBIAN libbenchmark-dev)
endif()

# MRPT target names, used by the modules (kept here so a rename touches one line).
set(SKIDLOC_MRPT_CORE mrpt::containers mrpt::system mrpt::rtti mrpt::io mrpt::serialization mrpt::math)
set(SKIDLOC_MRPT_OBS mrpt::poses mrpt::obs)
