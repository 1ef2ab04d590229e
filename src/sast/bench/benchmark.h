// SPDX-License-Identifier: BSD-3-Clause
// The paper's experiments: SAST run repeatedly on generated problems of its families or on
// problem files, with and without motion checks, recorded as a BenchExperiment (io/bench_log.h).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sast/bench/bench_log.h"
#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"
#include "sast/planner/sampler.h"

namespace sast {

/// Parameters of `sast bench` (one field per flag).
struct BenchParams {
  int trials = 50;         ///< --trials: runs per family or problem file (the paper: 50)
  double timeout = 300;    ///< --timeout: s of search per run (the paper: 300)
  std::uint64_t seed = 1;  ///< --seed: trial t (0-based) uses problem and planner seed `seed + t`
  int threads = SamplerParams{}.threads;  ///< --threads: sampler threads of each run
  bool motion_checks = true;              ///< false (--no-motion-checks): only the ablation variant
  /// --ablation: also the ablation variant on the same problems (with motion_checks; without,
  /// the ablation is all that runs anyway).
  bool ablation = false;
  bool simplify = true;  ///< false (--no-simplify): leave solved plans as found
  /// --uniform-orientations: SampleOrientation::Uniform (the paper's) instead of the default
  SampleOrientation orientation = SamplerParams{}.orientation;
  /// --objects: the numbers of cubes of the "stacks" family, one column ("stacks-N") each
  /// (empty: its default, 6); only "stacks" takes a number
  std::vector<int> objects;
  /// --shard I/N: only the trials t (from 0) with t % shard_count == shard_index - 1, with the
  /// seeds of the whole benchmark, so that N shards run on N machines are the whole benchmark
  /// (merged by `sast bench-merge`); 1/1: every trial
  int shard_index = 1;
  int shard_count = 1;
  /// --exact-checks: CollisionModel::Exact (the robot's own shapes through FCL) instead of the
  /// capsule model in the motion planner's state checks
  CollisionModel collision_model = MotionParams{}.collision_model;
  /// false (--generic-ik): URDF arms with the Panda's chain use the generic IK, not the closed
  /// form (RobotParams::closed_form_ik; the built-in Panda keeps its closed form)
  bool closed_form_ik = RobotParams{}.closed_form_ik;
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
