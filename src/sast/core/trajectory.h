// SPDX-License-Identifier: BSD-3-Clause
// Timed trajectories (docs/formats.md, "timing"): a plan's TRANSIT and TRANSFER paths with
// times, joint velocities and accelerations, and the gripper's close and open events between
// them. Computed by timePlan() (motion/trajectory.h), checked by validatePlan().
#pragma once

#include <vector>

#include "sast/core/joints.h"

namespace sast {

/// A point of a timed motion. From one point to the next the joints move with the first point's
/// constant `acceleration`: q(t) = position + velocity * dt + acceleration * dt^2 / 2, so that
/// the velocity is piecewise linear and largest in magnitude at the points.
struct TrajectoryPoint {
  double time = 0;           ///< s from the start of the plan
  JointVector position;      ///< rad (m for prismatic joints), in Plan::joint_names order
  JointVector velocity;      ///< rad/s
  JointVector acceleration;  ///< rad/s^2, held until the next point (the last point's: zero)
};

/// A timed motion: points at increasing times, the first and the last at rest. Every waypoint
/// of the motion's path is one of its points, in order; the points between lie on the path's
/// straight segments.
using TimedPath = std::vector<TrajectoryPoint>;

/// The gripper closing on (or opening from) the held object while the arm stands still.
struct GripperEvent {
  double start = 0;  ///< s from the start of the plan
  double end = 0;    ///< s, at least start
  double width = 0;  ///< m, the opening at the end: the object's width (close) or the maximum
};

/// The timing of one PlanStep: TRANSIT, close on the object, TRANSFER, open.
struct StepTiming {
  TimedPath transit;
  GripperEvent close;
  TimedPath transfer;
  GripperEvent open;
};

/// The joint state of a timed motion at `time` (clamped to its first and last point): the
/// point's position, velocity and acceleration extrapolated at constant acceleration from the
/// last point at or before `time`. `path` must not be empty.
TrajectoryPoint stateAt(const TimedPath& path, double time);

/// s: when the last event of `timing` ends (0 for no steps).
double duration(const std::vector<StepTiming>& timing);

}  // namespace sast
