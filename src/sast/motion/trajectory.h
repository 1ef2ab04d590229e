// SPDX-License-Identifier: BSD-3-Clause
// Time parameterisation of a plan's motions within the robot's joint velocity and acceleration
// limits (docs/motion.md, "Timing").
#pragma once

#include "sast/core/params.h"
#include "sast/core/plan.h"
#include "sast/core/problem.h"
#include "sast/core/trajectory.h"
#include "sast/robot/robot.h"

namespace sast {

/// How timePlan() times a plan; each field maps to a `sast plan` / `sast trajectory` flag and a
/// Python keyword, and is described (unit, range, meaning) once, in Described<TimingParams>.
struct TimingParams {
  double velocity_scale = 1.0;
  double acceleration_scale = 1.0;
  double gripper_time = 0.5;
};

template <>
struct Described<TimingParams> {
  static constexpr const char* name = "TimingParams";
  template <class V>
  static void fields(V& v) {
    using P = TimingParams;
    v(&P::velocity_scale,
      ParamInfo("velocity_scale", "", 1e-3, 1,
                "fraction of each joint's velocity limit (Robot::velocityLimits()) the motions "
                "may use"));
    v(&P::acceleration_scale,
      ParamInfo("acceleration_scale", "", 1e-3, 1,
                "fraction of each joint's acceleration limit (Robot::accelerationLimits())"));
    // The arm stands still meanwhile.
    v(&P::gripper_time, ParamInfo("gripper_time", "s", 0, 60,
                                  "how long the gripper takes to close on the object after "
                                  "TRANSIT and to open after TRANSFER"));
  }
};

/// The time-optimal motion along exactly `path` (its straight segments, as planned and
/// validated) starting at rest at `start_time` and ending at rest, for per-joint limits
/// `max_velocity` and `max_acceleration`: every maximal run of collinear segments is one straight
/// line traversed by the fastest trapezoidal (or triangular) speed profile within both limits;
/// the arm stops where the path turns (a path that does not stop at a corner would leave it).
/// The points are every waypoint and the profiles' switching points. `path` must not be empty.
TimedPath timePath(const JointPath& path, const JointVector& max_velocity,
                   const JointVector& max_acceleration, double start_time);

/// The timing of every step of `plan` on `robot`: the first TRANSIT starts at 0 s, each motion
/// at the end of the event before it; the gripper closes to the held object's width
/// (Robot::graspWidth) and opens to the maximum in params.gripper_time each. Throws InputError
/// for parameters outside their ranges or a plan that does not fit the robot.
std::vector<StepTiming> timePlan(const Problem& problem, const Robot& robot, const Plan& plan,
                                 const TimingParams& params = {});

/// The same with a robot built from the problem.
std::vector<StepTiming> timePlan(const Problem& problem, const Plan& plan,
                                 const TimingParams& params = {});

/// `plan` with its timing, timed by timePlan() with `params` when it has none (an untimed
/// plan): what `sast trajectory` and the module's trajectory_to_ros()/_csv() export.
Plan timedPlan(const Problem& problem, Plan plan, const TimingParams& params = {});

}  // namespace sast
