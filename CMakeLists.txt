cmake_minimum_required(VERSION 3.16)
project(skidloc VERSION 0.1.0 LANGUAGES CXX)

# Modeling, localization and slide detection for skid-steered robots, after Wang et al.,
# "Modeling and Motion Stability Analysis of Skid-Steered Mobile Robots".

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/lib)

option(SKIDLOC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SKIDLOC_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(skidloc_functions)
include(skidloc_dependencies)

add_subdirectory(modules/kinematics)
add_subdirectory(modules/dynamics)
add_subdirectory(modules/io)
add_subdirectory(modules/estimation)
add_subdirectory(plugins/mrpt_skidsteer)
add_subdirectory(modules/monitor)
add_subdirectory(modules/sim)
add_subdirectory(modules/mapping)
add_subdirectory(modules/dds)
add_subdirectory(modules/pipeline)
add_subdirectory(modules/eval)
add_subdirectory(apps/skidloc)

if(SKIDLOC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
