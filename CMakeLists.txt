# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(sast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(DART 6.12 REQUIRED COMPONENTS utils-urdf collision-bullet CONFIG)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)

# The library: every module under src/sast adds its sources to this one target.
add_library(sast)
add_library(sast::sast ALIAS sast)
target_include_directories(sast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${OMPL_INCLUDE_DIRS})
target_compile_options(sast PRIVATE -Wall -Wextra)
target_compile_definitions(sast PUBLIC SAST_VERSION="${PROJECT_VERSION}")
target_link_libraries(sast
  PUBLIC Eigen3::Eigen dart dart-utils-urdf dart-collision-bullet ${OMPL_LIBRARIES}
         Threads::Threads
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog)
add_subdirectory(src/sast)

# The thin command-line layer.
add_subdirectory(src/cli)

# Performance measurements (docs/simulator.md).
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
