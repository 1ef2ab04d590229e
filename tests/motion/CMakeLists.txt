# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_motion test_collision_scene.cpp test_motion_planner.cpp)
