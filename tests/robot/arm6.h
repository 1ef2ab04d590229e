// SPDX-License-Identifier: BSD-3-Clause
// The URDF test arm of tests/data/arm6.urdf as a robot spec (6 revolute joints, a tool flange).
#pragma once

#include <string>

#include "sast/core/problem.h"

namespace sast {

inline RobotSpec arm6() {
  RobotSpec spec;
  spec.urdf = std::string(SAST_TEST_DATA) + "/arm6.urdf";
  spec.arm_joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  spec.tcp_link = "tool0";
  spec.tcp_offset = poseFromXyzRpy({0, 0, 0.05}, {0, 0, 0});
  spec.gripper = GripperSpec{0.06, 0.03};
  return spec;
}

}  // namespace sast
