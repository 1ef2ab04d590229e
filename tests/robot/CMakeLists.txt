# SPDX-License-Identifier: BSD-3-Clause
sast_test(test_robot test_capsules.cpp test_panda.cpp test_urdf_robot.cpp test_urdf_arms.cpp
          test_urdf_hostile.cpp
          test_grasps.cpp)
