# SPDX-License-Identifier: BSD-3-Clause
# The `sast` command, run as a user runs it (tests/support/run_sast.h).
sast_test(test_cli LABEL e2e TIMEOUT 600 test_check_cli.cpp test_generate_cli.cpp test_plan_cli.cpp
          test_validate_cli.cpp test_bench_cli.cpp test_trajectory_cli.cpp
          test_hostile_cli.cpp ../support/hand_plan.cpp)
add_dependencies(test_cli sast_cli)
sast_uses_bench_db(test_cli)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
