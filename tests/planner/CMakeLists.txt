# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_planner test_tree.cpp test_sampler.cpp test_sast.cpp)
sast_test(test_plan_cli test_plan_cli.cpp)
sast_test(test_simplify test_simplify.cpp ../validate/hand_plan.cpp)
foreach(t test_planner test_simplify)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
