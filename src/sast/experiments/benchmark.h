// SPDX-License-Identifier: BSD-3-Clause
// The paper's experiments: SAST run repeatedly on generated problems of its families or on
// problem files, with and without motion checks, recorded as a BenchExperiment (bench/bench_log.h).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sast/core/params.h"
#include "sast/core/problem.h"
#include "sast/experiments/bench_log.h"
#include "sast/planner/sast.h"
#include "sast/problems/generators.h"

namespace sast {

/// Parameters of `sast bench`; each field is described (unit, range, meaning) once, in
/// Described<BenchParams> below.
struct BenchParams {
  int trials = 50;
  std::uint64_t seed = 1;
  bool ablation = false;
  bool simplify = true;
  std::vector<int> objects;
  int shard_index = 1;
  int shard_count = 1;
  SastParams search;
};

template <>
struct Described<BenchParams> {
  static constexpr const char* name = "BenchParams";
  template <class V>
  static void fields(V& v) {
    using P = BenchParams;
    v(&P::trials,
      ParamInfo("trials", "", 1, 100000, "runs per family or problem file (the paper: 50)"));
    v(&P::seed, ParamInfo("seed", "", 0, 1.8446744073709552e19,
                          "trial t (from 0) uses problem and planner seed seed + t"));
    // Without motion checks (search.motion_checks false) the ablation is all that runs anyway.
    v(&P::ablation, ParamInfo("ablation",
                              "also the ablation variant (Table III), on the same "
                              "problems (`--ablation`)"));
    v(&P::simplify, ParamInfo("simplify", "simplify solved plans (`--no-simplify`: false)"));
    // Only "stacks" takes a number; empty: its default, 6.
    v(&P::objects, ParamInfo("objects", "", kMinStackObjects, kMaxStackObjects,
                             "the numbers of cubes of the stacks family, one column (stacks-N) "
                             "each (`--objects`)"));
    // So that N shards run on N machines are the whole benchmark, merged by `sast bench-merge`.
    v(&P::shard_index,
      ParamInfo("shard_index", "", 1, 100000,
                "`--shard I/N`: only the trials t with t % N == I - 1, with the seeds of the "
                "whole benchmark"));
    v(&P::shard_count,
      ParamInfo("shard_count", "", 1, 100000, "`--shard I/N`: N (1/1: every trial)"));
    // Its time_limit is each run's (`--timeout`), its sampler.threads `--threads`; its seed is
    // replaced by each trial's and its motion_checks false runs only the ablation
    // (`--no-motion-checks`).
    v(&P::search, ParamInfo("search", "the planner's parameters of every run (SastParams)"));
  }
};

/// Where a benchmark is.
struct BenchProgress {
  int done = 0;         ///< runs finished
  int total = 0;        ///< runs in all
  std::string current;  ///< the run going on: planner and problem
  double elapsed = 0;   ///< s into the current run
};

/// The benchmark's inputs, checked before anything runs: each a family name of
/// problemFamilies() or a problem file (loaded; InputError when it is unreadable or malformed).
/// Throws InputError for bad parameters (trials or threads < 1, timeout <= 0, a shard outside
/// 1..N, --objects without the stacks family or outside its range).
class Benchmark {
 public:
  Benchmark(const std::vector<std::string>& inputs, BenchParams params);

  /// Called when a run starts or ends, and while it searches.
  using ProgressFn = std::function<void(const BenchProgress&)>;

  /// Runs every trial of every input with each variant (trial by trial, so that an early stop
  /// leaves as many runs of each); `*interrupt` becoming true stops it, keeping the runs done.
  BenchExperiment run(const std::atomic<bool>* interrupt = nullptr, ProgressFn progress = {});

 private:
  struct Input {
    std::string column;                     ///< family or problem name ("stacks-N": N cubes)
    std::string family;                     ///< the family; empty for a problem file
    int objects = 0;                        ///< generate()'s number of objects (0: the family's)
    std::shared_ptr<const Problem> loaded;  ///< the problem file's; null for a family
  };
  std::vector<Input> inputs_;
  BenchParams params_;
};

}  // namespace sast
