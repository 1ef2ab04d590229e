# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_io test_problem_io.cpp test_plan_io.cpp test_file_io.cpp)
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)
# The HTML replay's tests, of the module sast::viewer (its files are in src/sast/io).
sast_test(test_viewer test_html_view.cpp)
target_link_libraries(test_viewer PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(test_viewer sast_cli)  # the html view test runs the built executable
