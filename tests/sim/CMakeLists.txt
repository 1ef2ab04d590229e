# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_sim test_simulator.cpp test_shapes.cpp)
