# SPDX-License-Identifier: BSD-3-Clause
add_executable(sast_cli main.cpp bench.cpp check.cpp checks.cpp generate.cpp params.cpp plan.cpp terminal.cpp trajectory.cpp validate.cpp view.cpp)
set_target_properties(sast_cli PROPERTIES OUTPUT_NAME sast RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(sast_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(sast_cli PRIVATE ${SAST_WARNINGS})
target_link_libraries(sast_cli PRIVATE sast::sast CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
if(SAST_SANITIZE)
  target_link_libraries(sast_cli PRIVATE sast_sanitize_options)
endif()
install(TARGETS sast_cli)

# The man page sast(1), made by help2man from `sast --help` and `sast --version` (Debian:
# help2man; scripts/deps), so that it says what the built command does; none without help2man.
include(GNUInstallDirs)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(
    OUTPUT ${PROJECT_BINARY_DIR}/sast.1
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "plan robot-arm object rearrangement (Stable Arrangement Search Trees)"
            --output ${PROJECT_BINARY_DIR}/sast.1 $<TARGET_FILE:sast_cli>
    DEPENDS sast_cli
    COMMENT "The man page sast.1 (help2man)"
    VERBATIM)
  add_custom_target(sast_man ALL DEPENDS ${PROJECT_BINARY_DIR}/sast.1)
  install(FILES ${PROJECT_BINARY_DIR}/sast.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (Debian: help2man)")
endif()
