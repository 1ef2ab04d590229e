# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_planner test_tree.cpp test_sampler.cpp test_parameters.cpp test_search.cpp)
sast_test(test_sast LABEL e2e TIMEOUT 600 test_sast.cpp)
sast_test(test_simplify LABEL e2e TIMEOUT 600 test_simplify.cpp ../support/hand_plan.cpp)
sast_test(test_urdf_swap LABEL e2e TIMEOUT 900 test_urdf_swap.cpp)
