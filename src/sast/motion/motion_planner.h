// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sast/core/joints.h"
#include "sast/core/limits.h"
#include "sast/core/params.h"
#include "sast/core/pose.h"
#include "sast/core/problem.h"
#include "sast/motion/collision_scene.h"
#include "sast/robot/robot.h"

namespace sast {

/// Sampled grasp configurations (Alg. 3 SampleGraspConfs): one grasp, IK at both object poses.
struct GraspConfs {
  Pose grasp;         ///< TCP pose in the object's frame
  JointVector pick;   ///< grasps the object at its current pose
  JointVector place;  ///< grasps the object at its target pose
};

/// Parameters of the motion planner (docs/motion.md). Each field is described (unit, range,
/// meaning) once, in Described<MotionParams> below.
struct MotionParams {
  double transit_timeout = 1.0;
  double transfer_timeout = 1.0;
  double resolution = 0.01;
  double waypoint_step = 0.1;
  double held_tolerance = 0.002;
  double transfer_clearance = 0.004;
  double approach_distance = 0.06;
  double lift_distance = 0.06;
  double straight_step = 0.005;
  double straight_tolerance = 0.001;
  int grasp_attempts = 20;
  int ik_solutions = 8;
  RobotParams robot;
  bool shortcut = true;
  CollisionModel collision_model = CollisionModel::Capsules;
};

template <>
struct ParamChoices<CollisionModel> {
  static constexpr std::pair<CollisionModel, const char*> values[] = {
      {CollisionModel::Capsules, "capsules"}, {CollisionModel::Exact, "exact"}};
};

template <>
struct Described<MotionParams> {
  static constexpr const char* name = "MotionParams";
  template <class V>
  static void fields(V& v) {
    using P = MotionParams;
    v(&P::transit_timeout,
      ParamInfo("transit_timeout", "s", 0, 3600, "RRTConnect's time per TRANSIT query"));
    v(&P::transfer_timeout,
      ParamInfo("transfer_timeout", "s", 0, 3600, "RRTConnect's time per TRANSFER query"));
    v(&P::resolution, ParamInfo("resolution", "rad", 1e-4, 1,
                                "largest change of any joint between two states checked along a "
                                "motion"));
    v(&P::waypoint_step, ParamInfo("waypoint_step", "rad", 1e-3, 10,
                                   "largest change of any joint between two consecutive "
                                   "returned waypoints"));
    // Resting contact with its support; the object's sides get no allowance.
    v(&P::held_tolerance,
      ParamInfo("held_tolerance", "m", 0, 0.05,
                "how deep the held object may sink vertically into the body below it along "
                "TRANSFER's lift and descent"));
    // In the free parts of TRANSFER (between the lift and the descent) and of TRANSIT (between
    // the retreat and the approach) the hand and the held object stay at least this far from
    // every other object at every checked state, and the states are checked close enough that no
    // point of them moves more than this from one to the next, so that at least half of it is
    // kept everywhere (docs/motion.md). TRANSFER's needs lift_distance > 0 (without a lift the
    // whole TRANSFER touches its supports), TRANSIT's approach_distance > 0 (without an approach
    // the fingers reach the object in the free part). Below 1e-4 m the checks would not end.
    v(&P::transfer_clearance,
      ParamInfo("transfer_clearance", "m", 1e-4, 0.1,
                "distance the hand and the held object keep from the other objects in the free "
                "parts of TRANSIT and TRANSFER; 0: none (they may graze)")
          .orZero());
    v(&P::approach_distance,
      ParamInfo("approach_distance", "m", 0, 0.5,
                "TRANSIT's straight approach to and retreat from a grasp, along the TCP's "
                "approach axis (z); 0: none"));
    // Along world +z for every grasp (a side grasp too: the object leaves its support without
    // sliding).
    v(&P::lift_distance, ParamInfo("lift_distance", "m", 0, 0.5,
                                   "TRANSFER's straight lift from the pick and descent onto the "
                                   "place; 0: none"));
    v(&P::straight_step, ParamInfo("straight_step", "m", 1e-4, 0.1,
                                   "TCP travel between consecutive waypoints (IK solutions) of a "
                                   "straight segment"));
    v(&P::straight_tolerance,
      ParamInfo("straight_tolerance", "m and rad", 1e-6, 0.1,
                "largest deviation of the TCP from a straight segment's line and orientation, "
                "at its waypoints and midway between them"));
    v(&P::grasp_attempts,
      ParamInfo("grasp_attempts", "", 1, 10000,
                "grasps tried by SampleGraspConfs (best ranked first) before giving up"));
    v(&P::ik_solutions,
      ParamInfo("ik_solutions", "", 1, 1000, "IK solutions asked for per object pose"));
    v(&P::robot, ParamInfo("robot", "the robot's IK and grasp tuning (RobotParams)"));
    v(&P::shortcut, ParamInfo("shortcut", "shortcut RRTConnect's paths (OMPL's PathSimplifier)"));
    v(&P::collision_model,
      ParamInfo("collision_model",
                "the state checks' geometry: the conservative capsule model (fast) or the exact "
                "shapes (`--exact-checks`)"));
  }
};

/// Why a query gave no result.
enum class MotionStatus {
  Ok,
  OutOfLimits,       ///< a start or goal configuration is outside the joint limits (or not finite)
  StartInCollision,  ///< the start configuration collides
  GoalInCollision,   ///< the goal configuration collides
  Timeout,           ///< RRTConnect found no path within the time limit
  NoGrasp,           ///< the object's shape has no grasp that fits the gripper
  Unreachable,       ///< no IK solution for any tried grasp
  GraspInCollision,  ///< IK solutions exist but every one collides
  /// A straight approach, retreat, lift or descent has no continuous IK within the joint limits,
  /// or collides (the reason says which)
  StraightInfeasible,
  PlannerError,  ///< OMPL or DART failed (should not happen; the reason says what)
  Stopped,       ///< the caller's termination condition held
};

/// Name of a status, as in the enum ("GoalInCollision").
const char* motionStatusName(MotionStatus status);

/// The straight segment of a StraightInfeasible failure.
enum class StraightSegment { None, Approach, Retreat, Lift, Descent };
/// Why a straight segment failed.
enum class StraightCause {
  None,
  NoIk,         ///< no IK solution at a waypoint
  JointLimits,  ///< a waypoint outside the joint limits
  IkJump,       ///< a joint changes by more than waypoint_step between two waypoints
  OffTheLine,   ///< the TCP leaves the line by more than straight_tolerance
  Collision,    ///< the segment collides (or its far end is within the transfer clearance)
};
/// "approach", "retreat", "lift", "descent" ("" for None).
const char* straightSegmentName(StraightSegment segment);
/// "no IK", "joint limits", "IK jump", "off the line", "collision" ("" for None).
const char* straightCauseName(StraightCause cause);

/// The outcome of a failed query: a status and a one-line reason, and for StraightInfeasible the
/// segment and its cause as values.
struct MotionFailure {
  MotionStatus status = MotionStatus::Ok;
  std::string reason;
  StraightSegment segment = StraightSegment::None;
  StraightCause cause = StraightCause::None;
};

/// TRANSIT / TRANSFER (Definitions 3-4 of the paper) over OMPL RRTConnect in the arm's joint
/// space, and SampleGraspConfs (Algorithm 3). One instance per thread, never shared.
///
/// Every query takes a termination condition `stop` (the caller's deadline or Ctrl-C): it ends
/// the query with MotionStatus::Stopped, besides the query's own timeout.
class MotionPlanner {
 public:
  /// Builds the robot and the collision scene (throws InputError for a bad robot or a parameter
  /// outside its range, Described<MotionParams>). `seed` seeds
  /// every random generator OMPL uses here (RRTConnect's sampler, the shortcutting): the same
  /// seed and the same queries give the same paths, whatever else the process planned before.
  explicit MotionPlanner(const Problem& problem, MotionParams params = {}, std::uint64_t seed = 1);
  ~MotionPlanner();
  MotionPlanner(const MotionPlanner&) = delete;
  MotionPlanner& operator=(const MotionPlanner&) = delete;

