# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_problems test_generators.cpp test_generators_valid.cpp)
