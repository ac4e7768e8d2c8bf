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
