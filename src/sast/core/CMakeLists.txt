# SPDX-License-Identifier: BSD-3-Clause
# The data types: Pose, Arrangement, Problem, Plan, timed trajectories; the log.
sast_module(core SOURCES error.cpp log.cpp pose.cpp problem.cpp symmetry.cpp trajectory.cpp
            PUBLIC Eigen3::Eigen PRIVATE spdlog::spdlog)
target_compile_definitions(sast_core PUBLIC SAST_VERSION="${PROJECT_VERSION}")
