# Helpers that keep each module's CMakeLists.txt short: C++17, warnings, include dirs,
# output folders and `skidloc::` aliases are set here once.

set(SKIDLOC_WARNINGS -Wall -Wextra -Wshadow)

function(_skidloc_common_target_settings tgt)
  target_compile_features(${tgt} PUBLIC cxx_std_17)
  target_compile_options(${tgt} PRIVATE ${SKIDLOC_WARNINGS})
endfunction()

# skidloc_add_module(NAME SOURCES a.cpp b.cpp [DEPS dep1 dep2] [PRIVATE_DEPS ...])
# Builds libskidloc_<NAME>.so with public headers in include/skidloc/<NAME>/.
function(skidloc_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(tgt skidloc_${name})
  add_library(${tgt} SHARED ${M_SOURCES})
  add_library(skidloc::${name} ALIAS ${tgt})
  target_include_directories(${tgt} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${tgt} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  _skidloc_common_target_settings(${tgt})
endfunction()

# skidloc_add_plugin(NAME OUTPUT_NAME SOURCES ... DEPS ...)
# A shared library meant to be loaded with `--plugins` (ours or MRPT's own tools).
function(skidloc_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_NAME" "SOURCES;DEPS" ${ARGN})
  add_library(${name} SHARED ${P_SOURCES})
  add_library(skidloc::${name} ALIAS ${name})
  if(P_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${P_OUTPUT_NAME})
  endif()
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PUBLIC ${P_DEPS})
  _skidloc_common_target_settings(${name})
endfunction()

# skidloc_add_app(NAME SOURCES ... DEPS ...): an executable in build/bin/.
function(skidloc_add_app name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS})
  _skidloc_common_target_settings(${name})
endfunction()

# skidloc_add_test(NAME SOURCES ... DEPS ... [LABELS ...] [EXECUTOR program])
# A GoogleTest executable registered with ctest (one ctest entry per TEST). EXECUTOR runs
# each test through a wrapper (e.g. tests/tools/loopback_netns.sh for the DDS tests).
function(skidloc_add_test name)
  cmake_parse_arguments(T "" "EXECUTOR" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SKIDLOC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKIDLOC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  _skidloc_common_target_settings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(T_EXECUTOR)
    # Read by gtest_discover_tests() when it is called: set first.
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${T_EXECUTOR})
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}")
endfunction()

# skidloc_require(<find_package args> PACKAGE <debian-package>)
# find_package() that stops configure with one line naming the Debian package to install.
macro(skidloc_require pkg)
  cmake_parse_arguments(R "" "DEBIAN" "" ${ARGN})
  find_package(${pkg} ${R_UNPARSED_ARGUMENTS} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "skidloc: dependency '${pkg}' not found: install the Debian package '${R_DEBIAN}' (or run scripts/setup.sh)")
  endif()
endmacro()
