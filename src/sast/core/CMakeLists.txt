# SPDX-License-Identifier: BSD-3-Clause
# The data types: Pose, Arrangement, Problem, Plan.
sast_module(core SOURCES error.cpp pose.cpp problem.cpp symmetry.cpp PUBLIC Eigen3::Eigen)
target_compile_definitions(sast_core PUBLIC SAST_VERSION="${PROJECT_VERSION}")
