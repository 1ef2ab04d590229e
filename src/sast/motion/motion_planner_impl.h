// SPDX-License-Identifier: BSD-3-Clause
// MotionPlanner's state and the helpers its parts share. Internal to the motion module: the
// OMPL plumbing (motion_planner.cpp), the straight segments (straight_segments.cpp),
// SampleGraspConfs (grasp_confs.cpp) and the TRANSIT/TRANSFER queries (motion_queries.cpp).
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sast/motion/motion_planner.h"
#include "sast/robot/capsules.h"

namespace ompl {
namespace base {
class SpaceInformation;
}  // namespace base
namespace geometric {
class PathSimplifier;
class RRTConnect;
}  // namespace geometric
}  // namespace ompl

namespace sast {
namespace motion_detail {

/// Sets *why (when given) to the failure; nullopt.
std::nullopt_t fail(MotionFailure* why, MotionStatus status, std::string reason);

/// fail() with StraightInfeasible, the segment and its cause.
std::nullopt_t failStraight(MotionFailure* why, StraightSegment segment, StraightCause cause,
                            std::string reason);

/// q as "[q0, q1, ...]", for the reasons of failures.
std::string describe(const JointVector& q);

}  // namespace motion_detail

struct MotionPlanner::Impl {
  struct Checker;    // OMPL's view of the collision scene
  struct Validator;  // OMPL's check of a straight motion

  // motion_planner.cpp: the OMPL plumbing.
  Impl(const Problem& p, MotionParams mp, std::uint64_t seed);

  void reseed(std::uint64_t s);

  // RRTConnect from `from` to `to` (both valid) in the current scene: tries the straight
  // segment first, then plans, shortcuts, densifies and re-checks the result.
  std::optional<JointPath> plan(const JointVector& from, const JointVector& to, double timeout,
                                MotionFailure* why,
                                const ompl::base::PlannerTerminationCondition& stop);

  // motion_queries.cpp: the scene of a query, its checks and TRANSIT/TRANSFER.

  // The farthest any point of the capsules of the hand's bodies (Robot::handBodies(), the
  // fingers open) is from the TCP (m).
  double handRadius() const;

  // Attaches o to the TCP at `grasp` (-1: the empty hand), as CollisionScene::setHeld.
  void hold(int o, const Pose& grasp = Pose::Identity());

  // The free part (`on`) of a TRANSFER (between its lift and descent) or of a TRANSIT (between
  // its retreat and approach), or their straight segments: the hand and the held object, if any,
  // at least transfer_clearance from the other objects, the held object where it is, and the
  // states checked along a motion close enough that none of their points moves more than
  // transfer_clearance from one to the next (docs/motion.md); else the held object's
  // resting-contact allowance, no clearance.
  void setFreePart(bool on);

  // Number of equal steps a motion from a to b is checked in: no joint moves more than
  // `resolution` in one, and in a free part no point of the hand or the held object moves more
  // than transfer_clearance (the bound of CapsuleModel::pointSpeeds).
  int checkSteps(const JointVector& a, const JointVector& b) const;

  // True when the TCP at q is at one of the grasps of an object of `a`.
  bool atGrasp(const Arrangement& a, const JointVector& q);

  // The endpoints' checks, then the straight segments at both ends (`lift`: TRANSFER's lift
  // and descent, else TRANSIT's retreat and approach at the endpoints that are grasp
  // configurations of `a`), then plan() between them.
  std::optional<JointPath> query(const Arrangement& a, const JointVector& from,
                                 const JointVector& to, bool lift, MotionFailure* why,
                                 const ompl::base::PlannerTerminationCondition& stop);

  // Waypoints every waypoint_step along the given ones.
  JointPath densify(const JointPath& path) const;

  // Every segment checked as a reader of the path would: from its start, states at most
  // `resolution` apart, its end included.
  bool pathValid(const JointPath& path, std::string* why);

  // straight_segments.cpp: the straight approach, retreat, lift and descent.

  // The TCP's world pose at q (the robot's forward kinematics without a skeleton update).
  Pose tcpPose(const JointVector& q) const { return kinematics.tcpPose(q, robot.tcpOffset()); }

