# SPDX-License-Identifier: BSD-3-Clause
include(GoogleTest)

# sast_test(NAME SOURCES...): one GoogleTest executable, its tests registered with CTest.
function(sast_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sast::sast GTest::gtest_main)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    SAST_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    SAST_EXECUTABLE="$<TARGET_FILE:sast_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(problems)
add_subdirectory(robot)
add_subdirectory(view)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(validate)
add_subdirectory(motion)
add_subdirectory(planner)
