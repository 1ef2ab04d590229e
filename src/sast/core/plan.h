// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sast/core/joints.h"
#include "sast/core/pose.h"
#include "sast/core/trajectory.h"

namespace sast {

/// One pick-and-place move: TRANSIT to the pick configuration with an empty hand, then TRANSFER
/// of `object` held at `grasp` to the place configuration.
struct PlanStep {
  int object = -1;                ///< index into Problem::objects()
  Pose grasp = Pose::Identity();  ///< TCP pose in the object's frame, the same at pick and place
  JointPath transit;   ///< from the previous step's last configuration (q_start) to the pick
  JointPath transfer;  ///< from the pick configuration to the place configuration
};

/// What a planner run cost.
struct PlanStats {
  double solve_time = 0;     ///< s, search
  double simplify_time = 0;  ///< s, simplification
  int raw_length = 0;        ///< steps before simplification
  int length = 0;            ///< steps after simplification
  int nodes = 0;             ///< arrangement tree vertices
  std::size_t stability_checks = 0;
  std::size_t motion_plans = 0;
};

/// The value of one parameter of the run that made a plan: a flag, an integer, a real number or
/// a name.
using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

/// Parameters by dotted key ("motion.resolution"), in order.
using RunParameters = std::vector<std::pair<std::string, ParameterValue>>;

/// A rearrangement plan (docs/formats.md, plan file): arrangements[k] is the world before
/// steps[k]; arrangements.size() == steps.size() + 1, the last one equals the goal.
struct Plan {
  std::string problem;  ///< the problem's name
  bool solved = false;
  std::uint64_t seed = 0;
  std::vector<std::string> joint_names;  ///< the order of every JointVector's values
  PlanStats stats;
  std::vector<Arrangement> arrangements;
  std::vector<PlanStep> steps;
  /// The sast version that made the plan (this one's for a new plan); empty when its file did
  /// not say (a "sast-plan/1" file).
  std::string sast_version = SAST_VERSION;
  /// Every parameter of the run that made the plan, by dotted key ("motion.resolution"), in the
  /// order written (runParameters(), planner/parameters.h); empty when unknown.
  RunParameters parameters;
  /// The steps' timed trajectories (timePlan()), one per step, or empty: an untimed plan.
  std::vector<StepTiming> timing;
};

}  // namespace sast
