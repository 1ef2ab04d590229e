# SPDX-License-Identifier: BSD-3-Clause
include(GoogleTest)

# sast_test(NAME SOURCES...): one GoogleTest executable, its tests registered with CTest.
function(sast_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sast::sast GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SAST_EXECUTABLE="$<TARGET_FILE:sast_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Benchmark logs are checked with OMPL's own parser (Debian package ompl-demos) and sqlite3,
# through tests/support/bench_db.h.
find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics REQUIRED)
find_program(SQLITE3 sqlite3 REQUIRED)
function(sast_uses_bench_db name)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    OMPL_BENCHMARK_STATISTICS="${OMPL_BENCHMARK_STATISTICS}" SQLITE3="${SQLITE3}")
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(problems)
add_subdirectory(robot)
add_subdirectory(view)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(validate)
add_subdirectory(motion)
add_subdirectory(planner)
add_subdirectory(bench)
