# SPDX-License-Identifier: BSD-3-Clause
# The built-in Panda, URDF arms, kinematics, the capsule model and grasps.
sast_module(robot SOURCES capsules.cpp chain.cpp grasps.cpp panda.cpp robot.cpp robot_hand.cpp
                          robot_ik.cpp robot_srdf.cpp robot_urdf.cpp
            DEPENDS core PUBLIC dart dart-utils-urdf)
