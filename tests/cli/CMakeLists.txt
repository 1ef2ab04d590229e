# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_cli test_check_cli.cpp)
add_dependencies(test_cli sast_cli)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
