// SPDX-License-Identifier: BSD-3-Clause
// The test arms of tests/data (mesh links, package:// URIs, prismatic fingers), shared by the
// robot tests and bench/bench_ik. Needs SAST_TEST_DATA (the tests/data folder).
#pragma once

#include <string>

#include "sast/core/error.h"
#include "sast/robot/robot.h"

namespace sast::test {

/// The Panda-like 7-DOF arm of tests/data/panda_like_description, with its SRDF.
inline RobotSpec pandaLikeSpec() {
  const std::string data = SAST_TEST_DATA;
  RobotSpec spec;
  spec.urdf = data + "/panda_like_description/urdf/panda_like.urdf";
  for (int i = 1; i <= 7; ++i) spec.arm_joints.push_back("panda_joint" + std::to_string(i));
  spec.tcp_link = "panda_grasptarget";
  spec.srdf = data + "/panda_like_description/srdf/panda_like.srdf";
  return spec;
}

/// The 6-DOF arm of tests/data/arm6_description with mesh links.
inline RobotSpec arm6MeshSpec() {
  const std::string data = SAST_TEST_DATA;
  RobotSpec spec;
  spec.urdf = data + "/arm6_description/urdf/arm6_mesh.urdf";
  spec.arm_joints = {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};
  spec.tcp_link = "tcp";
  return spec;
}

/// The message of the InputError that building a robot from `spec` throws ("" if none).
inline std::string robotLoadError(const RobotSpec& spec) {
  try {
    Robot robot(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sast::test
