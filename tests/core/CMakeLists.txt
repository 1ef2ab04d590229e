# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_core test_log.cpp test_params.cpp test_pose.cpp test_symmetry.cpp)
