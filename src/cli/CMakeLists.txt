# SPDX-License-Identifier: BSD-3-Clause
add_executable(sast_cli main.cpp bench.cpp check.cpp checks.cpp generate.cpp plan.cpp terminal.cpp trajectory.cpp validate.cpp view.cpp)
set_target_properties(sast_cli PROPERTIES OUTPUT_NAME sast RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(sast_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(sast_cli PRIVATE -Wall -Wextra)
target_link_libraries(sast_cli PRIVATE sast::sast CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
install(TARGETS sast_cli)
