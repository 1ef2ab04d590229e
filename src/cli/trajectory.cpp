// SPDX-License-Identifier: BSD-3-Clause
// `sast trajectory PROBLEM PLAN`: a plan's timed motion for a robot controller.
#include "sast/motion/trajectory.h"

#include <iostream>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "sast/io/file_io.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/io/trajectory_io.h"

namespace sast::cli {

namespace {
struct TrajectoryOptions {
  std::string problem, plan;
  std::string output;  ///< empty: stdout
  std::string format = "ros-yaml";
  TrajectoryExportParams params;
  TimingParams timing;
};
}  // namespace

void addTimingOptions(CLI::App* cmd, TimingParams& p) {
  for (const char* key : {"velocity_scale", "acceleration_scale", "gripper_time"})
    addParamOption(cmd, p, key);
}

void addTrajectory(CLI::App& app, int& status) {
  auto opts = std::make_shared<TrajectoryOptions>();
  CLI::App* cmd = app.add_subcommand(
      "trajectory",
      "Write a plan's timed motion (its timing, or one computed with the timing options for an "
      "untimed plan) as a ROS 2 JointTrajectory (YAML or JSON) or CSV");
  cmd->add_option("PROBLEM", opts->problem, "problem file (YAML)")->required();
  cmd->add_option("PLAN", opts->plan, "plan file (JSON)")->required();
  cmd->add_option("-o,--output", opts->output, "file to write (default: stdout)");
  cmd->add_option("--format", opts->format, "ros-yaml, ros-json or csv")
      ->check(CLI::IsMember({"ros-yaml", "ros-json", "csv"}))
      ->capture_default_str();
  addParamOption(cmd, opts->params, "period");
  addTimingOptions(cmd, opts->timing);
  cmd->callback([opts, &status] {
    if (!opts->output.empty()) checkOutputPath(opts->output, "--output");
    const Problem problem = loadProblem(opts->problem);
    const Plan plan = timedPlan(problem, loadPlan(opts->plan, problem), opts->timing);
    const std::string text = opts->format == "csv"
                                 ? trajectoryToCsv(plan, opts->params)
                                 : trajectoryToRos(plan, opts->format == "ros-json", opts->params);
    if (opts->output.empty())
      std::cout << text;
    else
      writeFileAtomically(opts->output, text);
    status = kOk;
  });
}

}  // namespace sast::cli
