// SPDX-License-Identifier: BSD-3-Clause
// `sast bench FAMILY|PROBLEM...`: the paper's experiments, written as OMPL's benchmark log and
// a Markdown summary (Tables I-III).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <optional>
#include <tuple>

#include "cli/commands.h"
#include "cli/terminal.h"
#include "sast/core/error.h"
#include "sast/experiments/benchmark.h"
#include "sast/io/file_io.h"
#include "sast/io/problem_io.h"
#include "sast/problems/generators.h"

namespace sast::cli {

namespace {

struct BenchOptions {
  std::vector<std::string> inputs;
  BenchParams params;
  bool no_motion_checks = false;
  bool uniform_orientations = false;
  bool no_simplify = false;
  bool exact_checks = false;
  std::string shard;  ///< --shard I/N; empty: 1/1
  bool generic_ik = false;
  std::vector<std::string> sets;  ///< --set KEY=VALUE, of the search's parameters
  std::string log;                ///< empty: none
  std::string summary;            ///< empty: stdout
};

/// "I/N" with 1 <= I <= N <= kMaxShards: I and N; nullopt otherwise.
std::optional<std::pair<int, int>> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const auto number = [](const std::string& digits) -> std::optional<int> {
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    return std::stoi(digits);
  };
  const std::optional<int> i = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!i || !n || *i < 1 || *i > *n || *n > kMaxShards) return std::nullopt;
  return std::pair{*i, *n};
}

std::string shardError(const std::string& text) {
  if (parseShard(text)) return "";
  return fmt::format("'{}' is not I/N with 1 <= I <= N <= {}", text, kMaxShards);
}

/// The summary to stdout or to `summary`, the log to `log` (when given).
void writeResults(const BenchExperiment& experiment, const std::string& log,
                  const std::string& summary) {
  if (!log.empty()) {
    writeFileAtomically(log, benchLogText(experiment));
    spdlog::info("wrote {}", log);
  }
  const std::string markdown = benchSummaryMarkdown(experiment);
  if (summary.empty()) {
    std::cout << markdown;
  } else {
    writeFileAtomically(summary, markdown);
    spdlog::info("wrote {}", summary);
  }
}

int runBench(BenchOptions opts) {
  SastParams& search = opts.params.search;
  search.motion_checks = !opts.no_motion_checks;
  if (opts.uniform_orientations) search.sampler.orientation = SampleOrientation::Uniform;
  opts.params.simplify = !opts.no_simplify;
  if (opts.exact_checks) search.motion.collision_model = CollisionModel::Exact;
  if (!opts.shard.empty())
    std::tie(opts.params.shard_index, opts.params.shard_count) = *parseShard(opts.shard);
  search.motion.robot.closed_form_ik = !opts.generic_ik;
  applySets(search, opts.sets, "--set");
  // Before hours of benchmarking, not after: the files it could not write.
  if (!opts.log.empty()) checkOutputPath(opts.log, "--log");
  if (!opts.summary.empty()) checkOutputPath(opts.summary, "--summary");
  Benchmark bench(opts.inputs, opts.params);

  BenchExperiment experiment;
  bool interrupted = false;
  int signal = 0;
  {
    const InterruptFlag interrupt;
    StatusLine bar;
    int done = -1;
    experiment = bench.run(interrupt.flag(), [&](const BenchProgress& p) {
      constexpr int kWidth = 30;
      const int filled = p.total > 0 ? kWidth * p.done / p.total : 0;
      bar.draw(
          fmt::format("[{}{}] {}/{} runs  {}  {:.0f} s", std::string(filled, '#'),
                      std::string(kWidth - filled, '.'), p.done, p.total, p.current, p.elapsed),
          p.done != done);
      done = p.done;
    });
    interrupted = interrupt.raised();
    signal = interrupt.signal();
  }

  std::size_t runs = 0;
  for (const BenchPlanner& p : experiment.planners) runs += p.runs.size();
  spdlog::info("{}{} runs in {:.0f} s", interrupted ? "interrupted: " : "", runs,
               experiment.total_time);
  writeResults(experiment, opts.log, opts.summary);
  // 128 + the signal, as a shell reports a process the signal ended: 130 for SIGINT.
  return interrupted ? 128 + (signal != 0 ? signal : kInterrupted - 128) : kOk;
}