  /// This planner's own robot (do not assign to it: the scene is bound to its skeleton).
  Robot& robot();
  /// This planner's collision scene.
  CollisionScene& scene();
  const MotionParams& params() const;

  /// One grasp of object `o`, an IK solution grasping o at cur[o] (robot + o vs cur \ o) and one
  /// at `target` (robot + o at target vs cur \ o), both collision-free and both executable: the
  /// straight segments the motions start and end with are feasible (at the pick the approach in
  /// cur and the lift, at the place the descent and the retreat with o at target; the same
  /// checks as transit() and transfer()). Of the place solutions, the nearest the pick that
  /// passes. Grasps are tried in the order of likelihood (the hand above the object's lowest
  /// point at both poses first, then the more nearly top-down), at most grasp_attempts of them;
  /// nullopt (and `why`: the furthest any attempt got) when none passes.
  std::optional<GraspConfs> sampleGraspConfs(
      const Arrangement& cur, int o, const Pose& target, std::mt19937_64& rng,
      MotionFailure* why = nullptr,
      const ompl::base::PlannerTerminationCondition& stop = neverStop());
  /// TRANSIT(a, from, to): empty hand, collision-free w.r.t. all objects of a and obstacles.
  /// An endpoint whose TCP is at a grasp (Robot::grasps) of an object of `a` is a grasp
  /// configuration: the path leaves `from` by a straight retreat, and reaches `to` by a straight
  /// approach, of approach_distance along the TCP's approach axis (docs/motion.md).
  std::optional<JointPath> transit(
      const Arrangement& a, const JointVector& from, const JointVector& to,
      MotionFailure* why = nullptr,
      const ompl::base::PlannerTerminationCondition& stop = neverStop());
  /// TRANSFER(a, o, from, to): holding o with `grasp`, collision-free w.r.t. a \ o and obstacles.
  /// The path starts with a straight lift of lift_distance (world +z) and ends with the straight
  /// descent onto `to`.
  std::optional<JointPath> transfer(
      const Arrangement& a, int o, const Pose& grasp, const JointVector& from,
      const JointVector& to, MotionFailure* why = nullptr,
      const ompl::base::PlannerTerminationCondition& stop = neverStop());
  /// TRANSIT and TRANSFER queries so far.
  std::size_t motionPlans() const;
  /// s of wall clock spent in TRANSIT and TRANSFER queries so far.
  double motionTime() const;
  /// s of wall clock spent in sampleGraspConfs() so far.
  double graspTime() const;

  /// Seeds the planner's random generators anew, as the constructor does.
  void reseed(std::uint64_t seed);

  /// The condition that never holds: queries end on their own timeouts only.
  static const ompl::base::PlannerTerminationCondition& neverStop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sast
