# SPDX-License-Identifier: BSD-3-Clause
target_sources(sast PRIVATE pose.cpp problem.cpp problem_io.cpp)
