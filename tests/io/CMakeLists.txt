# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_io test_plan_io.cpp)
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)

sast_test(test_bench_log test_bench_log.cpp)
sast_uses_bench_db(test_bench_log)
