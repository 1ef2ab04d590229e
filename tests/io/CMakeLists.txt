# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_io test_plan_io.cpp)
target_link_libraries(test_io PRIVATE nlohmann_json::nlohmann_json)
