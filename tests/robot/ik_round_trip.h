// SPDX-License-Identifier: BSD-3-Clause
// Shared check of the robot tests: FK(IK(T)) = T on poses reached by random in-limit joints.
#pragma once

#include <gtest/gtest.h>

#include "sast/robot/robot.h"

namespace sast {

/// Runs `trials` IK queries on FK of uniformly random in-limit configurations; expects every
/// returned solution within limits and reaching its target to 1e-6 m and 1e-6 rad, at most
/// max_solutions each. Returns how many queries had a solution.
inline int ikRoundTrip(Robot& robot, std::mt19937_64& rng, int trials, int max_solutions) {
  int solved = 0;
  for (int t = 0; t < trials; ++t) {
    JointVector q(robot.dof());
    for (std::size_t i = 0; i < robot.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    const Pose target = robot.tcpPose(q);
    const auto solutions = robot.inverseKinematics(target, rng, max_solutions);
    if (!solutions.empty()) ++solved;
    EXPECT_LE(solutions.size(), static_cast<std::size_t>(max_solutions));
    for (const auto& s : solutions) {
      EXPECT_TRUE(robot.withinLimits(s));
      const Pose reached = robot.tcpPose(s);
      EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6);
      EXPECT_LT(rotationAngle(reached, target), 1e-6);
    }
  }
  return solved;
}

}  // namespace sast