struct MergeOptions {
  std::vector<std::string> logs;
  std::string log;      ///< empty: none
  std::string summary;  ///< empty: stdout
};

int runMerge(const MergeOptions& opts) {
  if (!opts.log.empty()) checkOutputPath(opts.log, "--log");
  if (!opts.summary.empty()) checkOutputPath(opts.summary, "--summary");
  std::vector<BenchExperiment> shards;
  for (const std::string& path : opts.logs)
    shards.push_back(benchLogFromText(readInputFile(path), path));
  const BenchExperiment merged = mergeBenchShards(shards, opts.logs);
  std::size_t runs = 0;
  for (const BenchPlanner& p : merged.planners) runs += p.runs.size();
  spdlog::info("{} runs from {} shard(s)", runs, shards.size());
  writeResults(merged, opts.log, opts.summary);
  return kOk;
}

}  // namespace

void addBench(CLI::App& app, int& status) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Run SAST repeatedly on the paper's problem families or on problem files (the paper's "
      "experiments); write OMPL's benchmark log and a summary with the paper's Tables I-III");
  cmd->add_option("inputs", opts->inputs,
                  "families (" + problemFamilyList() +
                      ": a freshly generated problem per trial) and problem files (YAML: run as "
                      "they are)")
      ->required();
  addParamOption(cmd, opts->params, "trials");
  addParamOption(cmd, opts->params, "search.time_limit", "--timeout");
  cmd->add_option("--seed", opts->params.seed,
                  "trial t (from 0) uses seed + t for the generated problem and the planner")
      ->capture_default_str()
      ->check(CLI::Validator(seedError, "UINT"));
  addParamOption(cmd, opts->params, "search.sampler.threads", "--threads");
  cmd->add_flag("--uniform-orientations", opts->uniform_orientations, kUniformOrientationsHelp);
  cmd->add_flag("--no-motion-checks", opts->no_motion_checks,
                "only the paper's ablation: search without TRANSIT/TRANSFER, plan the motions "
                "afterwards (Table III)");
  cmd->add_flag("--ablation", opts->params.ablation,
                "also the ablation on the same problems, for Table III");
  cmd->add_flag("--no-simplify", opts->no_simplify, "do not simplify solved plans (no Table II)");
  cmd->add_flag("--exact-checks", opts->exact_checks, kExactChecksHelp);
  const ParamInfo objects = describeParam<BenchParams>("objects")->info;
  cmd->add_option("--objects", opts->params.objects, std::string(objects.doc) + ", comma-separated")
      ->delimiter(',')
      ->check(paramCheck(objects));
  cmd->add_option("--shard", opts->shard,
                  "I/N: run only the I-th of N disjoint slices of the trials (trial t when t mod "
                  "N = I - 1), with the seeds of the whole run; merge the logs with bench-merge")
      ->check(CLI::Validator(shardError, "I/N"));
  cmd->add_flag("--generic-ik", opts->generic_ik, kGenericIkHelp);
  cmd->add_option("--set", opts->sets, kSetHelp);
  cmd->add_option("--log", opts->log,
                  "OMPL benchmark log to write (for ompl_benchmark_statistics / Planner Arena)");
  cmd->add_option("--summary", opts->summary, "Markdown summary to write (default: stdout)");
  cmd->callback([opts, &status] { status = runBench(*opts); });
}

void addBenchMerge(CLI::App& app, int& status) {
  auto opts = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-merge",
      "Merge the OMPL logs of the shards of one `sast bench --shard I/N` run into one log and "
      "one summary, as if the benchmark had run on one machine");
  cmd->add_option("logs", opts->logs, "the shards' logs (each shard once)")->required();
  cmd->add_option("--log", opts->log, "merged OMPL benchmark log to write");
  cmd->add_option("--summary", opts->summary, "Markdown summary to write (default: stdout)");
  cmd->callback([opts, &status] { status = runMerge(*opts); });
}

}  // namespace sast::cli
