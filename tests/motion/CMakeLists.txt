# SPDX-License-Identifier: BSD-3-Clause
if(SAST_CXX_TESTS)
  sast_test(test_motion test_capsule_scene.cpp test_collision_scene.cpp test_motion_planner.cpp
            test_pick_place.cpp test_straight_segments.cpp test_trajectory.cpp
            test_transfer_clearance.cpp test_urdf_motion.cpp
            ../support/hand_plan.cpp)
endif()
