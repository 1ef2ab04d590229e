# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_robot test_panda.cpp)
