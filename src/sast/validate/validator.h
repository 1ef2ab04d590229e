// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <atomic>
#include <string>

#include "sast/core/params.h"
#include "sast/core/plan.h"
#include "sast/core/problem.h"

namespace sast {

/// Tolerances and resolutions of validatePlan(); each maps to a `sast validate` flag and is
/// described (unit, range, meaning) once, in Described<ValidateParams> below.
struct ValidateParams {
  double pose_tolerance = 1e-4;
  double tcp_tolerance = 1e-3;
  double joint_tolerance = 1e-6;
  double max_joint_step = 0.2;
  double resolution = 0.005;
  double contact_tolerance = 1e-3;
  double held_tolerance = 2e-3;
  double timing_tolerance = 1e-6;
  bool execute = true;
  double execution_speed = 2.0;
  double execution_tolerance = 0.01;
};

/// The ranges keep each check meaningful and its loops bounded: at most max_joint_step /
/// resolution collision checks per segment, and at most max_joint_step / (execution_speed *
/// time_step) simulator steps per waypoint.
template <>
struct Described<ValidateParams> {
  static constexpr const char* name = "ValidateParams";
  template <class V>
  static void fields(V& v) {
    using P = ValidateParams;
    v(&P::pose_tolerance,
      ParamInfo("pose_tolerance", "m and rad", 1e-9, 1,
                "how closely poses that must agree do (arrangement 0 vs the start, the last vs "
                "the goal, objects a step does not move)"));
    v(&P::tcp_tolerance,
      ParamInfo("tcp_tolerance", "m and rad", 1e-9, 1,
                "how closely the pick and place configurations put the TCP at object pose * "
                "grasp"));
    v(&P::joint_tolerance,
      ParamInfo("joint_tolerance", "rad", 0, 1,
                "widening of the joint limits (m for prismatic joints), and how closely a path "
                "starts where the previous one ends"));
    v(&P::max_joint_step, ParamInfo("max_joint_step", "rad", 1e-3, 10,
                                    "largest change of any joint between consecutive waypoints"));
    // Above a segment's move: its ends only.
    v(&P::resolution, ParamInfo("resolution", "rad", 1e-4, 10,
                                "largest change of any joint between configurations checked for "
                                "collision along a straight segment between waypoints"));
    v(&P::contact_tolerance,
      ParamInfo("contact_tolerance", "m", 0, 0.1,
                "a penetration of an object at rest up to this depth is contact, not collision"));
    // A TRANSFER starts and ends with the held object resting on a support (the motion
    // planner's allowance).
    v(&P::held_tolerance, ParamInfo("held_tolerance", "m", 0, 0.1,
                                    "how deep the held object may sink into another body along "
                                    "a TRANSFER"));
    // The position and velocity reached at constant acceleration from the point before.
    v(&P::timing_tolerance,
      ParamInfo("timing_tolerance", "rad and rad/s", 1e-9, 1,
                "how closely a timed plan's points follow its paths and each other"));
    v(&P::execute, ParamInfo("execute",
                             "replay the plan in the physics simulator after the "
                             "static checks (`--no-execute`: false)"));
    // About the Panda's joint speed limits: the replay of a long plan costs ~0.1 ms of CPU time
    // per simulated millisecond.
    v(&P::execution_speed, ParamInfo("execution_speed", "rad/s", 0.1, 100,
                                     "speed of the fastest-moving joint in the replay"));
    v(&P::execution_tolerance,
      ParamInfo("execution_tolerance", "m", 1e-6, 1,
                "largest displacement (of any corner of its bounding box) of an object that is "
                "not held during the replay"));
  }
};

/// The check that found a plan invalid.
enum class Check {
  None,                  ///< the plan is valid
  JointNames,            ///< joint_names differ from the robot's arm joints
  Start,                 ///< arrangement 0 is not the problem's start
  Goal,                  ///< the last arrangement is not the problem's goal
  ArrangementCollision,  ///< objects of an arrangement intersect each other or an obstacle
  ArrangementStability,  ///< an arrangement is not statically stable (Definition 2)
  StepObjects,           ///< a step does not move exactly its own object
  JointLimits,           ///< a waypoint outside the robot's joint limits
  Continuity,            ///< a path starts away from where the arm is, or jumps
  PathCollision,         ///< the arm or the held object collides along a path
  Grasp,                 ///< the pick or place configuration does not put the TCP at the grasp
  /// The plan's timing (when it has one) exceeds the robot's joint velocity or acceleration
  /// limits, goes back in time, or does not follow its paths or its own velocities
  Timing,
  Execution,  ///< replaying the plan in physics moves an object that is not held
  /// Not a verdict: the caller's interrupt flag stopped the checks before they ended (valid is
  /// false, the plan was not judged).
  Interrupted,
};

/// The name of a check, as `sast validate` prints it ("path collision").
const char* checkName(Check check);

/// A phase of a step.
enum class Phase { None, Transit, Transfer };

/// The outcome of validatePlan(): valid, or where and why the first check failed.
struct ValidationResult {
  bool valid = true;
  Check check = Check::None;
  int arrangement = -1;       ///< the failing arrangement (arrangement checks)
  int step = -1;              ///< the failing step (step, path, grasp and execution checks)
  Phase phase = Phase::None;  ///< the failing path of the step
  int waypoint = -1;          ///< the failing waypoint, or the start of the failing segment
  int object = -1;            ///< the object concerned (stability, step, execution checks)
  double amount = 0;          ///< how far off: displacement, distance or angle, joint value
  std::string message;        ///< one line naming all of the above, e.g. what collided
};

/// Checks `plan` for `problem`, independently of the planner's own checks: every arrangement
/// collision-free and stable, the first the start and the last the goal; each step moves exactly
/// its object from its pose in arrangement k to that in k+1; TRANSIT and TRANSFER waypoints
/// within the joint limits, continuous, collision-free along their straight segments (the held
/// object attached to the TCP), the pick and place configurations at the grasp; a timed plan's
/// timing within the robot's velocity and acceleration limits and along its paths; then (when
/// params.execute) a replay in physics where no object but the held one may move. Stops at the
/// first failure. Throws InputError when the plan does not fit the problem (sizes, indices).
/// `*interrupt` becoming true (Ctrl-C) stops the checks between arrangements, steps and replayed
/// waypoints with check Interrupted.
ValidationResult validatePlan(const Problem& problem, const Plan& plan,
                              const ValidateParams& params = {},
                              const std::atomic<bool>* interrupt = nullptr);

}  // namespace sast
