// SPDX-License-Identifier: BSD-3-Clause
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>

#include "cli/commands.h"
#include "cli/terminal.h"
#include "sast/core/error.h"
#include "sast/io/file_io.h"
#include "sast/io/html_view.h"
#include "sast/io/plan_io.h"
#include "sast/io/problem_io.h"
#include "sast/motion/trajectory.h"
#include "sast/planner/parameters.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/validate/validator.h"

namespace sast::cli {

namespace {

struct PlanOptions {
  std::string problem;
  std::string output;  ///< empty: no plan file
  std::string html;    ///< empty: no replay
  std::optional<std::uint64_t> seed;
  SastParams search;
  SimplifyParams simplify;        ///< its motion is the search's, but for --set simplify.motion.*
  std::vector<std::string> sets;  ///< --set KEY=VALUE
  bool no_simplify = false;
  bool no_motion_checks = false;
  bool uniform_orientations = false;
  bool exact_checks = false;
  bool generic_ik = false;
  bool json = false;
  TimingParams timing;
};

/// `sast plan --json`: the run's summary as one JSON object (docs/formats.md).
/// `rejected`: why the plan found failed validation (empty: it did not).
nlohmann::json summaryJson(const PlanOptions& opts, const Problem& problem,
                           const SastResult& result, std::uint64_t seed,
                           const std::string& rejected) {
  const PlanStats& stats = result.plan.stats;
  const bool solved = result.status == SastStatus::Solved && rejected.empty();
  nlohmann::json times = nlohmann::json::object(), counts = nlohmann::json::object();
  // JSON keys without spaces ("sample wait" is "sample_wait"); the bench logs keep the
  // profile's own names.
  for (auto [name, value] : profileTimes(result.profile)) {
    std::replace(name.begin(), name.end(), ' ', '_');
    times[name] = value;
  }
  for (const auto& [name, value] : profileCounts(result.profile)) counts[name] = value;
  const nlohmann::json null(nullptr);
  const auto ifSolved = [&](const nlohmann::json& v) { return solved ? v : null; };
  const auto path = [&](const std::string& p) { return p.empty() ? null : ifSolved(p); };
  return versioned({{"problem", problem.name()},
                    {"status", rejected.empty() ? statusName(result.status) : "failed validation"},
                    {"reason", rejected.empty() ? result.reason : rejected},
                    {"seed", seed},
                    {"solve_time", stats.solve_time},
                    {"simplify_time", stats.simplify_time},
                    {"raw_length", stats.raw_length},
                    {"length", ifSolved(stats.length)},
                    {"duration", ifSolved(duration(result.plan.timing))},
                    {"nodes", stats.nodes},
                    {"stability_checks", stats.stability_checks},
                    {"motion_plans", stats.motion_plans},
                    {"motion_checks", !opts.no_motion_checks},
                    {"plan_file", path(opts.output)},
                    {"html_file", path(opts.html)},
                    {"profile", {{"time", times}, {"count", counts}}}},
                   "sast-plan-summary/1.0");
}

/// The exit status of a `sast plan` that ended with `status` (docs/formats.md): solved, invalid,
/// timed out, failed (motions infeasible) and interrupted each their own; a plan that failed
/// validation (`rejected`) is kRejected; an interrupted one 128 + the signal, as a shell reports
/// a process the signal ended (130 for SIGINT, also when no signal is known).
int exitStatus(SastStatus status, const std::string& rejected, int signal) {
  if (!rejected.empty()) return kRejected;
  switch (status) {
    case SastStatus::Solved:
      return kOk;
    case SastStatus::InvalidStart:
    case SastStatus::InvalidGoal:
      return kInvalid;
    case SastStatus::Timeout:
      return kNoPlan;
    case SastStatus::MotionsInfeasible:
      return kFailed;
    case SastStatus::Interrupted:
      return signal != 0 ? 128 + signal : kInterrupted;
  }
  return kInternal;
}

/// The --set KEY=VALUE of `sets` applied: "simplify.K" to `simplify`, "timing.K" to `timing`
/// (the plan file's keys), any other key to `search`. The simplification's motion planning is
/// the search's, changed by the --set simplify.motion.* given.
void applyPlanSets(const std::vector<std::string>& sets, SastParams& search,
                   SimplifyParams& simplify, TimingParams& timing) {
  std::vector<std::string> to_search, to_simplify, to_timing;
  for (const std::string& set : sets) {
    if (set.rfind("simplify.", 0) == 0)
      to_simplify.push_back(set.substr(9));
    else if (set.rfind("timing.", 0) == 0)
      to_timing.push_back(set.substr(7));
    else
      to_search.push_back(set);
  }
  applySets(search, to_search, "--set");
  simplify.motion = search.motion;
  applySets(simplify, to_simplify, "--set simplify.");
  applySets(timing, to_timing, "--set timing.");
}

int runPlan(const PlanOptions& opts) {
  if (!opts.html.empty() && !htmlViewAvailable()) {
    throw InputError(
        "--html: this sast was built without the HTML viewer (-DSAST_WITH_VIEWER=OFF)");
  }
  if (!opts.output.empty()) checkOutputPath(opts.output, "--output");
  if (!opts.html.empty()) checkOutputPath(opts.html, "--html");
  SastParams params = opts.search;
  if (opts.uniform_orientations) params.sampler.orientation = SampleOrientation::Uniform;
  params.seed = opts.seed ? *opts.seed : std::random_device{}();
  params.motion_checks = !opts.no_motion_checks;
  if (opts.exact_checks) params.motion.collision_model = CollisionModel::Exact;
  params.motion.robot.closed_form_ik = !opts.generic_ik;
  SimplifyParams simplify = opts.simplify;
  TimingParams timing = opts.timing;
  applyPlanSets(opts.sets, params, simplify, timing);
  const Problem problem = loadProblem(opts.problem);

  Sast planner(problem, params);
  SastResult result;
  std::optional<SimplifyReport> simplified;
  int signal = 0;  // the one that interrupted the run, if any
  {
    const InterruptFlag interrupt;
    {
      StatusLine progress;
      result = planner.solve(interrupt.flag(), [&](const SastProgress& p) {
        progress.draw(fmt::format("{:7.1f} s  start tree {}  goal tree {}", p.elapsed, p.start_tree,
                                  p.goal_tree));
      });
    }
    // The search's profile as soon as it ends: it is what the user reads while the plan is
    // simplified.
    spdlog::info("profile: {}", profileSummary(result.profile));
    if (result.status == SastStatus::Solved && !opts.no_simplify) {
      simplified.emplace();
      result.plan = PlanSimplifier(problem, simplify)
                        .simplify(result.plan, params.seed, &*simplified, interrupt.flag());
    }
    signal = interrupt.signal();
  }

  if (simplified) spdlog::info("profile: {}", simplifySummary(*simplified));
  const PlanStats& stats = result.plan.stats;
  const std::string counts =
      fmt::format("{} nodes, {} stability checks, {} motion plans, seed {}", stats.nodes,
                  stats.stability_checks, stats.motion_plans, params.seed);
  std::string rejected;  // why the plan found failed validation
  if (result.status == SastStatus::Solved) {
    result.plan.timing = timePlan(problem, result.plan, timing);
    recordParameters(result.plan, runParameters(timing));
    // What `sast validate` would say of the file, replay included: a plan it rejects is never
    // written as a solution (a bug of the planner or of the validator, to report).
    const ValidationResult check = validatePlan(problem, result.plan);
    if (!check.valid) rejected = check.message;
    if (rejected.empty() && !opts.output.empty()) {
      savePlan(result.plan, problem, opts.output);
      spdlog::info("wrote {}", opts.output);
    }
    if (rejected.empty() && !opts.html.empty()) {
      saveHtmlView(problem, &result.plan, opts.html);
      spdlog::info("wrote {}", opts.html);
    }
  }
  if (opts.json) {
    std::cout << summaryJson(opts, problem, result, params.seed, rejected).dump(2) << "\n";
    return exitStatus(result.status, rejected, signal);
  }
  if (!rejected.empty()) {
    std::cout << fmt::format(
        "no plan for {}: the plan found ({} steps) fails validation, not written: {} ({}; a bug "
        "in sast: please report it with the problem and the seed)\n",
        problem.name(), stats.length, rejected, counts);
    return kRejected;
  }
  switch (result.status) {
    case SastStatus::Solved:
      std::cout << fmt::format(
          "solved {} in {:.1f} s: {} steps ({} before simplification, {:.1f} s, {:.1f} s to "
          "execute), {}{}\n",
          problem.name(), stats.solve_time, stats.length, stats.raw_length, stats.simplify_time,
          duration(result.plan.timing), counts,
          opts.no_motion_checks ? "; motions planned afterwards: feasible" : "");
      return kOk;
    case SastStatus::InvalidStart:
    case SastStatus::InvalidGoal:
      std::cout << fmt::format("{} {}: {}\n", statusName(result.status), problem.name(),
                               result.reason);
      return kInvalid;
    case SastStatus::MotionsInfeasible:
      std::cout << fmt::format(
          "no plan for {}: arrangement plan of {} steps found in {:.1f} s, motions planned "
          "afterwards infeasible: {} ({})\n",
          problem.name(), result.plan.steps.size(), stats.solve_time, result.reason, counts);
      return exitStatus(result.status, rejected, signal);
    case SastStatus::Timeout:
    case SastStatus::Interrupted:
      break;
  }
  std::cout << fmt::format("no plan for {} ({}) after {:.1f} s: {} ({})\n", problem.name(),
                           statusName(result.status), stats.solve_time, result.reason, counts);
  return exitStatus(result.status, rejected, signal);
}

}  // namespace

void addPlan(CLI::App& app, int& status) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Solve a problem with SAST and write the plan");
  cmd->add_option("problem", opts->problem, "problem file (YAML)")->required();
  cmd->add_option("-o,--output", opts->output,
                  "plan file (JSON), written only when a complete plan is found");
  cmd->add_option("--html", opts->html,
                  "self-contained 3D replay of the plan (as `sast view`), written only when a "
                  "complete plan is found");
  cmd->add_option("--seed", opts->seed,
                  "random seed (default: drawn at random and reported); the same seed gives the "
                  "same search, with any number of threads")
      ->check(CLI::Validator(seedError, "UINT"));
  addParamOption(cmd, opts->search, "time_limit", "--timeout");
  addParamOption(cmd, opts->search, "sampler.threads", "--threads");
  addParamOption(cmd, opts->simplify, "time_limit", "--simplify-time");
  cmd->add_option("--set", opts->sets, kSetHelp)->allow_extra_args(false);
  cmd->add_flag("--no-simplify", opts->no_simplify,
                "keep the plan as the search found it (default: remove redundant moves, the "
                "paper's solution simplification)");
  cmd->add_flag("--uniform-orientations", opts->uniform_orientations, kUniformOrientationsHelp);
  cmd->add_flag("--exact-checks", opts->exact_checks, kExactChecksHelp);
  cmd->add_flag("--generic-ik", opts->generic_ik, kGenericIkHelp);
  cmd->add_flag("--json", opts->json, kJsonHelp);
  cmd->add_flag("--no-motion-checks", opts->no_motion_checks,
                "the paper's ablation: search without planning TRANSIT/TRANSFER, plan the "
                "motions of the found plan afterwards and report whether they are feasible");
  addTimingOptions(cmd, opts->timing);
  cmd->callback([opts, &status] { status = runPlan(*opts); });
}

}  // namespace sast::cli
