# SPDX-License-Identifier: BSD-3-Clause
# A project that uses an installed sast: cmake -S examples/consumer -B build-consumer
# -DCMAKE_PREFIX_PATH=<sast's install prefix>. scripts/test builds and runs it.
cmake_minimum_required(VERSION 3.22)
project(sast_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(sast 0.1 REQUIRED)
add_executable(solve solve.cpp)
target_link_libraries(solve PRIVATE sast::sast)
