// SPDX-License-Identifier: BSD-3-Clause
// Solution simplification (the paper's section "Solution simplification").
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"
#include "sast/core/plan.h"
#include "sast/sim/simulator.h"

namespace sast {

/// Parameters of plan simplification.
struct SimplifyParams {
  /// SampleGraspConfs + TRANSIT/TRANSFER rounds per replanned step before a change is given up.
  int attempts = 2;
  /// s: after this long no further change is tried (the plan so far is kept); 0: no limit.
  double time_limit = 0;
  /// Motion planning of the replanned steps (as in the search).
  MotionParams motion;
};

/// What a simplification did.
struct SimplifyReport {
  double time = 0;  ///< s
  int tried = 0;    ///< changes tried
  int kept = 0;     ///< changes kept
  std::size_t stability_checks = 0;
  std::size_t motion_plans = 0;
  bool stopped = false;  ///< stopped by the time limit or the interrupt before nothing changed
};

/// Shortens solved plans: for an object moved twice in a row (no move of it in between), remove
/// the first move (the second then starts from the first's start pose) or the second (the first
/// then goes straight to the second's end pose); remove moves whose pick and place poses are the
/// same. After each change, every arrangement that changed is checked (collision-free, stable),
/// every step whose surroundings changed too (Stable(α_cur \ o), Algorithm 3), and the grasps
/// and TRANSIT/TRANSFER motions of those steps are planned again, as is the TRANSIT of each step
/// whose predecessor now ends elsewhere; the change is kept only if all of it is valid. Repeats
/// until no change is kept. One instance per thread (it owns a Simulator and a MotionPlanner).
class PlanSimplifier {
 public:
  /// Throws InputError when the robot cannot be built from the problem.
  PlanSimplifier(const Problem& problem, SimplifyParams params = {});

  /// The simplified plan: `plan` (solved, with motions) with moves removed. stats.length and
  /// stats.simplify_time are set; the search's statistics are kept. `seed` seeds the grasp
  /// sampling; `*interrupt` becoming true stops it like the time limit.
  Plan simplify(const Plan& plan, std::uint64_t seed, SimplifyReport* report = nullptr,
                const std::atomic<bool>* interrupt = nullptr);

 private:
  struct Candidate;
  /// The changes to try on `plan`, in the order they are tried.
  static std::vector<Candidate> changes(const Plan& plan);
  /// `plan` changed to `c`, checked and with its motions planned, or nullopt if invalid.
  std::optional<Plan> realize(const Plan& plan, const Candidate& c);

  const Problem problem_;
  SimplifyParams params_;
  Simulator sim_;
  MotionPlanner motion_;
  std::mt19937_64 rng_;
};

}  // namespace sast
