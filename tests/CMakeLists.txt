# SPDX-License-Identifier: BSD-3-Clause
# The C++ tests (GoogleTest) unless SAST_CXX_TESTS is OFF; the Python module's are in python/.
if(SAST_CXX_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# sast_test(NAME [LABEL fast|e2e] [TIMEOUT S] SOURCES...): one GoogleTest executable, its tests
# registered with CTest under LABEL (default fast) with a per-test TIMEOUT (default 300 s: generous for a loaded machine).
#   fast: unit and integration tests, `ctest -L fast` for day-to-day work;
#   e2e:  whole planner runs and the `sast` command on small problems;
#   browser: the replay in headless Chromium (tests/view).
function(sast_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL fast)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(SAST_SANITIZE)
    # Under ASan + UBSan (-O1) a test takes about 3 times the CPU
    # (docs/journal/2026-12-18-sanitize.md).
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 3")
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sast::sast GTest::gtest_main)
  if(SAST_SANITIZE)
    target_link_libraries(${name} PRIVATE sast_sanitize_options)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${SAST_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SAST_EXECUTABLE="$<TARGET_FILE:sast_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT})
endfunction()

# Benchmark logs are checked with OMPL's own parser (Debian package ompl-demos) and sqlite3,
# through tests/support/bench_db.h.
find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics REQUIRED)
find_program(SQLITE3 sqlite3 REQUIRED)
function(sast_uses_bench_db name)
  target_compile_definitions(${name} PRIVATE
    OMPL_BENCHMARK_STATISTICS="${OMPL_BENCHMARK_STATISTICS}" SQLITE3="${SQLITE3}")
endfunction()

# The directories whose tests take longest first (planner and cli: 80 % of the suite's time
# under the sanitizers): without the cost data of an earlier run (a clean clone), `ctest -j`
# starts tests in the order they are added, and a long one started last would run alone.
if(SAST_CXX_TESTS)
  foreach(dir planner cli validate sim io robot problems core)
    add_subdirectory(${dir})
  endforeach()
endif()
# C++ tests (when SAST_CXX_TESTS) and more: bench/plot's test (tests/bench).
add_subdirectory(motion)
add_subdirectory(bench)
if(SAST_WITH_VIEWER AND SAST_BROWSER_TESTS)
  add_subdirectory(view)
endif()
