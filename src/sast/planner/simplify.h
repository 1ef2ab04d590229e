// SPDX-License-Identifier: BSD-3-Clause
// Solution simplification (the paper's section "Solution simplification").
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sast/core/plan.h"
#include "sast/core/problem.h"
#include "sast/motion/motion_planner.h"
#include "sast/sim/simulator.h"

namespace sast {

/// Parameters of plan simplification. Each field is described (unit, range, meaning) once, in
/// Described<SimplifyParams> below.
struct SimplifyParams {
  int attempts = 2;
  double time_limit = 0;
  int aside_draws = 32;
  int aside_tries = 4;
  MotionParams motion;
};

template <>
struct Described<SimplifyParams> {
  static constexpr const char* name = "SimplifyParams";
  template <class V>
  static void fields(V& v) {
    using P = SimplifyParams;
    // After the step's own grasp configurations, when it has them, were tried first.
    v(&P::attempts, ParamInfo("attempts", "", 1, 1000,
                              "SampleGraspConfs + TRANSIT/TRANSFER rounds per replanned step "
                              "before a change is given up"));
    // Every kept change is valid, so the best plan so far is returned then.
    v(&P::time_limit, ParamInfo("time_limit", "s", 0, 1e6,
                                "no further change is tried after this long "
                                "(`--simplify-time`); 0: no limit"));
    // The change puts the object in one new pose between the run's first and last move (an
    // aside pose; see PlanSimplifier).
    v(&P::aside_draws, ParamInfo("aside_draws", "", 0, 10000,
                                 "poses drawn for each run of three or more moves of one object "
                                 "when no other change is valid; 0: no such change"));
    // Each a full change: Stable(), grasps, motions.
    v(&P::aside_tries,
      ParamInfo("aside_tries", "", 0, 1000,
                "of the collision-free aside poses, the first this many (the roomiest first, "
                "then the nearest the robot) whose moves find grasp configurations are tried"));
    v(&P::motion, ParamInfo("motion", "motion planning of the replanned steps (MotionParams)"));
  }
};

/// What a simplification did, and where its time went (s, wall clock of its thread).
struct SimplifyReport {
  double time = 0;                   ///< s in all
  int tried = 0;                     ///< changes tried (candidates)
  int kept = 0;                      ///< changes kept
  int collide = 0;                   ///< changes refused by CollisionFree of an arrangement
  int unstable = 0;                  ///< refused by Stable(α) or Stable(α \ o)
  int no_motion = 0;                 ///< refused because a step found no grasp or motion
  double collision_time = 0;         ///< s in CollisionFree
  double stability_time = 0;         ///< s in Stable()
  double motion_time = 0;            ///< s in SampleGraspConfs and TRANSIT/TRANSFER planning
  std::size_t stability_checks = 0;  ///< Stable() calls simulated
  /// physics steps those calls simulated (the cost of stability, whatever the machine's load)
  std::size_t stability_steps = 0;
  std::size_t memo_hits = 0;     ///< verdicts (collision, stability, no motion) from the memo
  std::size_t motion_plans = 0;  ///< TRANSIT/TRANSFER queries
  std::size_t reused_steps = 0;  ///< replanned steps whose own pick and place confs served
  std::size_t aside_draws = 0;   ///< aside poses drawn (SimplifyParams::aside_draws)
  int aside_tried = 0;           ///< of `tried`, changes to an aside pose
  int aside_kept = 0;            ///< of `kept`, changes to an aside pose
  bool stopped = false;  ///< stopped by the time limit or the interrupt before nothing changed
};

/// One line: where the simplification's time went and how its changes fared.
std::string simplifySummary(const SimplifyReport& report);

/// Shortens solved plans (the paper's three cases and two more):
/// - a move whose pick and place poses are the same goes;
/// - moves a..b of one object in a row (no move of it in between; the paper: two of them)
///   become one from the first's start pose to the last's end pose, executed at any point
///   between them: where the first was (the paper: without the later moves), where the last
///   was (the paper: without the earlier ones), or after any of the other objects' moves in
///   between (re-timing); when the object ends where it started, all of them go (an out-and-back
///   pair, or longer).
/// Changes that remove more moves are tried first, then those changing fewer arrangements.
/// When none of them is valid: for each run of three or more moves m_a..m_b of one object o,
/// o goes in m_a to a new pose X and in m_b from X to its pose after m_b, the moves of o
/// between them gone, the other objects' moves as they were (not in the paper: it only removes
/// moves between the plan's own poses, and some plans need a third place to set o aside). X is
/// drawn like SampleArrangement's poses (centre uniform over the workspace's x-y bounds, turned
/// uniformly about the vertical) from one of o's resting poses between m_a and m_b (its height
/// and the face it shows: a pose of the plan that rested, and from which o was picked); of the
/// draws collision-free in every arrangement o stays at X, those whose two moves find grasp
/// configurations are tried, the roomiest first, each checked as every other change.
/// Each changed arrangement α' differs from one of the plan's (stable) α in one object o only:
/// CollisionFree(α'), then Stable(α \ o) and Stable(α') with the simulator's incremental checks
/// under their stated preconditions (as the search does), then Stable(α' \ p) for each step
/// moving p out of a changed arrangement, all memoised per arrangement; then grasps and
/// TRANSIT/TRANSFER of every step whose arrangements changed, first between the step's own
/// pick and place configurations, and the TRANSIT of each step whose predecessor now ends
/// elsewhere. A change is kept only if all of it is valid. Repeats until no change is kept.
/// One instance per thread (it owns a Simulator and a MotionPlanner).
class PlanSimplifier {
 public:
  /// Throws InputError when the robot cannot be built from the problem or a parameter is outside
  /// its range (Described<SimplifyParams>).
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
  /// The changes to an aside pose on `plan`, in the order they are tried (SimplifyParams::
  /// aside_draws poses per run, drawn from `aside_rng_`); fewer once `stop()` is true.
  template <class Stop>
  std::vector<Candidate> asides(const Plan& plan, const Stop& stop);
  /// `plan` changed to `c`, checked and with its motions planned, or nullopt if invalid (or if
  /// `stop()` became true on the way).
  template <class Stop>
  std::optional<Plan> realize(const Plan& plan, const Candidate& c, const Stop& stop);
  /// The grasps and motions of `c`'s steps (part of realize()), or nullopt.
  template <class Stop>
  std::optional<Plan> motions(const Plan& plan, const Candidate& c, const Stop& stop);
  /// An arrangement's exact poses and an object index (-1 for none): what a verdict is on.
  using MemoKey = std::pair<int, std::vector<double>>;
  static MemoKey key(const Arrangement& a, int o);
  /// memo[key], from `check()` (its wall time added to `time`) when it is not there yet.
  template <class Check>
  bool memoised(std::map<MemoKey, bool>& memo, MemoKey key, double& time, const Check& check);
  /// The memoised verdicts: CollisionFree(α); Stable(α) given Stable(α \ o), o the object that
  /// differs from a stable arrangement; Stable(α \ o) given Stable(α).
  bool collisionFree(const Arrangement& a);
  bool stableGivenStableWithout(const Arrangement& a, int o);
  bool stableWithoutGivenStable(const Arrangement& a, int o);

  const Problem problem_;
  SimplifyParams params_;
  Simulator sim_;
  MotionPlanner motion_;
  std::mt19937_64 rng_;
  std::mt19937_64 aside_rng_;  ///< the aside poses' draws (a stream of their own)
  SimplifyReport report_;
  std::map<MemoKey, bool> collision_memo_, stable_memo_, without_memo_;
  /// Steps that found no grasp or motion: the poses before and after, the arm's configuration.
  std::set<std::vector<double>> motion_failures_;
};

}  // namespace sast
