// SPDX-License-Identifier: BSD-3-Clause
#include "sast/experiments/benchmark.h"

#include <fmt/format.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include <algorithm>
#include <chrono>

#include "sast/core/error.h"
#include "sast/core/stopwatch.h"
#include "sast/io/problem_io.h"
#include "sast/planner/sast.h"
#include "sast/planner/simplify.h"
#include "sast/problems/generators.h"
#include "sast/validate/validator.h"

namespace sast {

namespace {

/// SAST's outcome in OMPL's terms, for the log's "status ENUM".
ompl::base::PlannerStatus::StatusType omplStatus(SastStatus status) {
  using S = ompl::base::PlannerStatus;
  switch (status) {
    case SastStatus::Solved:
      return S::EXACT_SOLUTION;
    case SastStatus::Timeout:
      return S::TIMEOUT;
    case SastStatus::InvalidStart:
      return S::INVALID_START;
    case SastStatus::InvalidGoal:
      return S::INVALID_GOAL;
    case SastStatus::Interrupted:
      return S::ABORT;
    case SastStatus::MotionsInfeasible:  // an arrangement plan without motions
      return S::APPROXIMATE_SOLUTION;
  }
  return S::UNKNOWN;
}

std::string boolean(bool value) { return value ? "1" : "0"; }

/// The category of a MotionsInfeasible failure, in the vocabulary of the motion planner's
/// reasons (docs/motion.md): "QUERY STATUS", and for StraightInfeasible the segment and the
/// cause ("TRANSFER StraightInfeasible: lift collision").
std::string failureCategory(const SastFailure& f) {
  std::string category = std::string(f.check == SastCheck::Transfer ? "TRANSFER" : "TRANSIT") +
                         " " + motionStatusName(f.motion.status);
  if (f.motion.status != MotionStatus::StraightInfeasible) return category;
  if (f.motion.segment != StraightSegment::None)
    category += std::string(": ") + straightSegmentName(f.motion.segment);
  if (f.motion.cause != StraightCause::None)
    category += std::string(" ") + straightCauseName(f.motion.cause);
  return category;
}

}  // namespace

Benchmark::Benchmark(const std::vector<std::string>& inputs, BenchParams params)
    : params_(std::move(params)) {
  if (inputs.empty()) throw InputError("bench: no family or problem file given");
  checkParams(params_, "bench");
  if (params_.shard_index > params_.shard_count)
    throw InputError(fmt::format("bench: --shard: {}/{}: must be I/N with 1 <= I <= N",
                                 params_.shard_index, params_.shard_count));
  const std::vector<std::string>& families = problemFamilies();
  const auto add = [&](const std::string& given, Input input) {
    for (const Input& other : inputs_) {
      if (other.column == input.column) throw InputError(given + ": given twice");
    }
    inputs_.push_back(std::move(input));
  };
  bool stacks = false;
  for (const std::string& in : inputs) {
    Input input;
    if (std::find(families.begin(), families.end(), in) != families.end()) {
      input.family = in;
      input.column = in;
      if (in == "stacks" && !params_.objects.empty()) {
        stacks = true;
        for (const int n : params_.objects) {
          input.objects = n;
          input.column = fmt::format("stacks-{}", n);
          add(in, input);
        }
        continue;
      }
    } else {
      input.loaded = std::make_shared<const Problem>(loadProblem(in));
      input.column = input.loaded->name();
    }
    add(in, std::move(input));
  }
  if (!params_.objects.empty() && !stacks)
    throw InputError("bench: --objects: only the 'stacks' family takes a number of objects");
}

BenchExperiment Benchmark::run(const std::atomic<bool>* interrupt, ProgressFn progress) {
  const double started = monotonicSeconds();
  BenchExperiment e;
  e.version = std::string("sast version ") + SAST_VERSION;
  e.machine = thisMachine();
  e.start = std::chrono::system_clock::now();
  e.seed = params_.seed;
  const SastParams& search = params_.search;
  e.timeout = search.time_limit;
  e.trials = params_.trials;
  e.threads = search.sampler.threads;
  e.parameters = {
      {"threads INTEGER", std::to_string(search.sampler.threads)},
      {"simplify BOOLEAN", boolean(params_.simplify)},
      {"uniform orientations BOOLEAN",
       boolean(search.sampler.orientation == SampleOrientation::Uniform)},
      {"first seed INTEGER", std::to_string(params_.seed)},
      {"exact checks BOOLEAN", boolean(search.motion.collision_model == CollisionModel::Exact)},
      {"generic ik BOOLEAN", boolean(!search.motion.robot.closed_form_ik)}};
  e.shard_index = params_.shard_index;
  e.shard_count = params_.shard_count;

  std::vector<bool> variants;  // motion checks
  if (search.motion_checks) variants.push_back(true);
  if (!search.motion_checks || params_.ablation) variants.push_back(false);
  std::string name;
  for (const Input& in : inputs_) {
    name += (name.empty() ? "" : "+") + in.column;
    for (const bool checks : variants) {
      BenchPlanner p;
      p.name = "SAST " + in.column + (checks ? "" : " w/o motion checks");
      p.column = in.column;
      p.motion_checks = checks;
      p.settings = {
          {"motion_checks", boolean(checks)},
          {"move_attempts", std::to_string(search.move_attempts)},
          {"transit_timeout", fmt::format("{}", search.motion.transit_timeout)},
          {"transfer_timeout", fmt::format("{}", search.motion.transfer_timeout)},
          {"threads", std::to_string(search.sampler.threads)},
          {"simplify", boolean(params_.simplify)},
          {"uniform_orientations",
           boolean(search.sampler.orientation == SampleOrientation::Uniform)},
          {"exact_checks", boolean(search.motion.collision_model == CollisionModel::Exact)},
          {"generic_ik", boolean(!search.motion.robot.closed_form_ik)}};
      e.planners.push_back(std::move(p));
    }
  }
  std::replace(name.begin(), name.end(), ' ', '_');  // the log's experiment name is one word
  e.name = name;
  e.setup = fmt::format(
      "sast bench {}: {} trial(s) per input (trial t: problem and planner seed {} + t), "
      "timeout {} s, {} sampler thread(s), {}{}\n",
      name, params_.trials, params_.seed, search.time_limit, search.sampler.threads,
      params_.simplify ? "simplified plans" : "plans not simplified",
      variants.size() == 2 ? ", with and without motion checks"
                           : (variants[0] ? ", with motion checks" : ", without motion checks"));

  // The trials of this shard: t = shard_index - 1, + shard_count, ...
  const int first_trial = params_.shard_index - 1;
  const int trials =
      params_.trials > first_trial
          ? (params_.trials - first_trial + params_.shard_count - 1) / params_.shard_count
          : 0;
  BenchProgress status;
  status.total = trials * static_cast<int>(e.planners.size());
  auto stopped = [interrupt] { return interrupt != nullptr && interrupt->load(); };
  for (int t = first_trial; t < params_.trials && !stopped(); t += params_.shard_count) {
    const std::uint64_t seed = params_.seed + static_cast<std::uint64_t>(t);
    std::size_t planner = 0;
    for (const Input& in : inputs_) {
      if (stopped()) break;
      const Problem problem = in.loaded ? *in.loaded : generate(in.family, seed, in.objects);
      for (const bool checks : variants) {
        BenchPlanner& p = e.planners[planner++];
        if (stopped()) break;
        status.current = fmt::format("{}, seed {}", p.name, seed);
        status.elapsed = 0;
        if (progress) progress(status);

        SastParams params = search;
        params.seed = seed;
        params.motion_checks = checks;
        Sast sast(problem, params);
        const ompl::machine::MemUsage_t memory_before = ompl::machine::getProcessMemoryUsage();
        SastResult result = sast.solve(interrupt, [&](const SastProgress& s) {
          status.elapsed = s.elapsed;
          if (progress) progress(status);
        });
        const ompl::machine::MemUsage_t memory_after = ompl::machine::getProcessMemoryUsage();
        BenchRun r;
        // As ompl::tools::Benchmark: what the run added, in MB.
        r.memory = memory_after > memory_before
                       ? static_cast<double>(memory_after - memory_before) / (1024.0 * 1024.0)
                       : 0.0;
        if (result.status == SastStatus::Solved) {
          // The interrupt stops the validation's replay too (it can take longer than the run).
          r.raw_valid = validatePlan(problem, result.plan, {}, interrupt).valid;
          r.valid = r.raw_valid;
        }
        if (result.status == SastStatus::Solved && params_.simplify) {
          SimplifyParams simplify;
          simplify.motion = params.motion;
          SimplifyReport report;
          result.plan =
              PlanSimplifier(problem, simplify).simplify(result.plan, seed, &report, interrupt);
          r.valid = validatePlan(problem, result.plan, {}, interrupt).valid;
          r.simplify_tried = report.tried;
          r.simplify_stability_checks = report.stability_checks;
          r.simplify_motion_plans = report.motion_plans;
        }
        if (stopped()) break;  // an interrupted run is not recorded
        r.problem = problem.name();
        r.seed = seed;
        r.status = omplStatus(result.status);
        r.solved = result.status == SastStatus::Solved ||
                   (!checks && result.status == SastStatus::MotionsInfeasible);
        r.feasible = result.status == SastStatus::Solved;
        if (result.status == SastStatus::MotionsInfeasible)
          r.first_failure = failureCategory(result.failure);
        r.stats = result.plan.stats;
        r.profile = profileTimes(result.profile);
        p.runs.push_back(std::move(r));
        ++status.done;
        if (progress) progress(status);
      }
    }
  }
  e.total_time = monotonicSeconds() - started;
  return e;
}

}  // namespace sast
