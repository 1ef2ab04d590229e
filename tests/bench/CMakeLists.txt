# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_bench test_bench_cli.cpp)
add_dependencies(test_bench sast_cli)  # the CLI test runs the built executable
sast_uses_bench_db(test_bench)
