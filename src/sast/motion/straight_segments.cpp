// SPDX-License-Identifier: BSD-3-Clause
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "sast/core/limits.h"
#include "sast/motion/motion_planner.h"
#include "sast/motion/motion_planner_impl.h"

namespace sast {

using motion_detail::describe;
using motion_detail::failStraight;

namespace {

// Local IK along straight segments: iterations, convergence (m and rad), damping (squared).
constexpr int kLocalIkIterations = 20;
constexpr double kLocalIkTolerance = 1e-7;
constexpr double kLocalIkDamping = 1e-6;
// Gain of the null-space motion towards the middle of the joint ranges, per iteration.
constexpr double kLimitAvoidance = 0.1;

}  // namespace

Eigen::Matrix<double, 6, 1> MotionPlanner::Impl::tcpError(const Pose& tcp, const Pose& target) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd turn(target.linear() * tcp.linear().transpose());
  e.head<3>() = turn.axis() * turn.angle();
  e.tail<3>() = target.translation() - tcp.translation();
  return e;
}

std::optional<JointVector> MotionPlanner::Impl::localIk(const JointVector& seed,
                                                        const Pose& target) {
  const auto n = static_cast<Eigen::Index>(robot.dof());
  const JointVector middle = (robot.lowerLimits() + robot.upperLimits()) / 2;
  const JointVector half = (robot.upperLimits() - robot.lowerLimits()) / 2;
  JointVector q = seed;
  for (int iteration = 0; iteration < kLocalIkIterations; ++iteration) {
    Pose tcp;
    const Eigen::MatrixXd j = kinematics.tcpJacobian(q, robot.tcpOffset(), tcp);
    const Eigen::Matrix<double, 6, 1> e = tcpError(tcp, target);
    if (e.head<3>().norm() < kLocalIkTolerance && e.tail<3>().norm() < kLocalIkTolerance) return q;
    const Eigen::MatrixXd pinv =
        j.transpose() *
        (j * j.transpose() + kLocalIkDamping * Eigen::Matrix<double, 6, 6>::Identity()).inverse();
    q += pinv * e;
    if (iteration == 0)
      q += (Eigen::MatrixXd::Identity(n, n) - pinv * j) *
           (-kLimitAvoidance * (seed - middle).cwiseQuotient(half.cwiseProduct(half)));
  }
  return std::nullopt;
}

double MotionPlanner::Impl::deviation(const JointVector& q, const Pose& origin,
                                      const Eigen::Vector3d& offset) {
  const Pose tcp = tcpPose(q);
  const Eigen::Vector3d d = tcp.translation() - origin.translation();
  const Eigen::Vector3d u = offset.normalized();
  const double off_line = (d - d.dot(u) * u).norm();
  const double turned = Eigen::AngleAxisd(tcp.linear() * origin.linear().transpose()).angle();
  return std::max(off_line, turned);
}

std::optional<JointPath> MotionPlanner::Impl::straight(const JointVector& q0,
                                                       const Eigen::Vector3d& offset,
                                                       StraightSegment segment,
                                                       MotionFailure* why) {
  const char* what = straightSegmentName(segment);
  const auto failed = [&](StraightCause cause, std::string reason) {
    return failStraight(why, segment, cause, std::move(reason));
  };
  const Pose origin = tcpPose(q0);
  const int n = static_cast<int>(stepsUp(offset.norm() / params.straight_step - 1e-9));
  JointPath path{q0};
  for (int i = 1; i <= n; ++i) {
    Pose target = origin;
    target.translation() += offset * i / n;
    const std::optional<JointVector> q = localIk(path.back(), target);
    const std::string at = std::string(what) + " at " + std::to_string(offset.norm() * i / n) +
                           " m of " + std::to_string(offset.norm()) + " m";
    if (!q) return failed(StraightCause::NoIk, "no IK along the " + at);
    if (!robot.withinLimits(*q)) {
      Eigen::Index joint = 0;
      (q->cwiseMax(robot.lowerLimits()).cwiseMin(robot.upperLimits()) - *q)
          .cwiseAbs()
          .maxCoeff(&joint);
      return failed(StraightCause::JointLimits,
                    "the " + at + " takes " + robot.jointNames()[static_cast<std::size_t>(joint)] +
                        " out of its limits: " + describe(*q));
    }
    if ((*q - path.back()).cwiseAbs().maxCoeff() > params.waypoint_step)
      return failed(StraightCause::IkJump, "IK jumps along the " + at);
    if (deviation(0.5 * (*q + path.back()), origin, offset) > params.straight_tolerance)
      return failed(StraightCause::OffTheLine, "the TCP leaves the line along the " + at);
    path.push_back(*q);
  }
  std::string pair;
  if (!pathValid(path, &pair))
    return failed(StraightCause::Collision, std::string("the ") + what + " collides: " + pair);
  return path;
}

std::optional<JointPath> MotionPlanner::Impl::clearAtEnd(std::optional<JointPath> path,
                                                         StraightSegment segment,
                                                         const std::string& where,
                                                         MotionFailure* why) {
  if (!path) return std::nullopt;
  std::string pair;
  setFreePart(true);
  const bool clear = scene.valid(path->back(), &pair);
  setFreePart(false);
  if (!clear)
    return failStraight(why, segment, StraightCause::Collision,
                        where + " the hand or the held object collides or is within the " +
                            "transfer clearance: " + pair);
  return path;
}

std::optional<JointPath> MotionPlanner::Impl::liftSegment(const JointVector& q, bool lift,
                                                          MotionFailure* why) {
  const StraightSegment segment = lift ? StraightSegment::Lift : StraightSegment::Descent;
  return clearAtEnd(straight(q, Eigen::Vector3d::UnitZ() * params.lift_distance, segment, why),
                    segment, lift ? "after the lift" : "before the descent", why);
}

std::optional<JointPath> MotionPlanner::Impl::retreatSegment(const JointVector& q, bool approach,
                                                             MotionFailure* why) {
  const StraightSegment segment = approach ? StraightSegment::Approach : StraightSegment::Retreat;
  return clearAtEnd(
      straight(q, -params.approach_distance * tcpPose(q).linear().col(2), segment, why), segment,
      approach ? "before the approach" : "after the retreat", why);
}

}  // namespace sast
