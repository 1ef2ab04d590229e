// SPDX-License-Identifier: BSD-3-Clause
#include <spdlog/spdlog.h>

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

nlohmann::json json(const PlacementVerdict& p) {
  nlohmann::json j{{"inside_workspace", p.inside_workspace}, {"graspable", p.graspable}};
  if (!p.inside_workspace) j["outside"] = p.outside;
  if (p.graspable) {
    const Eigen::Vector3d t = p.grasp.translation();
    const Eigen::Quaterniond q(p.grasp.linear());
    j["approach"] = p.approach;
    j["grasp"] = {{"xyz", {t.x(), t.y(), t.z()}}, {"quat", {q.x(), q.y(), q.z(), q.w()}}};
  } else {
    j["why"] = p.why;
  }
  return j;
}

nlohmann::json json(const ObjectVerdict& o) {
  return {{"name", o.name},       {"valid", o.valid()},    {"message", o.message()},
          {"moves", o.moves},     {"grasps", o.grasps},    {"start", json(o.start)},
          {"goal", json(o.goal)}, {"warnings", o.warnings}};
}

struct CheckOptions {
  std::string problem;
  bool json = false;
};

}  // namespace

void addCheck(CLI::App& app, int& status) {
  auto opts = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Check whether a problem could be solved: start and goal collision-free and stable, each "
      "object inside the workspace and graspable (reachable) at its start and goal, sizes and "
      "masses in metres and kilograms");
  cmd->add_option("problem", opts->problem, "problem file (YAML)")->required();
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->callback([opts, &status] {
    const Problem problem = loadProblem(opts->problem);
    // The robot too (its URDF, meshes, SRDF), as `plan` loads it: a problem whose robot cannot
    // be loaded is not valid, however its objects lie.
    const Robot robot(problem.robot());
    const ProblemVerdict verdict = checkProblem(problem);
    status = verdict.valid() ? kOk : kInvalid;
    for (const ObjectVerdict& o : verdict.objects)
      for (const std::string& w : o.warnings) spdlog::warn("warning: {}: {}", o.name, w);
    if (opts->json) {
      nlohmann::json objects = nlohmann::json::array();
      for (const ObjectVerdict& o : verdict.objects) objects.push_back(json(o));
      std::cout << versioned({{"problem", problem.name()},
                              {"valid", verdict.valid()},
                              {"start", json(verdict.start, problem)},
                              {"goal", json(verdict.goal, problem)},
                              {"objects", objects}},
                             "sast-check/1.0")
                       .dump(2)
                << "\n";
      return;
    }
    std::cout << "start: " << verdict.start.message << "\n";
    std::cout << "goal: " << verdict.goal.message << "\n";
    for (const ObjectVerdict& o : verdict.objects)
      std::cout << o.name << ": " << o.message() << "\n";
  });
}

}  // namespace sast::cli
