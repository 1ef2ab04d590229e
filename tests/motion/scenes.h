// SPDX-License-Identifier: BSD-3-Clause
// Scenes shared by the motion tests and the motion benchmark: the Panda at the origin, a table
// whose top is z = 0, and 5 cm cubes.
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"

namespace sast::test {

constexpr double kCube = 0.05;

/// The defaults with generous time limits: a query that plans in tens of milliseconds must not
/// fail on a loaded machine (a fixed seed gives the same path whenever RRTConnect finishes).
inline MotionParams generous() {
  MotionParams params;
  params.transit_timeout = params.transfer_timeout = 10.0;
  return params;
}

/// The Panda's usual ready configuration.
inline std::vector<double> pandaReady() { return {0, -0.785, 0, -2.356, 0, 1.571, 0.785}; }

inline Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

/// A cube resting on the table (level 0) or on `level` cubes below it.
inline Pose cubeAt(double x, double y, int level = 0) {
  return at(x, y, kCube / 2 + level * kCube);
}

/// The Panda, a table and one cube per pose (named c0, c1, ...), start = goal = `cubes`.
inline Problem cubeProblem(const std::vector<Pose>& cubes) {
  Problem::Data d;
  d.name = "motion-test";
  d.robot.model = "panda";
  d.robot.start = pandaReady();
  d.obstacles.push_back({"table", Shape::box({1.0, 1.2, 0.1}), at(0.5, 0, -0.05)});
  for (std::size_t i = 0; i < cubes.size(); ++i)
    d.objects.push_back(
        {"c" + std::to_string(i), Shape::box(Eigen::Vector3d::Constant(kCube)), 0.1});
  d.start = cubes;
  d.goal = cubes;
  return Problem(d);
}

inline JointVector startOf(const Problem& p) {
  return Eigen::Map<const JointVector>(p.robot().start.data(), p.robot().start.size());
}

/// A TCP pose pointing straight down (approach -z) at (x, y, z); the fingers close along world y
/// turned by `yaw` about z.
inline Pose topDown(double x, double y, double z, double yaw = 0) {
  Pose p = at(x, y, z);
  p.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return p;
}

/// The first IK solution of `tcp` that is valid in the planner's scene as currently set.
inline std::optional<JointVector> validIk(MotionPlanner& planner, const Pose& tcp,
                                          std::mt19937_64& rng) {
  for (const JointVector& q : planner.robot().inverseKinematics(tcp, rng, 16))
    if (planner.scene().valid(q)) return q;
  return std::nullopt;
}

}  // namespace sast::test
