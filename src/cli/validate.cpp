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
  const auto range = [](ValidateParams::Range r, const char* unit) {
    return inRange(r.lo, r.hi, unit);
  };
  cmd->add_option("--pose-tolerance", p.pose_tolerance,
                  "m and rad: poses that must agree (start, goal, objects a step leaves)")
      ->capture_default_str()
      ->check(range(ValidateParams::kPoseTolerance, " (m and rad)"));
  cmd->add_option("--tcp-tolerance", p.tcp_tolerance,
                  "m and rad: pick/place TCP vs object pose * grasp")
      ->capture_default_str()
      ->check(range(ValidateParams::kTcpTolerance, " (m and rad)"));
  cmd->add_option("--joint-tolerance", p.joint_tolerance,
                  "rad: joint limit widening; gap allowed where consecutive paths meet")
      ->capture_default_str()
      ->check(range(ValidateParams::kJointTolerance, " rad"));
  cmd->add_option("--max-joint-step", p.max_joint_step,
                  "rad: largest change of a joint between consecutive waypoints")
      ->capture_default_str()
      ->check(range(ValidateParams::kMaxJointStep, " rad"));
  cmd->add_option("--resolution", p.resolution,
                  "rad: largest change of a joint between collision-checked configurations")
      ->capture_default_str()
      ->check(range(ValidateParams::kResolution, " rad"));
  cmd->add_option("--contact-tolerance", p.contact_tolerance,
                  "m: penetration of an object that is contact, not collision")
      ->capture_default_str()
      ->check(range(ValidateParams::kContactTolerance, " m"));
  cmd->add_option("--held-tolerance", p.held_tolerance,
                  "m: how deep the held object may sink into another body along a transfer")
      ->capture_default_str()
      ->check(range(ValidateParams::kHeldTolerance, " m"));
  cmd->add_option("--timing-tolerance", p.timing_tolerance,
                  "rad and rad/s: how closely a timed plan's points follow its paths and each "
                  "other")
      ->capture_default_str()
      ->check(range(ValidateParams::kTimingTolerance, " (rad and rad/s)"));
  cmd->add_flag("--no-execute", opts->no_execute, "skip the replay in the physics simulator");
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->add_option("--execution-speed", p.execution_speed,
                  "rad/s: speed of the fastest joint in the replay")
      ->capture_default_str()
      ->check(range(ValidateParams::kExecutionSpeed, " rad/s"));
  cmd->add_option("--execution-tolerance", p.execution_tolerance,
                  "m: how far an object not held may move in the replay")
      ->capture_default_str()
      ->check(range(ValidateParams::kExecutionTolerance, " m"));
  cmd->callback([opts, &status] {
    const Problem problem = loadProblem(opts->problem);
    const Plan plan = loadPlan(opts->plan, problem);
    opts->params.execute = !opts->no_execute;
    const ValidationResult r = validatePlan(problem, plan, opts->params);
    status = r.valid ? kOk : kInvalid;
    if (opts->json) {
      std::cout << json(r, plan, opts->params.execute).dump(2) << "\n";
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
