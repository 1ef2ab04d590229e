// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sast {

/// One configuration of the arm: a value per planned joint (radians or metres), in
/// Robot::jointNames() order.
using JointVector = Eigen::VectorXd;

/// A joint-space path: waypoints whose straight-line interpolation is the motion.
using JointPath = std::vector<JointVector>;

}  // namespace sast
