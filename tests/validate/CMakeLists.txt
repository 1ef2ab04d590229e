# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_validate test_scene.cpp test_timing.cpp test_validator.cpp ../support/hand_plan.cpp)
