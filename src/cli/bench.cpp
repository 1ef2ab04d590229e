// SPDX-License-Identifier: BSD-3-Clause
// `sast bench FAMILY|PROBLEM...`: the paper's experiments, written as OMPL's benchmark log and
// a Markdown summary (Tables I-III).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/terminal.h"
#include "sast/bench/benchmark.h"
#include "sast/core/error.h"
#include "sast/io/file_io.h"
#include "sast/io/problem_io.h"

namespace sast::cli {

namespace {

struct BenchOptions {
  std::vector<std::string> inputs;
  BenchParams params;
  bool no_motion_checks = false;
  bool uniform_orientations = false;
  bool no_simplify = false;
  bool exact_checks = false;
  std::string log;      ///< empty: none
  std::string summary;  ///< empty: stdout
};

int runBench(BenchOptions opts) {
  opts.params.motion_checks = !opts.no_motion_checks;
  if (opts.uniform_orientations) opts.params.orientation = SampleOrientation::Uniform;
  opts.params.simplify = !opts.no_simplify;
  if (opts.exact_checks) opts.params.collision_model = CollisionModel::Exact;
  // Before hours of benchmarking, not after: the files it could not write.
  if (!opts.log.empty()) checkOutputPath(opts.log, "--log");
  if (!opts.summary.empty()) checkOutputPath(opts.summary, "--summary");
  Benchmark bench(opts.inputs, opts.params);

  BenchExperiment experiment;
  bool interrupted = false;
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
  }

  std::size_t runs = 0;
  for (const BenchPlanner& p : experiment.planners) runs += p.runs.size();
  spdlog::info("{}{} runs in {:.0f} s", interrupted ? "interrupted: " : "", runs,
               experiment.total_time);
  if (!opts.log.empty()) {
    writeFileAtomically(opts.log, benchLogText(experiment));
    spdlog::info("wrote {}", opts.log);
  }
  const std::string summary = benchSummaryMarkdown(experiment);
  if (opts.summary.empty()) {
    std::cout << summary;
  } else {
    writeFileAtomically(opts.summary, summary);
    spdlog::info("wrote {}", opts.summary);
  }
  return interrupted ? kInterrupted : kOk;
}

}  // namespace

void addBench(CLI::App& app, int& status) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "Run SAST repeatedly on the paper's problem families or on problem files (the paper's "
      "experiments); write OMPL's benchmark log and a summary with the paper's Tables I-III");
  cmd->add_option("inputs", opts->inputs,
                  "families (reverse, transform, rotate: a freshly generated problem per trial) "
                  "and problem files (YAML: run as they are)")
      ->required();
  cmd->add_option("--trials", opts->params.trials, "runs per family or problem file")
      ->capture_default_str()
      ->check(inRange(1, kMaxTrials));
  cmd->add_option("--timeout", opts->params.timeout, "search time limit per run (s)")
      ->capture_default_str()
      ->check(inRange(kMinTimeout, kMaxTimeout, " s"));
  cmd->add_option("--seed", opts->params.seed,
                  "trial t (from 0) uses seed + t for the generated problem and the planner")
      ->capture_default_str()
      ->check(CLI::Validator(seedError, "UINT"));
  cmd->add_option("--threads", opts->params.threads, "threads sampling stable arrangements")
      ->capture_default_str()
      ->check(inRange(1, kMaxThreads));
  cmd->add_flag("--uniform-orientations", opts->uniform_orientations, kUniformOrientationsHelp);
  cmd->add_flag("--no-motion-checks", opts->no_motion_checks,
                "only the paper's ablation: search without TRANSIT/TRANSFER, plan the motions "
                "afterwards (Table III)");
  cmd->add_flag("--ablation", opts->params.ablation,
                "also the ablation on the same problems, for Table III");
  cmd->add_flag("--no-simplify", opts->no_simplify, "do not simplify solved plans (no Table II)");
  cmd->add_flag("--exact-checks", opts->exact_checks, kExactChecksHelp);
  cmd->add_option("--log", opts->log,
                  "OMPL benchmark log to write (for ompl_benchmark_statistics / Planner Arena)");
  cmd->add_option("--summary", opts->summary, "Markdown summary to write (default: stdout)");
  cmd->callback([opts, &status] { status = runBench(*opts); });
}

}  // namespace sast::cli
