// SPDX-License-Identifier: BSD-3-Clause
// Benchmark results: OMPL's benchmark log format (as ompl::tools::Benchmark writes it, so that
// `ompl_benchmark_statistics` turns it into an SQLite database for Planner Arena) and a Markdown
// summary with the paper's Tables I-III.
#pragma once

#include <ompl/base/PlannerStatus.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sast/core/plan.h"

namespace sast {

/// One planner run on one problem.
struct BenchRun {
  std::string problem;     ///< the problem's name ("problem STRING")
  std::uint64_t seed = 0;  ///< the planner's seed ("seed INTEGER")
  /// How it ended, in OMPL's terms ("status ENUM"): EXACT_SOLUTION, TIMEOUT, INVALID_START, ...
  ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
  /// A plan was found ("solved BOOLEAN"); without motion checks: an arrangement plan.
  bool solved = false;
  /// Solved and every TRANSIT/TRANSFER of the plan planned ("feasible BOOLEAN", Table III).
  bool feasible = false;
  /// Solved but not feasible: the first motion query of the plan that failed, as
  /// "QUERY STATUS[: SEGMENT CAUSE]" ("TRANSFER StraightInfeasible: descent joint limits"; see
  /// failureCategory in bench/benchmark.cpp); "first failure STRING", written for those runs only.
  std::string first_failure;
  /// solve_time is the run's "time REAL"; simplify_time, raw_length and length are written for
  /// solved runs only; nodes, stability_checks and motion_plans always.
  PlanStats stats;
  /// `sast validate`'s verdict, physics replay included, on the search's plan ("raw valid
  /// BOOLEAN") and on the plan after simplification ("valid BOOLEAN"; the same when not
  /// simplified): written for feasible runs only.
  bool raw_valid = false;
  bool valid = false;
  /// The simplification's changes tried, Stable() calls and TRANSIT/TRANSFER queries
  /// ("simplify tried INTEGER", "simplify stability checks INTEGER", "simplify motion plans
  /// INTEGER"; feasible runs only).
  int simplify_tried = 0;
  std::size_t simplify_stability_checks = 0;
  std::size_t simplify_motion_plans = 0;
  /// Where the time went, s by activity ("stability" becomes "stability time REAL").
  std::vector<std::pair<std::string, double>> profile;
  /// MB of resident memory the process gained during the run ("memory REAL", as OMPL's
  /// Benchmark measures it: after the run minus before; what the run freed again is not counted).
  double memory = 0;
};

/// A planner variant on one problem set: one "planner" of the log.
struct BenchPlanner {
  std::string name;           ///< e.g. "SAST reverse"; the log's planner name
  std::string column;         ///< the summary's column: a family name or a problem name
  bool motion_checks = true;  ///< false: the paper's ablation (Table III)
  std::map<std::string, std::string> settings;  ///< the log's common properties ("key" = value)
  std::vector<BenchRun> runs;
};

/// The machine a benchmark ran on.
struct MachineInfo {
  std::string host;       ///< host name
  std::string cpu_model;  ///< "model name" of /proc/cpuinfo
  unsigned cores = 0;     ///< logical processors
  std::string cpu_info;   ///< lscpu's report, as OMPL records it
};

/// This machine (ompl::machine::getHostname/getCPUInfo, /proc/cpuinfo).
MachineInfo thisMachine();

/// One benchmark experiment.
struct BenchExperiment {
  std::string name = "sast";  ///< the experiment's name; one word (the log parser keeps the last)
  std::string version;        ///< "sast version X" (the log's first line)
  std::map<std::string, std::string> parameters;  ///< experiment properties: "name TYPE" = value
  std::string setup;  ///< free text describing the setup (parameters, problems)
  MachineInfo machine;
  std::chrono::system_clock::time_point start;  ///< when it started
  std::uint64_t seed = 0;                       ///< the --seed of the benchmark
  double timeout = 0;                           ///< s per run
  int trials = 0;                               ///< runs per planner
  int threads = 1;                              ///< sampler threads of each run
  /// The slice of the trials this log holds: trials t with t % shard_count == shard_index - 1
  /// ("shard INTEGER", "shards INTEGER"); 1 of 1 is the whole benchmark.
  int shard_index = 1;
  int shard_count = 1;
  double total_time = 0;  ///< s, the whole benchmark
  std::vector<BenchPlanner> planners;
};

/// The experiment in OMPL's benchmark log format. Numbers are written as OMPL writes them
/// (ompl::toString), booleans as 0/1; properties a run lacks are left empty. Experiment
/// parameters must not use the names of the parser's own experiment columns (name, seed, ...).
std::string benchLogText(const BenchExperiment& experiment);

/// The experiment a benchLogText() log holds (`source` names it in errors). The machine's CPU
/// model and core count are read back from its lscpu report. Throws InputError naming `source`
/// and the line when the text is not such a log.
BenchExperiment benchLogFromText(const std::string& text, const std::string& source);

/// The shards of one benchmark (`sast bench --shard I/N` logs, named by `sources`) as one
/// experiment: each planner's runs of every shard, in seed order; the total time is the sum of
/// the shards'. Throws InputError when they are not slices of the same benchmark (another
/// experiment, setup, seed, timeout or planner), when a trial appears twice, or when a shard of
/// the N is missing or given twice.
BenchExperiment mergeBenchShards(const std::vector<BenchExperiment>& shards,
                                 const std::vector<std::string>& sources);

/// A mean and its standard error (sample standard deviation / sqrt(n); 0 when n < 2).
struct MeanSe {
  double mean = 0;
  double se = 0;
  std::size_t n = 0;
};

/// The mean and standard error of `values`.
MeanSe meanAndStandardError(const std::vector<double>& values);

/// The Markdown summary: a header with the machine, threads, trials and timeout; Table I
/// (success rate, solve time, solution length before simplification, nodes; times and lengths
/// over solved runs), Table II (simplify time, simplified length, improvement %) for each
/// variant run, Table III (feasibility of solved runs with and without motion checks) when the
/// ablation ran, and where the time went. Each cell: mean (standard error), as in the paper;
/// next to each of the paper's families, the paper's numbers.
std::string benchSummaryMarkdown(const BenchExperiment& experiment);

}  // namespace sast
