// SPDX-License-Identifier: BSD-3-Clause
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "sast/io/problem_io.h"
#include "sast/robot/robot.h"
#include "sast/validate/problem_check.h"

namespace sast::cli {

namespace {

/// A verdict as JSON (docs/formats.md, machine-readable output).
nlohmann::json json(const ArrangementVerdict& v, const Problem& problem) {
  nlohmann::json j{{"valid", v.valid()}, {"message", v.message}};
  if (!v.collision_free)
    j["collision"] = {{"a", v.collision.a}, {"b", v.collision.b}, {"depth", v.collision.depth}};
  else if (!v.stable)
    j["moved"] = {{"object", problem.objects()[v.moved.object].name},
                  {"displacement", v.moved.displacement},
                  {"tolerance", v.tolerance}};
  return j;
}

struct CheckOptions {
  std::string problem;
  bool json = false;
};

}  // namespace

void addCheck(CLI::App& app, int& status) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Check that the start and goal arrangements are collision-free and stable");
  cmd->add_option("problem", opts->problem, "problem file (YAML)")->required();
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->callback([opts, &status] {
    const Problem problem = loadProblem(opts->problem);
    // The robot too (its URDF, meshes, SRDF), as `plan` loads it: a problem whose robot cannot
    // be loaded is not valid, however its objects lie.
    const Robot robot(problem.robot());
    const ProblemVerdict verdict = checkProblem(problem);
    status = verdict.valid() ? kOk : kInvalid;
    if (opts->json) {
      std::cout << nlohmann::json{{"problem", problem.name()},
                                  {"valid", verdict.valid()},
                                  {"start", json(verdict.start, problem)},
                                  {"goal", json(verdict.goal, problem)}}
                       .dump(2)
                << "\n";
      return;
    }
    std::cout << "start: " << verdict.start.message << "\n";
    std::cout << "goal: " << verdict.goal.message << "\n";
  });
}

}  // namespace sast::cli
