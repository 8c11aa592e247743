# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.20)
project(rc2d VERSION 0.1.0 DESCRIPTION "RoboCup 2D player agent with learnt interception" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RC2D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RC2D_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RC2D_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RC2D_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Every dependency comes from a Debian package through find_package.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nanoflann REQUIRED)

include(cmake/Rc2dWarnings.cmake)
include(cmake/Rc2dLayer.cmake)
include(cmake/Rc2dEmbedFormation.cmake)

# The layers, leaf first (see docs/architecture.md for who may use whom).
add_subdirectory(sim)
rc2d_add_layer(net/protocol)
rc2d_add_layer(net/udp)
rc2d_add_layer(worldmodel)
rc2d_add_layer(valuefn)
rc2d_add_layer(skills)
rc2d_add_layer(team)
rc2d_add_layer(learning)
rc2d_add_layer(replay)
rc2d_add_layer(rig)
add_subdirectory(agent)

if(RC2D_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/Rc2dTesting.cmake)
  add_subdirectory(tests)
endif()

if(RC2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(RC2D_FUZZ)
  add_subdirectory(fuzz)
endif()
