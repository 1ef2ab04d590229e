# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_problems test_generators.cpp test_generators_valid.cpp test_generate_cli.cpp)
add_dependencies(test_problems sast_cli)  # the CLI test runs the built executable
target_include_directories(test_problems PRIVATE ${PROJECT_SOURCE_DIR}/tests)
