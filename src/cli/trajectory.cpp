// SPDX-License-Identifier: BSD-3-Clause
// `sast trajectory PROBLEM PLAN`: a plan's timed motion for a robot controller.
#include "sast/motion/trajectory.h"

#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "sast/io/file_io.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/io/trajectory_io.h"
#include "sast/robot/robot.h"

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
    Plan plan = loadPlan(opts->plan, problem);
    if (plan.steps.empty()) {
      // A plan of no steps (start = goal): the arm at rest at robot.start, the gripper open;
      // one step's timing holds that one point for the export only.
      StepTiming rest;
      TrajectoryPoint at;
      const std::vector<double>& q = problem.robot().start;
      at.position =
          Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
      at.velocity = at.acceleration = JointVector::Zero(at.position.size());
      rest.transit.push_back(at);
      rest.close.width = rest.open.width = Robot(problem.robot()).gripper().max_opening;
      plan.timing = {rest};
    } else {
      plan = timedPlan(problem, std::move(plan), opts->timing);
    }
    // Streamed: 10^7 points are gigabytes of text (main() checks that stdout took it).
    std::optional<AtomicFileWriter> file;
    if (!opts->output.empty()) file.emplace(opts->output);
    const TextSink out = [&](const std::string& piece) {
      if (file)
        file->write(piece);
      else
        std::cout << piece;
    };
    if (opts->format == "csv")
      writeTrajectoryCsv(plan, opts->params, out);
    else
      writeTrajectoryRos(plan, opts->format == "ros-json", opts->params, out);
    if (file) file->commit();
    status = kOk;
  });
}

}  // namespace sast::cli
