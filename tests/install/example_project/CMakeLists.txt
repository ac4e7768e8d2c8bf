# Another team's estimator plugin and pipeline stage, built against an installed skidloc SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<skidloc prefix> && cmake --build build
# then `skidloc replay --plugins build/libexample_estimator.so --estimator acme::ConstantVelocity`,
# or `skidloc replay --plugins build/libexample_stage.so --config C.yaml` with C.yaml's
# `stages: [{class_name: acme::EstimateCounter}]`.
# tests/install/install_test.sh builds it out of tree from a copy.
cmake_minimum_required(VERSION 3.16)
project(skidloc_example_plugin LANGUAGES CXX)

find_package(skidloc 0.1 REQUIRED)

# Every target the SDK promises (the test fails when the package lacks one).
foreach(t kinematics dynamics io estimation monitor sim mapping dds pipeline eval skidloc_mrpt)
  if(NOT TARGET skidloc::${t})
    message(FATAL_ERROR "skidloc package: no imported target skidloc::${t}")
  endif()
endforeach()

set(EXAMPLE_ESTIMATOR_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/example_estimator.cpp
    CACHE FILEPATH "The plugin's source (tests/plugins/example_estimator.cpp)")
add_library(example_estimator SHARED ${EXAMPLE_ESTIMATOR_SOURCE})
target_link_libraries(example_estimator PRIVATE skidloc::estimation)

set(EXAMPLE_STAGE_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/../../plugins/example_stage.cpp
    CACHE FILEPATH "The stage's source (tests/plugins/example_stage.cpp)")
add_library(example_stage SHARED ${EXAMPLE_STAGE_SOURCE})
target_link_libraries(example_stage PRIVATE skidloc::pipeline)