  // The TCP's 6D error (angular; linear, world frame) from `tcp` to `target`.
  static Eigen::Matrix<double, 6, 1> tcpError(const Pose& tcp, const Pose& target);

  // IK near `seed`: damped least squares on the TCP's world Jacobian, from seed to `target`; in
  // the first iteration a redundant arm also moves in the Jacobian's null space towards the
  // middle of its joint ranges (the TCP keeps its pose to first order), away from the limits a
  // straight segment would run into; the later iterations converge onto the target.
  std::optional<JointVector> localIk(const JointVector& seed, const Pose& target);

  // The TCP's deviation at q from the line through `origin` along `offset` (m) and from
  // origin's orientation (rad), whichever is larger.
  double deviation(const JointVector& q, const Pose& origin, const Eigen::Vector3d& offset);

  // The straight segment (Cartesian, docs/motion.md) that moves the TCP from its pose at `q0` by
  // `offset` (world frame), orientation fixed: waypoints every straight_step of travel, each
  // found by local IK from the one before, within the joint limits, no joint changing by more
  // than waypoint_step between two (no IK branch jump), the TCP within straight_tolerance of the
  // line at every waypoint and midway between two, collision-free in the current scene.
  std::optional<JointPath> straight(const JointVector& q0, const Eigen::Vector3d& offset,
                                    StraightSegment segment, MotionFailure* why);

  // A straight segment (or its failure) whose far end, where a free part starts or ends, must
  // also keep the clearance (`where`: "after the lift").
  std::optional<JointPath> clearAtEnd(std::optional<JointPath> path, StraightSegment segment,
                                      const std::string& where, MotionFailure* why);

  // TRANSFER's straight lift from q (`lift`) or, reversed, its descent onto q, holding the
  // object as the scene is set; then the held object at full size at the top (TRANSFER's free
  // part starts and ends there).
  std::optional<JointPath> liftSegment(const JointVector& q, bool lift, MotionFailure* why);

  // TRANSIT's straight retreat from grasp configuration q or, reversed (`approach`), its
  // approach to q: back along the TCP's approach axis (its -z), in the scene as set; then the
  // hand at the clearance at its far end (TRANSIT's free part starts and ends there).
  std::optional<JointPath> retreatSegment(const JointVector& q, bool approach, MotionFailure* why);

  // grasp_confs.cpp: SampleGraspConfs (MotionPlanner::sampleGraspConfs).

  // The straight segments a plan executes at grasp configuration q of object o held with
  // `grasp`, as query() plans them: with the empty hand in `free_in` (o at its pose there), the
  // approach (`pick`) or the retreat; holding o in the scene of `held_in`, the lift or the
  // descent. Leaves the scene holding o in `held_in`.
  bool graspEndsFeasible(const Arrangement& held_in, const Arrangement& free_in, int o,
                         const Pose& grasp, const JointVector& q, bool pick, MotionFailure* why);

  // Grasps of o ordered so that the likely ones come first, for the object at `pick` and at
  // `place`: grasps whose hand stays above the object's lowest point at both poses (else it
  // would reach into the object's support), then the more nearly top-down the approach at the
  // worse of the two poses; ties in a random order.
  std::vector<Pose> rankedGrasps(int o, const Pose& pick, const Pose& place, std::mt19937_64& rng);

  Problem problem;
  MotionParams params;
  Robot robot;
  CollisionScene scene;
  CapsuleModel kinematics;  // the robot's forward kinematics and TCP Jacobian
  std::shared_ptr<ompl::base::SpaceInformation> si;
  std::shared_ptr<ompl::geometric::RRTConnect> rrt;
  std::shared_ptr<ompl::geometric::PathSimplifier> simplifier;
  std::vector<std::vector<Pose>> grasps;  // Robot::grasps of each object
  double hand_radius = 0;                 // m: handRadius()
  double held_radius = 0;                 // m: the held object's farthest point from the TCP
  std::vector<double> point_speeds;       // TRANSFER's free part: CapsuleModel::pointSpeeds
  std::uint64_t seed = 1;
  std::uint32_t samplers = 0;  // samplers allocated since the last reseed
  std::size_t plans = 0;
  double motion_time = 0;  // s in query()
  double grasp_time = 0;   // s in sampleGraspConfs()
};

}  // namespace sast
