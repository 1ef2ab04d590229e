# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_io test_plan_io.cpp)
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)

# The benchmark log is checked with OMPL's own parser (Debian package ompl-demos) and sqlite3.
find_program(OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics REQUIRED)
find_program(SQLITE3 sqlite3 REQUIRED)
sast_test(test_bench_log test_bench_log.cpp)
target_compile_definitions(test_bench_log PRIVATE
  OMPL_BENCHMARK_STATISTICS="${OMPL_BENCHMARK_STATISTICS}" SQLITE3="${SQLITE3}")
