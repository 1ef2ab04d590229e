# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_bench LABEL e2e TIMEOUT 600 test_bench_log.cpp)
add_dependencies(test_bench sast_cli)  # the log test runs the built executable
sast_uses_bench_db(test_bench)
