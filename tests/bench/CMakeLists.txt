# SPDX-License-Identifier: BSD-3-Clause
if(SAST_CXX_TESTS)
  sast_test(test_bench LABEL e2e TIMEOUT 600 test_bench_log.cpp)
  add_dependencies(test_bench sast_cli)  # the log test runs the built executable
  sast_uses_bench_db(test_bench)
endif()

# bench/plot (python3-matplotlib) on a tiny real benchmark's log; not in the sanitized tree,
# whose tests are the C++ ones (scripts/test runs this one in build/).
if(SAST_SANITIZE)
  return()
endif()
add_test(NAME bench_plot COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot.py)
set_tests_properties(bench_plot PROPERTIES
  LABELS e2e TIMEOUT 600
  ENVIRONMENT "SAST_EXECUTABLE=$<TARGET_FILE:sast_cli>;SAST_PLOT=${PROJECT_SOURCE_DIR}/bench/plot;PYTHONDONTWRITEBYTECODE=1")
