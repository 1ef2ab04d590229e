// SPDX-License-Identifier: BSD-3-Clause
// `sast validate PROBLEM PLAN`: checks a plan independently of the planner.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/validate/validator.h"

namespace sast::cli {

namespace {
struct ValidateOptions {
  std::string problem, plan;
  ValidateParams params;
  bool no_execute = false;
  bool json = false;
};

/// The verdict as JSON (docs/formats.md, machine-readable output): where it failed, with -1
/// (null for the phase) for what does not apply.
nlohmann::json json(const ValidationResult& r, const Plan& plan, bool executed) {
  nlohmann::json j{{"valid", r.valid}, {"steps", plan.steps.size()}, {"executed", executed}};
  if (r.valid) return j;
  j["check"] = checkName(r.check);
  j["arrangement"] = r.arrangement;
  j["step"] = r.step;
  j["phase"] = r.phase == Phase::Transit    ? nlohmann::json("transit")
               : r.phase == Phase::Transfer ? nlohmann::json("transfer")
                                            : nlohmann::json(nullptr);
  j["waypoint"] = r.waypoint;
  j["object"] = r.object;
  j["amount"] = r.amount;
  j["message"] = r.message;
  return j;
}
}  // namespace

void addValidate(CLI::App& app, int& status) {
  auto opts = std::make_shared<ValidateOptions>();
  ValidateParams& p = opts->params;
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check a plan against its problem, independently of the planner; exit 0 valid, "
      "1 invalid (the first failure is printed), 2 malformed input");
  cmd->add_option("PROBLEM", opts->problem, "problem file (YAML)")->required();
  cmd->add_option("PLAN", opts->plan, "plan file (JSON)")->required();
  for (const ParamHelp& h : paramHelp(p))
    if (h.kind == "real") addParamOption(cmd, p, h.key);
  cmd->add_flag("--no-execute", opts->no_execute, "skip the replay in the physics simulator");
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->callback([opts, &status] {
    const Problem problem = loadProblem(opts->problem);
    const Plan plan = loadPlan(opts->plan, problem);
    opts->params.execute = !opts->no_execute;
    const ValidationResult r = validatePlan(problem, plan, opts->params);
    status = r.valid ? kOk : kInvalid;
    if (opts->json) {
      std::cout << versioned(json(r, plan, opts->params.execute), "sast-validate/1.0").dump(2)
                << "\n";
      return;
    }
    if (r.valid) {
      std::cout << "valid: " << plan.steps.size() << " steps"
                << (plan.timing.empty() ? "" : ", timed")
                << (opts->params.execute ? "" : " (not executed)") << "\n";
    } else {
      std::cout << "invalid: " << r.message << "\n";
    }
  });
}

}  // namespace sast::cli
