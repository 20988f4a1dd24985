cmake_minimum_required(VERSION 3.25)
project(nxtmap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NXTMAP_WERROR "Treat warnings as errors" OFF)
option(NXTMAP_BUILD_GUI "Build the Qt5 desktop GUI" ON)
option(NXTMAP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NXTMAP_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(NXTMAP_CCACHE "Compile through ccache when it is installed" ON)

# A rebuild from a fresh clone (CI, a second checkout) reuses what an earlier build of the
# same sources compiled: paths under the source tree are hashed relative to it.
if(NXTMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(NXTMAP_CCACHE_PROGRAM ccache)
  if(NXTMAP_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
        ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        ${NXTMAP_CCACHE_PROGRAM})
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(NXTMAP_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)
include(CTest)
include(GoogleTest)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(NXTMAP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(NXTMAP_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Charts Test)
endif()

# One precompiled GoogleTest header that every test executable reuses: each test source
# would otherwise parse gtest and gmock anew. A test whose flags differ from it (Qt's
# -fPIC) could not use it, so the header and every test are compiled with -fPIC.
if(BUILD_TESTING)
  file(WRITE ${CMAKE_BINARY_DIR}/nxtmap_test_pch.cpp "// the precompiled test header's own unit\n")
  add_library(nxtmap_test_pch OBJECT ${CMAKE_BINARY_DIR}/nxtmap_test_pch.cpp)
  target_link_libraries(nxtmap_test_pch PUBLIC GTest::gtest GTest::gmock)
  target_precompile_headers(nxtmap_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
  target_compile_options(nxtmap_test_pch PRIVATE -fPIC)
endif()

# Adds a GoogleTest executable discovered by ctest. Usage:
#   nxtmap_add_test(NAME name SOURCES a_test.cpp ... LIBS lib ... [SERIAL])
# SERIAL: the tests run alone (real-time tests whose timing another test's load would skew).
function(nxtmap_add_test)
  cmake_parse_arguments(T "SERIAL" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock)
  target_precompile_headers(${T_NAME} REUSE_FROM nxtmap_test_pch)
  # g++ 12 reports std::string copies as out of bounds or overflowing once the precompiled
  # gtest header changes its inlining (the known false positives of these warnings in that
  # release's libstdc++); the production code keeps them.
  target_compile_options(${T_NAME} PRIVATE -fPIC -Wno-array-bounds -Wno-stringop-overflow
                                           -Wno-stringop-overread -Wno-restrict)
  if(NOT "GTest::gtest_main" IN_LIST T_LIBS AND NOT "nxtmap_qt_test_main" IN_LIST T_LIBS)
    target_link_libraries(${T_NAME} PRIVATE GTest::gtest_main)
  endif()
  # Tests find shipped files (specs, arenas, configs) through this definition; a list in
  # ENVIRONMENT would not survive gtest_discover_tests' property forwarding.
  target_compile_definitions(${T_NAME} PRIVATE NXTMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(props TIMEOUT ${T_TIMEOUT} ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(T_SERIAL)
    list(APPEND props RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${T_NAME}
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 30
    PROPERTIES ${props})
endfunction()

# Layers, in dependency order (docs/layering.md): common (and common/world) at the bottom;
# protocol on common, its transports (Asio) on protocol; the mapping core (server/mapping,
# explore, session) on common only; robot-client on protocol and common; server/app on
# those; gui on server/app; each program's main on top (server/main: nxtmap-server).
add_subdirectory(common)
add_subdirectory(protocol)
add_subdirectory(server)
add_subdirectory(robot-client)
if(NXTMAP_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(server/main)
add_subdirectory(tools)
add_subdirectory(tests)
