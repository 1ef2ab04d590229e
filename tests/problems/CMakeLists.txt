# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_problems TIMEOUT 600 test_generators.cpp test_generators_valid.cpp)
