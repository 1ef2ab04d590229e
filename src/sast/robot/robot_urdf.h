// SPDX-License-Identifier: BSD-3-Clause
// A URDF arm's skeleton: loading it (package:// URIs resolved as ROS users expect) and checking
// the robot spec against it. Internal to the robot module (Robot's constructor).
#pragma once

#include <dart/dynamics/Skeleton.hpp>

#include "sast/robot/robot.h"

namespace sast {
namespace robot_detail {

/// Loads spec.urdf through DART's URDF loader with a fixed root, placed at spec.base; throws
/// InputError when the file cannot be read or loaded, or a package:// URI does not resolve.
dart::dynamics::SkeletonPtr loadUrdf(const RobotSpec& spec);

/// Checks spec.tcp_link and spec.arm_joints against the loaded skeleton: the link exists, the
/// joints are not empty, each exists, has one DOF and is listed once; throws InputError naming
/// the URDF and the spec's key otherwise.
void checkUrdfArm(const dart::dynamics::Skeleton& skel, const RobotSpec& spec);

}  // namespace robot_detail
}  // namespace sast
