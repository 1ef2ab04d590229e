// SPDX-License-Identifier: BSD-3-Clause
// A timed plan's motion as one joint trajectory, for robot controllers: the shape of a ROS 2
// trajectory_msgs/JointTrajectory message (YAML or JSON) or CSV (docs/formats.md, "Trajectory
// export").
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "sast/core/params.h"
#include "sast/core/plan.h"
#include "sast/core/trajectory.h"

namespace sast {

/// How a plan's trajectory is exported; described (unit, range, meaning) once, in
/// Described<TrajectoryExportParams> below.
struct TrajectoryExportParams {
  double period = 0;

  /// The most points an export may have: a plan that needs more at `period` is an InputError.
  static constexpr std::size_t kMaxPoints = 10000000;
};

template <>
struct Described<TrajectoryExportParams> {
  static constexpr const char* name = "TrajectoryExportParams";
  template <class V>
  static void fields(V& v) {
    // 0: the motion is exact from each point at its constant acceleration, and under cubic
    // interpolation of positions and velocities; above 0 for controllers that want a fixed rate.
    v(&TrajectoryExportParams::period,
      ParamInfo("period", "s", 1e-4, 10,
                "time between samples of the motion (and its end); 0: the timing's own points")
          .orZero());
  }
};

/// The whole plan as one trajectory: every motion's points in order (a repeated point at the
/// same time once), the arm standing still while the gripper closes and opens (the last point
/// when the last opening ends), or sampled every
/// params.period. Throws InputError when the plan has no timing or period is out of range.
TimedPath planTrajectory(const Plan& plan, const TrajectoryExportParams& params = {});

/// m: the gripper's opening at `time` (linear during each close and open event; before the
/// first, the first step's open width). `plan` must be timed.
double gripperWidthAt(const Plan& plan, double time);

/// planTrajectory() as a JointTrajectory message (header, joint_names, points with positions,
/// velocities, accelerations, empty effort and time_from_start {sec, nanosec}), as YAML (`ros2
/// topic pub` reads it) or, with `json`, as JSON.
std::string trajectoryToRos(const Plan& plan, bool json, const TrajectoryExportParams& params = {});

/// planTrajectory() as CSV: a header `time,<joint>...,<joint>_velocity...,<joint>_acceleration...,
/// gripper` and one row per point (s, rad, rad/s, rad/s^2, m).
std::string trajectoryToCsv(const Plan& plan, const TrajectoryExportParams& params = {});

/// Receives an export's text piece by piece (about 1 MiB each).
using TextSink = std::function<void(const std::string&)>;

/// trajectoryToRos() and trajectoryToCsv() streamed to `out`, the points sampled one at a time:
/// memory bounded whatever the number of points (10^7 at a period of 1 ms take ~3 GB as one
/// string).
void writeTrajectoryRos(const Plan& plan, bool json, const TrajectoryExportParams& params,
                        const TextSink& out);
void writeTrajectoryCsv(const Plan& plan, const TrajectoryExportParams& params,
                        const TextSink& out);

}  // namespace sast
