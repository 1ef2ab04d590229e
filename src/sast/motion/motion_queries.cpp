// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>

#include "sast/core/error.h"
#include "sast/core/limits.h"
#include "sast/core/stopwatch.h"
#include "sast/motion/motion_planner.h"
#include "sast/motion/motion_planner_impl.h"
#include "sast/robot/capsules.h"

namespace sast {

using motion_detail::describe;
using motion_detail::fail;

namespace {

namespace ob = ompl::base;

// m and rad: a TRANSIT endpoint whose grasp (TCP in an object's frame) agrees with one of
// Robot::grasps within this is a grasp configuration (IK solutions agree within 1e-7).
constexpr double kAtGrasp = 1e-5;

// Number of equal steps from a to b so that no joint moves more than `step` in one.
int stepsBetween(const JointVector& a, const JointVector& b, double step) {
  return static_cast<int>(stepsUp((b - a).cwiseAbs().maxCoeff() / step));
}

JointPath reversed(JointPath path) {
  std::reverse(path.begin(), path.end());
  return path;
}

// `tail` appended to `head`, whose last waypoint is tail's first.
JointPath joined(JointPath head, const JointPath& tail) {
  head.insert(head.end(), tail.begin() + 1, tail.end());
  return head;
}

}  // namespace

double MotionPlanner::Impl::handRadius() const {
  const std::vector<std::string>& names = robot.handBodies();
  CapsuleModel hand(robot);
  hand.setFingers(robot.fingerPositions(robot.gripper().max_opening));
  std::vector<Capsule> caps;
  Pose body;
  const JointVector q = (robot.lowerLimits() + robot.upperLimits()) / 2;
  hand.pose(q, caps, body);
  const Eigen::Vector3d tcp = (body * robot.tcpOffset()).translation();
  double r = 0;
  for (std::size_t i = 0; i < caps.size(); ++i)
    if (std::count(names.begin(), names.end(),
                   hand.bodies()[static_cast<std::size_t>(hand.bodyOf(i))].name))
      r = std::max(r,
                   std::max((caps[i].a - tcp).norm(), (caps[i].b - tcp).norm()) + caps[i].radius);
  return r;
}

void MotionPlanner::Impl::hold(int o, const Pose& grasp) {
  scene.setHeld(o, grasp);
  held_radius = 0;
  if (o >= 0)
    held_radius = grasp.inverse().translation().norm() +
                  problem.objects()[static_cast<std::size_t>(o)].shape.halfExtents().norm();
}

void MotionPlanner::Impl::setFreePart(bool on) {
  const double clearance = on ? params.transfer_clearance : 0.0;
  scene.setHeldAllowance(!on);
  scene.setClearance(clearance);
  point_speeds.clear();
  if (clearance > 0)
    point_speeds = kinematics.pointSpeeds(robot.tcpOffset(), std::max(hand_radius, held_radius));
}

int MotionPlanner::Impl::checkSteps(const JointVector& a, const JointVector& b) const {
  int n = stepsBetween(a, b, params.resolution);
  if (point_speeds.empty()) return n;
  double travel = 0;
  for (std::size_t j = 0; j < point_speeds.size(); ++j)
    travel += std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]) *
              point_speeds[j];
  return std::max(n, static_cast<int>(stepsUp(travel / params.transfer_clearance)));
}

bool MotionPlanner::Impl::atGrasp(const Arrangement& a, const JointVector& q) {
  const Pose tcp = tcpPose(q);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Pose grasp = a[i].inverse() * tcp;
    for (const Pose& g : grasps[i])
      if (approxEqual(grasp, g, kAtGrasp)) return true;
  }
  return false;
}

