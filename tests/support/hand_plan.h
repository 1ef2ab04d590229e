// SPDX-License-Identifier: BSD-3-Clause
// A valid plan built by hand, for tests of the validator: IK at poses above and at the objects,
// straight joint-space segments between them.
#pragma once

#include <random>

#include "sast/core/plan.h"
#include "sast/core/problem.h"
#include "sast/robot/robot.h"

namespace sast::test {

/// Straight joint-space segments through `via`, with waypoints at most `max_step` apart.
JointPath densify(const std::vector<JointVector>& via, double max_step);

/// The IK solution for `tcp` closest (max joint difference) to `near`; fails the test if none.
JointVector ikNear(Robot& robot, const Pose& tcp, const JointVector& near, std::mt19937_64& rng);

/// A top-down grasp of `shape` (TCP approach along the object's -z).
Pose topDownGrasp(const Robot& robot, const Shape& shape);

/// `pose` raised by `dz` along the world z axis.
Pose raised(const Pose& pose, double dz);

/// A plan through `arrangements` (arrangement 0 the start), each step moving the one object
/// that changes: from above the last place to `clearance` above the object, down, up, over,
/// down to its new pose; waypoints at most
/// `max_step` apart.
Plan handPlan(const Problem& problem, const std::vector<Arrangement>& arrangements,
              double clearance = 0.15, double max_step = 0.1);

}  // namespace sast::test
