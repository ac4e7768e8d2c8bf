# Helpers that keep each module's CMakeLists.txt short: C++17, warnings, include dirs,
# output folders, `skidloc::` aliases and the install rules of the SDK are set here once.

set(SKIDLOC_WARNINGS -Wall -Wextra -Wshadow)

# Installed layout (`cmake --install build --prefix P`): P/bin/skidloc, P/lib/libskidloc_*.so,
# P/include/skidloc/<module>/, P/share/skidloc/config/, P/lib/cmake/skidloc/. Installed
# programs and libraries find their libraries beside them, without LD_LIBRARY_PATH.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(SKIDLOC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/skidloc)
# __FILE__ (MRPT's exception macros) relative to the source tree in what is installed.
set(SKIDLOC_INSTALLED_OPTIONS -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)

function(_skidloc_common_target_settings tgt)
  target_compile_features(${tgt} PUBLIC cxx_std_17)
  target_compile_options(${tgt} PRIVATE ${SKIDLOC_WARNINGS})
endfunction()

# A library of the SDK: include/ of its folder is public, in the build tree and installed;
# exported as skidloc::<export_name>, the name of its in-tree alias.
function(_skidloc_sdk_library tgt export_name)
  target_include_directories(${tgt} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${tgt} PROPERTIES EXPORT_NAME ${export_name})
  target_compile_options(${tgt} PRIVATE ${SKIDLOC_INSTALLED_OPTIONS})
  install(TARGETS ${tgt} EXPORT skidlocTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # private/: headers of the library's own sources and of skidloc's tests, never installed
  # (what another team builds against is include/ alone).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/private)
    target_include_directories(${tgt} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/private)
    set_property(GLOBAL APPEND PROPERTY SKIDLOC_PRIVATE_INCLUDE_DIRS
                 ${CMAKE_CURRENT_SOURCE_DIR}/private)
  endif()
endfunction()

# skidloc_use_private_headers(TARGET): the modules' private/ headers for a test, benchmark or
# tool of this tree (never for anything installed).
function(skidloc_use_private_headers tgt)
  get_property(dirs GLOBAL PROPERTY SKIDLOC_PRIVATE_INCLUDE_DIRS)
  target_include_directories(${tgt} PRIVATE ${dirs})
endfunction()

# skidloc_add_module(NAME SOURCES a.cpp b.cpp [DEPS dep1 dep2] [PRIVATE_DEPS ...])
# Builds libskidloc_<NAME>.so with public headers in include/skidloc/<NAME>/.
function(skidloc_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(tgt skidloc_${name})
  add_library(${tgt} SHARED ${M_SOURCES})
  add_library(skidloc::${name} ALIAS ${tgt})
  _skidloc_sdk_library(${tgt} ${name})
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
  _skidloc_sdk_library(${name} ${name})
  target_link_libraries(${name} PUBLIC ${P_DEPS})
  _skidloc_common_target_settings(${name})
endfunction()

# skidloc_add_app(NAME SOURCES ... DEPS ...): an executable in build/bin/, installed in bin/.
function(skidloc_add_app name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS})
  _skidloc_common_target_settings(${name})
  target_compile_options(${name} PRIVATE ${SKIDLOC_INSTALLED_OPTIONS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# skidloc_install_sdk(): called once, after every module. Installs config/ as the data folder
# P/share/skidloc/config and the CMake package P/lib/cmake/skidloc (find_package(skidloc)
# gives the skidloc::<module> targets). Writes build/skidloc_build_tree.txt, which makes
# programs run from the build tree use the source tree's config/ (io/data_dir.h); it is
# never installed, so no installed file names the source tree.
function(skidloc_install_sdk)
  file(WRITE ${PROJECT_BINARY_DIR}/skidloc_build_tree.txt "${PROJECT_SOURCE_DIR}\n")
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/config DESTINATION ${CMAKE_INSTALL_DATADIR}/skidloc)

  install(EXPORT skidlocTargets NAMESPACE skidloc:: DESTINATION ${SKIDLOC_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/skidlocConfig.cmake.in
    ${PROJECT_BINARY_DIR}/skidlocConfig.cmake
    INSTALL_DESTINATION ${SKIDLOC_INSTALL_CMAKEDIR}
    PATH_VARS CMAKE_INSTALL_DATADIR)
  # 0.x: a minor version may change the interfaces.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/skidlocConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/skidlocConfig.cmake
    ${PROJECT_BINARY_DIR}/skidlocConfigVersion.cmake
    DESTINATION ${SKIDLOC_INSTALL_CMAKEDIR})
endfunction()

# skidloc_add_test(NAME SOURCES ... DEPS ... [LABELS ...] [EXECUTOR program])
# A GoogleTest executable registered with ctest (one ctest entry per TEST). EXECUTOR runs
# each test through a wrapper (e.g. tests/tools/loopback_netns.sh for the DDS tests).
function(skidloc_add_test name)
  cmake_parse_arguments(T "" "EXECUTOR" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  skidloc_use_private_headers(${name})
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