std::optional<JointPath> MotionPlanner::Impl::query(const Arrangement& a, const JointVector& from,
                                                    const JointVector& to, bool lift,
                                                    MotionFailure* why,
                                                    const ob::PlannerTerminationCondition& stop) {
  const Stopwatch watch(motion_time);
  ++plans;
  if (stop) return fail(why, MotionStatus::Stopped, "stopped before the query");
  for (const JointVector* q : {&from, &to})
    if (q->size() != static_cast<Eigen::Index>(robot.dof()))
      throw InputError("motion query: configuration has " + std::to_string(q->size()) +
                       " values for " + std::to_string(robot.dof()) + " joints");
  if (!robot.withinLimits(from))
    return fail(why, MotionStatus::OutOfLimits,
                "start " + describe(from) + " is outside the joint limits");
  if (!robot.withinLimits(to))
    return fail(why, MotionStatus::OutOfLimits,
                "goal " + describe(to) + " is outside the joint limits");
  std::string pair;
  if (!scene.valid(from, &pair))
    return fail(why, MotionStatus::StartInCollision, "start configuration collides: " + pair);
  if (!scene.valid(to, &pair))
    return fail(why, MotionStatus::GoalInCollision, "goal configuration collides: " + pair);

  std::optional<JointPath> head = JointPath{from}, tail = JointPath{to};
  const bool clear = lift ? params.lift_distance > 0 : params.approach_distance > 0;
  if (clear && lift) {
    head = liftSegment(from, true, why);
    if (head) tail = liftSegment(to, false, why);
  } else if (clear) {
    if (atGrasp(a, from)) head = retreatSegment(from, false, why);
    if (head && atGrasp(a, to)) tail = retreatSegment(to, true, why);
  }
  if (!head || !tail) return std::nullopt;
  // The free part, after a lift or a retreat, is planned with the held object at full size and
  // the hand and the held object at a clearance from the other objects: TRANSFER's is clear of
  // its supports there, TRANSIT's of the object it leaves or approaches. clearAtEnd has checked
  // the far end of each straight segment; an end without one (q_start) is in the free part too.
  if (clear) {
    setFreePart(true);
    for (const bool start : {true, false}) {
      const JointPath& end = start ? *head : *tail;
      if (end.size() == 1 && !scene.valid(end.back(), &pair)) {
        setFreePart(false);
        return fail(why, start ? MotionStatus::StartInCollision : MotionStatus::GoalInCollision,
                    std::string(start ? "start" : "goal") +
                        " of the free part within the transfer clearance: " + pair);
      }
    }
  }
  std::optional<JointPath> middle =
      plan(head->back(), tail->back(), lift ? params.transfer_timeout : params.transit_timeout, why,
           stop);
  setFreePart(false);
  if (!middle) return std::nullopt;
  return joined(joined(std::move(*head), *middle), reversed(std::move(*tail)));
}

JointPath MotionPlanner::Impl::densify(const JointPath& path) const {
  JointPath out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int n = stepsBetween(path[k - 1], path[k], params.waypoint_step);
    for (int i = 1; i <= n; ++i) out.push_back(path[k - 1] + (path[k] - path[k - 1]) * i / n);
  }
  return out;
}

bool MotionPlanner::Impl::pathValid(const JointPath& path, std::string* why) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const JointVector& a = path[k - 1];
    const JointVector& b = path[k];
    const int n = checkSteps(a, b);
    for (int i = 1; i <= n; ++i)
      if (!scene.valid(a + (b - a) * i / n, why)) return false;
  }
  return true;
}

std::optional<JointPath> MotionPlanner::transit(const Arrangement& a, const JointVector& from,
                                                const JointVector& to, MotionFailure* why,
                                                const ob::PlannerTerminationCondition& stop) {
  impl_->scene.setArrangement(a);
  impl_->hold(-1);
  return impl_->query(a, from, to, false, why, stop);
}

std::optional<JointPath> MotionPlanner::transfer(const Arrangement& a, int o, const Pose& grasp,
                                                 const JointVector& from, const JointVector& to,
                                                 MotionFailure* why,
                                                 const ob::PlannerTerminationCondition& stop) {
  impl_->scene.setArrangement(a);
  impl_->hold(o, grasp);
  return impl_->query(a, from, to, true, why, stop);
}

}  // namespace sast
