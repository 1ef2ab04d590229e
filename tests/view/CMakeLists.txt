# SPDX-License-Identifier: BSD-3-Clause
# The replay in a real browser: Debian's headless Chromium driven by playwright-core (web/).
find_program(CHROMIUM_EXECUTABLE chromium PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CHROMIUM_EXECUTABLE OR NOT EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/playwright-core)
  message(FATAL_ERROR "the browser tests need /usr/bin/chromium and web/node_modules/playwright-core: "
                      "run scripts/deps, or configure with -DSAST_BROWSER_TESTS=OFF")
endif()
set(SAST_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/tests/data)
function(sast_browser_test name)
  add_test(NAME ${name}
    COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
      --sast $<TARGET_FILE:sast_cli> --web ${PROJECT_SOURCE_DIR}/web
      --out ${CMAKE_CURRENT_BINARY_DIR}/${name} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS browser TIMEOUT 300)
endfunction()
sast_browser_test(view_browser_problem --problem ${SAST_TEST_DATA_DIR}/two_cubes.yaml)
sast_browser_test(view_browser_plan --problem ${SAST_TEST_DATA_DIR}/two_cubes.yaml
                                    --plan ${SAST_TEST_DATA_DIR}/two_cubes_plan.json)
# A real plan (`sast plan tests/data/planner/swap2.yaml --seed 1 --threads 1`), timed.
sast_browser_test(view_browser_timed_plan --problem ${SAST_TEST_DATA_DIR}/planner/swap2.yaml
                                          --plan ${SAST_TEST_DATA_DIR}/swap2_timed_plan.json
                                          --timed 1)
